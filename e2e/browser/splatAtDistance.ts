/**
 * Loaded into the editor page by e2e/splats.spec.ts (the vite server resolves its imports):
 * opens a splat file through the editor's own path (openSceneFiles), moves its root `offset`
 * units along x, and renders one frame through the FrameRenderer (prepare = wait for the sort,
 * then render and read back) from a camera at the same place relative to the splats.
 */
import * as THREE from 'three';
import { FrameRenderer } from '../../web/browser/render/frameRenderer';
import { SHOT_BACKGROUND } from '../../web/browser/render/renderer';
import { openSceneFiles } from '../../web/browser/render/sceneLoading/openScene';
import { SAMPLE_STRIDE } from '../../web/headless/core/layout';

export async function renderSplatAt(bytes: number[], name: string, offset: number, width: number, height: number): Promise<number[]> {
  const renderer = new FrameRenderer();
  const opened = await openSceneFiles([{ path: name, file: new File([new Uint8Array(bytes)], name) }], renderer.webgl);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(SHOT_BACKGROUND);
  opened.content.root.position.x = offset;
  scene.add(opened.content.root);
  const eye = new THREE.Vector3(offset + 0.6, 0.5, 3.1);
  const poi = new THREE.Vector3(offset, 0, 0);
  const camera = new THREE.PerspectiveCamera();
  camera.position.copy(eye);
  camera.lookAt(poi);
  const frame = new Float64Array(SAMPLE_STRIDE);
  frame.set([0, eye.x, eye.y, eye.z, poi.x, poi.y, poi.z, camera.quaternion.x, camera.quaternion.y, camera.quaternion.z, camera.quaternion.w, 1, THREE.MathUtils.degToRad(45)]);
  const clip = { ...opened.content, bounds: { center: [offset, 0, 0] as [number, number, number], radius: opened.content.bounds.radius } };
  const stage = { scene, clip, settle: opened.content.settle?.bind(opened.content) };
  try {
    renderer.setSize(width, height);
    await renderer.prepare(stage, frame, 0);
    return [...renderer.render(stage, frame, 0)];
  } finally {
    scene.remove(opened.content.root);
    opened.content.dispose();
    renderer.dispose();
  }
}
