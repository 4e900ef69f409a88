/**
 * The point-cloud benchmark page (scripts/bench/points.mjs drives it): a 10,000,000-point
 * coloured terrain scan 1e6 units from the origin, drawn by the editor's own renderer
 * (createRenderer: log depth, pixel ratio 1) at 1280×720 with the whole cloud in view.
 * `window.__optflowcamPoints`:
 *   build(count)       builds the cloud (the time is reported, not benchmarked);
 *   frame()            one frame: render + a 1-pixel readPixels so the GPU has finished (ms);
 *   pick(b, n)         b batches of n picks through random pixels of the view (ms per pick, per batch).
 */
import * as THREE from 'three';
import { buildPointCloud } from '../../../web/browser/render/points/pointCloudObject';
import type { PointCloud } from '../../../web/browser/render/points/pointCloud';
import { createRenderer, SHOT_BACKGROUND } from '../../../web/browser/render/renderer';
import { seededRandom } from '../../../web/browser/render/scenes/procedural';

const canvas = document.getElementById('view') as HTMLCanvasElement;
const renderer = createRenderer(canvas);
renderer.setPixelRatio(1);
renderer.setSize(1280, 720, false);
const scene = new THREE.Scene();
scene.background = new THREE.Color(SHOT_BACKGROUND);
const camera = new THREE.PerspectiveCamera(50, 1280 / 720, 1, 1e5);
const OFFSET = 1e6;
let cloud: PointCloud | null = null;

function build(count: number): number {
  const start = performance.now();
  const random = seededRandom(42);
  const positions = new Float64Array(count * 3);
  const colors = new Uint8Array(count * 3);
  for (let i = 0; i < count; i++) {
    const x = random() * 1000 - 500;
    const z = random() * 1000 - 500;
    const y = 20 * Math.sin(x / 60) * Math.cos(z / 45) + 3 * random();
    positions[3 * i] = OFFSET + x;
    positions[3 * i + 1] = y;
    positions[3 * i + 2] = OFFSET + z;
    colors[3 * i] = 90 + y * 3;
    colors[3 * i + 1] = 120 + y * 2;
    colors[3 * i + 2] = 80;
  }
  cloud = buildPointCloud({ positions, colors, count }, 'bench');
  scene.add(cloud.object);
  camera.position.set(OFFSET - 700, 600, OFFSET + 700);
  camera.lookAt(OFFSET, 0, OFFSET);
  camera.updateMatrixWorld();
  return performance.now() - start;
}

const pixel = new Uint8Array(4);
function frame(): number {
  const start = performance.now();
  renderer.render(scene, camera);
  const gl = renderer.getContext();
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  return performance.now() - start;
}

/**
 * `batches` × `perBatch` picks through random pixels of the view; ms per pick for each batch
 * (a batch is timed as a whole: the page is not cross-origin isolated, so performance.now is coarse).
 */
function pick(batches: number, perBatch: number): { ms: number[]; hits: number } {
  const random = seededRandom(7);
  const raycaster = new THREE.Raycaster();
  const pixelAngle = THREE.MathUtils.degToRad(camera.fov) / 720;
  const ms: number[] = [];
  let hits = 0;
  for (let b = 0; b < batches; b++) {
    const rays = Array.from({ length: perBatch }, () => {
      raycaster.setFromCamera(new THREE.Vector2(random() * 1.6 - 0.8, random() * 1.6 - 0.8), camera);
      return raycaster.ray.clone();
    });
    const start = performance.now();
    for (const ray of rays) if (cloud!.pick(ray, pixelAngle)) hits++;
    ms.push((performance.now() - start) / perBatch);
  }
  return { ms, hits };
}

declare global {
  interface Window { __optflowcamPoints: { build: typeof build; frame: typeof frame; pick: typeof pick } }
}
window.__optflowcamPoints = { build, frame, pick };
