/**
 * Where the eye path passes through scene geometry (the paper's gallery and
 * rover examples needed extra keyframes for exactly this, Figs. 6–7).
 *
 * Each step between consecutive eye samples is cast as a ray both ways: a
 * forward hit is the eye entering a surface, a backward hit leaving it (rays
 * only hit front faces of single-sided meshes, so one direction alone would
 * miss the exit). Entries and exits are paired into time intervals.
 */
import * as THREE from 'three';
import { sampleCount, sampleOffset, sampleTime } from '../../../headless/core/layout';
import type { Vec3 } from '../../../headless/model/document';

export interface PathCollision {
  /** Seconds: the step where the eye enters geometry, and where it is out again. */
  start: number;
  end: number;
  /** Where the eye path first meets the surface (world units). */
  point: Vec3;
}

/** At most this many ray steps per path (samples are thinned beyond it). */
export const MAX_COLLISION_STEPS = 800;

const raycaster = new THREE.Raycaster();
const origin = new THREE.Vector3();
const target = new THREE.Vector3();
const direction = new THREE.Vector3();

interface Crossing {
  time: number;
  entering: boolean;
  point: Vec3;
}

function firstHit(meshes: THREE.Object3D[], from: THREE.Vector3, to: THREE.Vector3): THREE.Vector3 | null {
  direction.subVectors(to, from);
  const length = direction.length();
  if (!(length > 0)) return null;
  raycaster.set(from, direction.divideScalar(length));
  raycaster.near = 0;
  raycaster.far = length;
  return raycaster.intersectObjects(meshes, false)[0]?.point ?? null;
}

/** The visible meshes under `root` (sprites and points are markers, not surfaces a camera can hit). */
function visibleMeshes(root: THREE.Object3D): THREE.Object3D[] {
  const meshes: THREE.Object3D[] = [];
  root.traverseVisible((o) => {
    if ((o as THREE.Mesh).isMesh) meshes.push(o);
  });
  return meshes;
}

/** Intervals where the eye path (core samples) is inside or crosses `root`'s meshes. */
export function findEyeCollisions(samples: Float64Array, root: THREE.Object3D): PathCollision[] {
  const n = sampleCount(samples);
  if (n < 2) return [];
  root.updateMatrixWorld(true);
  const meshes = visibleMeshes(root);
  if (meshes.length === 0) return [];
  const every = Math.max(1, Math.ceil((n - 1) / MAX_COLLISION_STEPS));
  const at = (i: number, v: THREE.Vector3) => v.fromArray(samples, sampleOffset(i, 'eye'));
  const time = (i: number) => sampleTime(samples, i);
  const crossings: Crossing[] = [];
  for (let i = 0; i < n - 1; i += every) {
    const j = Math.min(n - 1, i + every);
    at(i, origin);
    at(j, target);
    const enter = firstHit(meshes, origin, target);
    if (enter) crossings.push({ time: time(i), entering: true, point: [enter.x, enter.y, enter.z] });
    const exit = firstHit(meshes, target, origin);
    if (exit) crossings.push({ time: time(j), entering: false, point: [exit.x, exit.y, exit.z] });
  }
  const result: PathCollision[] = [];
  let open: PathCollision | null = null;
  for (const c of crossings) {
    if (c.entering) {
      if (!open) open = { start: c.time, end: c.time, point: c.point };
      else open.end = c.time;
    } else if (open) {
      open.end = c.time;
      result.push(open);
      open = null;
    } else {
      // Leaving without an entry: the path starts inside (or the mesh is single-sided).
      result.push({ start: c.time, end: c.time, point: c.point });
    }
  }
  if (open) result.push(open);
  // Crossings in neighbouring steps (a sample exactly on a surface is hit by both of its steps) are one event.
  const step = time(Math.min(n - 1, every)) - time(0);
  return result.reduce<PathCollision[]>((merged, c) => {
    const last = merged[merged.length - 1];
    if (last && c.start <= last.end + 1.5 * step) last.end = Math.max(last.end, c.end);
    else merged.push({ ...c });
    return merged;
  }, []);
}
