/**
 * Reading camera poses out of the core's sample array, and the little quaternion math the
 * exporters need.
 *
 * Conventions (ARCHITECTURE.md): world right-handed, Y up; the quaternion is the three.js
 * camera's world rotation `(x, y, z, w)`; the camera looks down its local −Z with local +Y
 * up. The sample layout is read through web/headless/core/layout.ts. All math in f64.
 */
import { SAMPLE, sampleCount, sampleEye, samplePoi, sampleQuaternion, sampleTime, SAMPLE_STRIDE, type Quat } from '../core/layout';
import type { Vec3 } from '../model/document';

export { sampleCount, SAMPLE_STRIDE, type Quat };

/** One camera state at one instant, as the core produced it. */
export interface CameraPose {
  /** Seconds. */
  time: number;
  eye: Vec3;
  poi: Vec3;
  quaternion: Quat;
  /** Paper's view width at the POI distance (scene units). */
  s: number;
  /** Vertical field of view, radians. */
  vfovRad: number;
}

/** Sample `i` as a structured pose (copies; safe to keep). */
export function poseAt(samples: Float64Array, i: number): CameraPose {
  const o = SAMPLE_STRIDE * i;
  if (i < 0 || o + SAMPLE_STRIDE > samples.length) throw new RangeError(`sample ${i} is out of range (${samples.length / SAMPLE_STRIDE} samples)`);
  return {
    time: sampleTime(samples, i),
    eye: sampleEye(samples, i),
    poi: samplePoi(samples, i),
    quaternion: sampleQuaternion(samples, i),
    s: samples[o + SAMPLE.scale]!,
    vfovRad: samples[o + SAMPLE.vfov]!,
  };
}

/** Samples per part of a text export: about 0.3 MB of CSV, 0.6 MB of baked JSON. */
export const SAMPLES_PER_PART = 1000;

/**
 * `render(i)` of every sample, joined into parts of SAMPLES_PER_PART samples: a text
 * export of any length without one giant string (and the CLI writes each part as it comes).
 */
export function* sampleParts(samples: Float64Array, render: (i: number) => string): Generator<string> {
  const n = sampleCount(samples);
  for (let start = 0; start < n; start += SAMPLES_PER_PART) {
    let part = '';
    for (let i = start; i < Math.min(n, start + SAMPLES_PER_PART); i++) part += render(i);
    yield part;
  }
}

/** All samples as poses (small paths and tests; exporters read sample by sample). */
export function posesOf(samples: Float64Array): CameraPose[] {
  const n = sampleCount(samples);
  return Array.from({ length: n }, (_, i) => poseAt(samples, i));
}

/** `v` rotated by the unit quaternion `q` (v' = q v q*). */
export function rotate(q: Quat, v: Vec3): Vec3 {
  const [x, y, z, w] = q;
  // t = 2 (q.xyz × v); v' = v + w t + q.xyz × t
  const tx = 2 * (y * v[2] - z * v[1]);
  const ty = 2 * (z * v[0] - x * v[2]);
  const tz = 2 * (x * v[1] - y * v[0]);
  return [
    v[0] + w * tx + (y * tz - z * ty),
    v[1] + w * ty + (z * tx - x * tz),
    v[2] + w * tz + (x * ty - y * tx),
  ];
}

/** The camera's up vector in world space: its local +Y. */
export function cameraUp(q: Quat): Vec3 {
  return rotate(q, [0, 1, 0]);
}

/** The camera's unit view direction in world space: its local −Z. */
export function cameraForward(q: Quat): Vec3 {
  return rotate(q, [0, 0, -1]);
}

export function dot4(a: Quat, b: Quat): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
}

export function distance(a: Vec3, b: Vec3): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

/** Degrees from radians. */
export function degrees(rad: number): number {
  return (rad * 180) / Math.PI;
}

/** Frame number of a time at `fps`: `round(t·fps)` (ARCHITECTURE.md: only exporters round). */
export function frameOf(time: number, fps: number): number {
  return Math.round(time * fps);
}
