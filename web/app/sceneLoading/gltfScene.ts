/**
 * Opening a user's glTF/GLB file as the scene: parsed with three.js's
 * GLTFLoader, lit with a neutral rig when it brings no lights, framed by its
 * bounding sphere, and identified in the document by name and SHA-256.
 */

import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { sceneContent, type SceneContent } from '../../render/scenes/scene-content';
import { errorMessage } from '../../model/errors';

/** Files larger than this are refused before parsing (bytes). */
export const MAX_SCENE_FILE_BYTES = 512 * 1024 * 1024;
/** Smallest detail worth zooming to, as a fraction of the model's radius. */
const MIN_FEATURE_FRACTION = 1e-5;

export interface OpenedScene {
  content: SceneContent;
  name: string;
  sha256: string;
}

/** Lowercase hex SHA-256 of the bytes (crypto.subtle). */
export async function sha256Hex(bytes: ArrayBuffer): Promise<string> {
  const digest = await crypto.subtle.digest('SHA-256', bytes);
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

/** Parses a .glb/.gltf file; throws an Error with a user-readable message. */
export async function openGltfFile(file: File): Promise<OpenedScene> {
  if (!/\.(glb|gltf)$/i.test(file.name)) throw new Error(`"${file.name}" is not a glTF file; open a .glb or .gltf file.`);
  if (file.size > MAX_SCENE_FILE_BYTES) throw new Error(`"${file.name}" is ${(file.size / 1e6).toFixed(0)} MB; the limit is ${MAX_SCENE_FILE_BYTES / 1e6} MB.`);
  const bytes = await file.arrayBuffer();
  let gltf;
  try {
    gltf = await new GLTFLoader().parseAsync(bytes, '');
  } catch (error) {
    throw new Error(`Could not read "${file.name}" as glTF: ${errorMessage(error)}`);
  }
  const root = gltf.scene ?? gltf.scenes?.[0];
  if (!root) throw new Error(`"${file.name}" contains no scene.`);
  root.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(root);
  if (box.isEmpty()) throw new Error(`"${file.name}" contains no geometry to show.`);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  let hasLight = false;
  root.traverse((o) => (hasLight ||= (o as THREE.Light).isLight === true));
  const group = new THREE.Group();
  group.name = `file:${file.name}`;
  group.add(root);
  if (!hasLight) {
    group.add(new THREE.HemisphereLight(0xe8eeff, 0x444038, 1.4));
    const key = new THREE.DirectionalLight(0xffffff, 2);
    key.position.copy(sphere.center).add(new THREE.Vector3(1, 2, 1.5).multiplyScalar(sphere.radius * 2));
    key.target.position.copy(sphere.center);
    group.add(key, key.target);
  }
  const content = sceneContent(group, { center: [sphere.center.x, sphere.center.y, sphere.center.z], radius: sphere.radius }, sphere.radius * MIN_FEATURE_FRACTION);
  return { content, name: file.name, sha256: await sha256Hex(bytes) };
}
