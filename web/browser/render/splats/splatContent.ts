/**
 * A Gaussian-splat scene as SceneContent: Spark's `SplatMesh` (decoded in Spark's worker from
 * the file's bytes) under a group with its `SplatSentinel` (sparkHost.ts), its bounds, and the
 * two things splats add to the scene protocol — `pick` (Spark's raycast: the nearest splat whose
 * ellipsoid the ray meets, opacity ≥ MIN_PICK_OPACITY) and `settle` (wait for the sort).
 *
 * Bounds: a capture has a dense subject and a sparse halo (sky, floaters). `bounds` holds every
 * splat centre (so clip planes never cut the sky); `focus` — what framing aims at — is a sphere
 * around the median centre holding FOCUS_FRACTION of the splats.
 */
import * as THREE from 'three';
import { SplatMesh, SplatFileType } from '@sparkjsdev/spark';
import { sceneContent, type SceneContent } from '../scenes/sceneContent';
import { SplatSentinel } from './sparkHost';

export { SplatFileType };

/** Splats whose opacity is below this are transparent to picking (floaters, haze). */
const MIN_PICK_OPACITY = 0.05;
/** Share of the splats the framing sphere holds. */
const FOCUS_FRACTION = 0.9;
/** Splat centres sampled for the framing sphere. */
const FOCUS_SAMPLES = 100_000;
/** Smallest detail worth zooming to, as a fraction of the focus radius. */
const MIN_FEATURE_FRACTION = 1e-5;

export interface SplatContent extends SceneContent {
  readonly mesh: SplatMesh;
  readonly count: number;
}

/** Decodes `bytes` (a format Spark reads: .ply, .spz v2/v3, .splat, .ksplat, .sog) into a splat scene; throws an Error with Spark's reason. */
export async function buildSplatContent(bytes: Uint8Array, fileType: SplatFileType, fileName: string): Promise<SplatContent> {
  const mesh = new SplatMesh({ fileBytes: bytes, fileType, fileName, raycastable: true, minRaycastOpacity: MIN_PICK_OPACITY });
  try {
    await mesh.initialized;
  } catch (error) {
    mesh.dispose();
    throw new Error(`Spark could not decode it: ${error instanceof Error ? error.message : String(error)}`);
  }
  const count = mesh.packedSplats?.numSplats ?? mesh.extSplats?.numSplats ?? 0;
  if (count === 0) {
    mesh.dispose();
    throw new Error('It holds no splats.');
  }
  const { bounds, focus } = splatBounds(mesh, count);
  const sentinel = new SplatSentinel();
  const root = new THREE.Group();
  root.name = `file:${fileName}`;
  root.add(sentinel, mesh);
  const base = sceneContent(root, bounds, Math.max(focus.radius, Number.MIN_VALUE) * MIN_FEATURE_FRACTION);
  const raycaster = new THREE.Raycaster();
  const content: SplatContent = {
    ...base,
    mesh,
    count,
    focus,
    pick(ray) {
      raycaster.ray.copy(ray);
      raycaster.near = 0;
      raycaster.far = Infinity;
      root.updateMatrixWorld();
      const hits: THREE.Intersection[] = [];
      mesh.raycast(raycaster, hits);
      let best: THREE.Intersection | null = null;
      for (const hit of hits) if (hit.distance > 0 && (!best || hit.distance < best.distance)) best = hit;
      return best ? ray.at(best.distance, new THREE.Vector3()) : null;
    },
    settle: (renderer, scene, camera) => sentinel.settle(renderer, scene, camera),
    setRedraw(redraw) {
      sentinel.redraw = redraw;
    },
    dispose() {
      mesh.dispose();
      sentinel.release();
    },
  };
  return content;
}

/** Every centre's bounding sphere, and the framing sphere (FOCUS_FRACTION of the splats around the median centre). */
function splatBounds(mesh: SplatMesh, count: number): { bounds: SceneContent['bounds']; focus: SceneContent['bounds'] } {
  const box = new THREE.Box3();
  const step = Math.max(1, Math.floor(count / FOCUS_SAMPLES));
  const xs: number[] = [];
  const ys: number[] = [];
  const zs: number[] = [];
  const sampled: THREE.Vector3[] = [];
  mesh.forEachSplat((index, center) => {
    box.expandByPoint(center);
    if (index % step === 0) {
      xs.push(center.x);
      ys.push(center.y);
      zs.push(center.z);
      sampled.push(center.clone());
    }
  });
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const median = (v: number[]) => v.sort((a, b) => a - b)[Math.floor(v.length / 2)] ?? 0;
  const centre = new THREE.Vector3(median(xs), median(ys), median(zs));
  const distances = sampled.map((p) => p.distanceTo(centre)).sort((a, b) => a - b);
  const radius = distances[Math.min(distances.length - 1, Math.floor(distances.length * FOCUS_FRACTION))] ?? sphere.radius;
  const world = mesh.matrixWorld;
  const toWorld = (c: THREE.Vector3): [number, number, number] => {
    const p = c.clone().applyMatrix4(world);
    return [p.x, p.y, p.z];
  };
  return { bounds: { center: toWorld(sphere.center), radius: sphere.radius }, focus: { center: toWorld(centre), radius: Math.max(radius, sphere.radius * 1e-6) } };
}
