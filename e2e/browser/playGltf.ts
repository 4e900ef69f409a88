/**
 * Loaded into the test page by e2e specs (the vite server resolves its imports): plays a
 * glTF's camera animation with three.js' GLTFLoader and AnimationMixer, as an app would.
 */
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { playOnce } from '../../web/headless/export/testing/playClips';

export interface PlayedCamera {
  meshes: number;
  cameras: number;
  /** World eye of the first camera at each time. */
  eyes: [number, number, number][];
}

export async function playCamera(bytes: number[], times: number[]): Promise<PlayedCamera> {
  const gltf = await new GLTFLoader().parseAsync(new Uint8Array(bytes).buffer, '');
  let meshes = 0;
  gltf.scene.traverse((o) => (meshes += (o as THREE.Mesh).isMesh ? 1 : 0));
  const mixer = playOnce(gltf.scene, gltf.animations);
  const camera = gltf.cameras[0];
  const eyes = times.map((t): [number, number, number] => {
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    const p = camera ? camera.getWorldPosition(new THREE.Vector3()) : new THREE.Vector3(NaN, NaN, NaN);
    return [p.x, p.y, p.z];
  });
  return { meshes, cameras: gltf.cameras.length, eyes };
}
