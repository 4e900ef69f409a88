/**
 * Developer preview of the sample scenes (not part of the editor): renders
 * `?scene=<id>&view=initial|<keyframe index>` at 1280×720 with the default
 * keyframes' path (sampled by the core when web/headless/core exists, else the
 * keyframe polyline). Run `npx vite web/browser/render/scenes/preview --port 5180`.
 */
import * as THREE from 'three';
import { CameraRelativePath, createRenderer, keepScreenSize, updateClipPlanes } from '../../index';
import { buildSampleScene, DEFAULT_SAMPLE_SCENE_ID } from '../index';

import type { CameraView, Vec3 } from '../../../../headless/model/document';
import { errorMessage } from '../../../../headless/model/errors';

interface Manifest { name: string; initialView: CameraView; document: { settings: { aspect: number }; keyframes: (CameraView & { time: number })[] } }

const manifests = import.meta.glob<Manifest>('../../../../../public/scenes/*.json', { eager: true, import: 'default' });
const coreModules = import.meta.glob('../../../../headless/core/index.ts');

const BACKGROUND: Record<string, number> = { solar: 0x000000, 'deep-zoom': 0x101820 };

async function samplePath(manifest: Manifest): Promise<Float64Array | null> {
  const load = coreModules['../../../../headless/core/index.ts'];
  if (!load) return null;
  const core = (await load()) as { loadCore(): Promise<{ sampleUniform(k: unknown, s: unknown, n: number): Float64Array }> };
  const api = await core.loadCore();
  return api.sampleUniform(manifest.document.keyframes, manifest.document.settings, 400);
}

async function main(): Promise<void> {
  const params = new URLSearchParams(location.search);
  const id = params.get('scene') ?? DEFAULT_SAMPLE_SCENE_ID;
  const manifest = manifests[`../../../public/scenes/${id}.json`];
  if (!manifest) throw new Error(`No manifest for scene "${id}"`);
  const viewParam = params.get('view') ?? 'initial';
  const keys = manifest.document.keyframes;
  const view: CameraView | undefined = viewParam === 'initial' ? manifest.initialView : keys[Number(viewParam)];
  if (!view) throw new Error(`No view "${viewParam}" in scene "${id}"`);

  const canvas = document.getElementById('view') as HTMLCanvasElement;
  const renderer = createRenderer(canvas);
  renderer.setPixelRatio(1);
  renderer.setSize(1280, 720, false);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND[id] ?? 0x2a2d33);
  const content = buildSampleScene(id);
  scene.add(content.root);

  const camera = new THREE.PerspectiveCamera(Number(params.get('fov') ?? view.fov), 1280 / 720, 0.1, 1000);
  camera.position.set(...view.eye);
  camera.up.set(...view.up);
  camera.lookAt(...view.poi);
  camera.updateMatrixWorld();
  const poiDistance = camera.position.distanceTo(new THREE.Vector3(...view.poi));
  updateClipPlanes(camera, content, poiDistance);

  const showPath = params.get('path') !== '0';
  const samples = showPath ? await samplePath(manifest).catch((e: unknown) => (console.error(e), null)) : null;
  const eyePath = new CameraRelativePath({ color: 0x3d7bff, dotSizePx: 4 });
  const poiPath = new CameraRelativePath({ color: 0xff4d4d, dotSizePx: 4 });
  if (samples) {
    eyePath.setPositions(samples, 13, 1);
    poiPath.setPositions(samples, 13, 4);
  } else {
    eyePath.setPositions(keys.flatMap((k) => k.eye));
    poiPath.setPositions(keys.flatMap((k) => k.poi));
  }
  if (showPath) scene.add(eyePath.object, poiPath.object);
  eyePath.update(camera);
  poiPath.update(camera);

  const glyph = new THREE.SphereGeometry(0.5, 16, 8);
  const glyphMaterial = new THREE.MeshBasicMaterial({ color: 0xffffff });
  const glyphs = keys.map((k) => {
    const g = new THREE.Mesh(glyph, glyphMaterial);
    g.position.set(...k.eye);
    if (showPath) scene.add(g);
    return g;
  });
  for (const g of glyphs) keepScreenSize(g, camera, 720, 10);

  renderer.render(scene, camera);
  Object.assign(globalThis, { preview: { scene, camera, renderer, THREE } });
  const label = document.getElementById('label') as HTMLDivElement;
  label.textContent = `${manifest.name} — view ${viewParam} — near ${camera.near.toExponential(2)} far ${camera.far.toExponential(2)} — path: ${samples ? 'core samples' : 'keyframe polyline (core not loaded)'}`;
  document.body.dataset.ready = 'true';
}

main().catch((error: unknown) => {
  document.body.textContent = `Preview failed: ${errorMessage(error)}`;
  document.body.dataset.ready = 'error';
});
