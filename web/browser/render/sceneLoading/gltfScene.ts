/**
 * Opening a user's glTF/GLB as the scene: the chosen files (one .glb, or a .gltf with its .bin
 * and textures, or a dropped folder) are checked by the pre-flight check (web/headless/gltf/preflight.ts:
 * no network, no missing file, no unsupported required extension, no decoding past the limits),
 * then parsed by three.js's GLTFLoader with the decoders the file needs, through a resource gate
 * that lets it read nothing but those files. The scene is lit with a neutral rig when it brings
 * no lights, framed by its bounding sphere, and identified in the document by the scene file's
 * name and SHA-256.
 */

import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { sceneContent, type SceneContent } from '../scenes/sceneContent';
import { errorMessage } from '../../../headless/model/errors';
import type { ByteSource } from '../../../headless/gltf/byteSource';
import { chosenFileResolver, pickSceneFile } from '../../../headless/gltf/chosenFiles';
import { readGltfContainer } from '../../../headless/gltf/container';
import { formatBytes, MAX_SCENE_FILE_BYTES } from '../../../headless/gltf/limits';
import { preflightGltf, type ResolvedFile } from '../../../headless/gltf/preflight';
import { baseName } from '../../../headless/gltf/uri';
import { attachDecoders } from './gltfDecoders';
import { ResourceGate } from './resourceGate';

/** Smallest detail worth zooming to, as a fraction of the model's radius. */
const MIN_FEATURE_FRACTION = 1e-5;

/** A file the user chose or dropped, with its path inside a dropped folder (else its name). */
export interface ChosenFile {
  path: string;
  file: File;
}

export interface OpenedScene {
  content: SceneContent;
  /** The .glb/.gltf itself (what Publish uploads). */
  file: File;
  name: string;
  sha256: string;
  /** The other chosen files the scene read (paths), in the order the file names them. */
  resources: string[];
}

/** A refusal to open, with the scene file's name when one was found. */
export class SceneOpenError extends Error {
  constructor(
    readonly fileName: string | null,
    message: string,
  ) {
    super(message);
  }
}

/** Lowercase hex SHA-256 of the bytes (crypto.subtle). */
export async function sha256Hex(bytes: ArrayBuffer | Uint8Array): Promise<string> {
  const digest = await crypto.subtle.digest('SHA-256', bytes as BufferSource);
  return [...new Uint8Array(digest)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

interface GateFile extends ResolvedFile {
  file: File;
}

const fileSource = (file: File): ByteSource => ({ size: file.size, read: async (offset, length) => new Uint8Array(await file.slice(offset, offset + length).arrayBuffer()) });

/** Opens the scene among `files`; throws a SceneOpenError with a user-readable message. */
export async function openGltfFiles(files: readonly ChosenFile[], renderer: THREE.WebGLRenderer): Promise<OpenedScene> {
  let scene: ChosenFile;
  try {
    scene = pickSceneFile(files);
  } catch (error) {
    throw new SceneOpenError(null, errorMessage(error));
  }
  const name = baseName(scene.path);
  const refuse = (message: string): never => {
    throw new SceneOpenError(name, message);
  };
  if (scene.file.size > MAX_SCENE_FILE_BYTES) refuse(`It is ${formatBytes(scene.file.size)}; the editor opens files of at most ${formatBytes(MAX_SCENE_FILE_BYTES)}.`);
  const bytes = new Uint8Array(await scene.file.arrayBuffer());
  const resolver = chosenFileResolver(files, scene);
  let gltf: GLTF;
  let resources: string[];
  try {
    const container = readGltfContainer(bytes);
    const plan = await preflightGltf<GateFile>(container, bytes.byteLength, {
      resolve: (uri) => {
        const chosen = resolver(uri);
        return chosen && { name: chosen.path, source: fileSource(chosen.file), file: chosen.file };
      },
    });
    resources = [...new Set([...plan.files.values()].map((f) => f.name))];
    gltf = await parse(container.format === 'glb' ? bytes.buffer : container.json, plan.decoders, new Map([...plan.files].map(([uri, f]) => [uri, f.file])), renderer);
  } catch (error) {
    return refuse(errorMessage(error));
  }
  return { content: frame(gltf, scene.file.name, refuse), file: scene.file, name, sha256: await sha256Hex(bytes), resources };
}

async function parse(data: ArrayBuffer | object, decoders: Parameters<typeof attachDecoders>[1], files: ReadonlyMap<string, Blob>, renderer: THREE.WebGLRenderer): Promise<GLTF> {
  const gate = new ResourceGate(files);
  const loader = new GLTFLoader(gate.manager);
  let attached: Awaited<ReturnType<typeof attachDecoders>> | null = null;
  try {
    attached = await attachDecoders(loader, decoders, gate.manager, renderer);
    // GLTFLoader takes the parsed JSON object as well as GLB bytes (its typings name only the latter).
    return await loader.parseAsync(data as ArrayBuffer, '');
  } catch (error) {
    if (gate.refused.length > 0) throw new Error(`It asked for "${gate.refused[0]!.slice(0, 120)}", which is not one of the files you chose; the editor never downloads what a scene names.`);
    throw new Error(`It could not be read as glTF: ${errorMessage(error)}`);
  } finally {
    attached?.dispose();
    gate.dispose();
  }
}

/** The loaded scene in a group, lit when it has no lights, with its bounds. */
function frame(gltf: GLTF, fileName: string, refuse: (message: string) => never): SceneContent {
  const root = gltf.scene ?? gltf.scenes?.[0];
  if (!root) refuse('It contains no scene.');
  root.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(root);
  if (box.isEmpty()) refuse('It contains no geometry to show.');
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  let hasLight = false;
  root.traverse((o) => (hasLight ||= (o as THREE.Light).isLight === true));
  const group = new THREE.Group();
  group.name = `file:${fileName}`;
  group.add(root);
  if (!hasLight) {
    group.add(new THREE.HemisphereLight(0xe8eeff, 0x444038, 1.4));
    const key = new THREE.DirectionalLight(0xffffff, 2);
    key.position.copy(sphere.center).add(new THREE.Vector3(1, 2, 1.5).multiplyScalar(sphere.radius * 2));
    key.target.position.copy(sphere.center);
    group.add(key, key.target);
  }
  return sceneContent(group, { center: [sphere.center.x, sphere.center.y, sphere.center.z], radius: sphere.radius }, sphere.radius * MIN_FEATURE_FRACTION);
}
