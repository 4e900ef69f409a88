/**
 * Flat array layouts of the wasm boundary (mirrors core-wasm/src/lib.rs), and the
 * one reader of the sample layout: every module that reads samples goes through
 * `SAMPLE` / the functions below, never through hand-written offsets.
 *
 * Keyframes in, `KEY_STRIDE` numbers each: time (s), POI xyz, eye offset xyz
 * (`eye − POI`, so extreme zooms keep their precision), up xyz, vertical FOV (rad).
 * Samples out, `SAMPLE_STRIDE` numbers each: time (s), eye xyz, POI xyz,
 * three.js camera quaternion xyzw, s (view width at the POI), vertical FOV (rad).
 * Worked example: sample `i`'s eye is `samples.subarray(13*i + 1, 13*i + 4)`,
 * i.e. `sampleOffset(i, 'eye')` onwards (three.js: `v.fromArray(samples, sampleOffset(i, 'eye'))`).
 */
import type { Vec3 } from '../model/document';

export const KEY_STRIDE = 11;
export const SAMPLE_STRIDE = 13;
export const GAP_STRIDE = 5;
export const MSR_STRIDE = 13;

/** Offsets inside one keyframe record (also the inserted keyframes of fixGaps). */
export const KEY = Object.freeze({ time: 0, poi: 1, eyeOffset: 4, up: 7, vfov: 10 });

/** Offsets inside one sample. */
export const SAMPLE = Object.freeze({ time: 0, eye: 1, poi: 4, quaternion: 7, scale: 11, vfov: 12 });
export type SampleField = keyof typeof SAMPLE;

/** Unit quaternion `(x, y, z, w)`, three.js / glTF order. */
export type Quat = [number, number, number, number];

/** Number of samples in `samples`; throws a RangeError when the length is not a whole number of samples. */
export function sampleCount(samples: ArrayLike<number>): number {
  if (samples.length % SAMPLE_STRIDE !== 0) {
    throw new RangeError(`samples length ${samples.length} is not a multiple of the stride ${SAMPLE_STRIDE}`);
  }
  return samples.length / SAMPLE_STRIDE;
}

/** Index of `field` of sample `i` in the flat array. */
export function sampleOffset(i: number, field: SampleField): number {
  return i * SAMPLE_STRIDE + SAMPLE[field];
}

/** Sample `i`'s time, seconds. */
export function sampleTime(samples: ArrayLike<number>, i: number): number {
  return samples[sampleOffset(i, 'time')]!;
}

/** Sample `i`'s eye (copy). */
export function sampleEye(samples: ArrayLike<number>, i: number): Vec3 {
  return vec3At(samples, sampleOffset(i, 'eye'));
}

/** Sample `i`'s POI (copy). */
export function samplePoi(samples: ArrayLike<number>, i: number): Vec3 {
  return vec3At(samples, sampleOffset(i, 'poi'));
}

/** Sample `i`'s three.js camera quaternion (copy). */
export function sampleQuaternion(samples: ArrayLike<number>, i: number): Quat {
  const o = sampleOffset(i, 'quaternion');
  return [samples[o]!, samples[o + 1]!, samples[o + 2]!, samples[o + 3]!];
}

/** The time of every sample, seconds. */
export function sampleTimes(samples: ArrayLike<number>): Float64Array {
  const times = new Float64Array(sampleCount(samples));
  for (let i = 0; i < times.length; i++) times[i] = sampleTime(samples, i);
  return times;
}

function vec3At(a: ArrayLike<number>, o: number): Vec3 {
  return [a[o]!, a[o + 1]!, a[o + 2]!];
}

/**
 * Index of the first sample that is not a usable camera — a non-finite number in any
 * field, or a zero quaternion — or -1 when every sample is usable.
 */
export function firstNonFiniteSample(samples: ArrayLike<number>): number {
  const n = sampleCount(samples);
  for (let i = 0; i < n; i++) {
    const o = i * SAMPLE_STRIDE;
    for (let j = 0; j < SAMPLE_STRIDE; j++) if (!Number.isFinite(samples[o + j]!)) return i;
    const q = o + SAMPLE.quaternion;
    if (samples[q]! === 0 && samples[q + 1]! === 0 && samples[q + 2]! === 0 && samples[q + 3]! === 0) return i;
  }
  return -1;
}
