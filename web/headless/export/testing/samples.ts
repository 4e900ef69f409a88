/**
 * Test-only sample arrays in the core's layout (stride 13), built with three.js look-at so
 * the exporter tests do not depend on the wasm core: an eye on a helix around a moving POI,
 * with a varying vertical FOV and a rotation that passes through quaternion sign flips.
 */
import * as THREE from 'three';
import { SAMPLE_STRIDE } from '../pose';

export interface TestPathOptions {
  frames?: number;
  fps?: number;
  /** Added to every eye and POI (to test large coordinates). */
  offset?: [number, number, number];
  /** Helix radius, scene units. */
  radius?: number;
}

export function lookAtSamples(options: TestPathOptions = {}): Float64Array {
  const frames = options.frames ?? 61;
  const fps = options.fps ?? 30;
  const [ox, oy, oz] = options.offset ?? [0, 0, 0];
  const radius = options.radius ?? 5;
  const out = new Float64Array(frames * SAMPLE_STRIDE);
  const m = new THREE.Matrix4();
  const q = new THREE.Quaternion();
  for (let i = 0; i < frames; i++) {
    const t = 0.5 + i / fps; // first key time deliberately non-zero
    const a = (i / (frames - 1)) * 2.2 * Math.PI; // more than a full turn
    const poi = new THREE.Vector3(ox + 0.3 * Math.sin(a), oy + 0.2 * i / frames, oz);
    const eye = new THREE.Vector3(ox + radius * Math.cos(a), oy + 1 + 0.5 * Math.sin(2 * a), oz + radius * Math.sin(a));
    m.lookAt(eye, poi, new THREE.Vector3(0, 1, 0));
    q.setFromRotationMatrix(m);
    const vfov = THREE.MathUtils.degToRad(40 + 15 * Math.sin(a));
    out.set([t, eye.x, eye.y, eye.z, poi.x, poi.y, poi.z, q.x, q.y, q.z, q.w, eye.distanceTo(poi), vfov], i * SAMPLE_STRIDE);
  }
  return out;
}
