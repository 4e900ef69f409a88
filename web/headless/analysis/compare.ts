/**
 * Side-by-side methods: the same keyframes interpolated by every method, with
 * each path's image-flow speed curve and a summary (the paper's Fig. 5 / 10b).
 *
 * Speed is the core's image-flow speed, sqrt(ċᵀ M̄ ċ) with the paper's metric
 * (Eq. 22), in metric units per second of path time. Metric units: a shift of
 * the view by its own width, a zoom by a factor e², or a turn by √6 rad each
 * count as 1 (see docs/analysis.md).
 */
import type { Core } from '../core/index';
import { sampleTimes } from '../core/layout';
import { METHODS, type DocumentSettings, type Keyframe, type Method, type Settings } from '../model/document';
import { buildTimeWarp, evenTimes, isIdentityTiming, samplePlayback } from './timing';

/** Samples per method: equally spaced in path time, first and last keyframe times included. */
export const DEFAULT_COMPARE_SAMPLES = 2048;
/** The ratio ignores this fraction of the duration at each end (one-sided differences, eased baselines). */
export const RATIO_END_TRIM = 0.01;

export interface SpeedSummary {
  /** Metric length of the path, ∫ speed dt (trapezoid), metric units. */
  length: number;
  /** Largest speed over the trimmed range, metric units per second. */
  maxSpeed: number;
  /** Smallest speed over the trimmed range, metric units per second. */
  minSpeed: number;
  /**
   * maxSpeed / minSpeed over the samples whose time lies within the duration
   * shortened by RATIO_END_TRIM at each end. 1 = perfectly even; Infinity when
   * the camera stops inside that range while moving elsewhere; 1 for a path
   * that does not move at all.
   */
  ratio: number;
}

/** A speed curve: sample times and the image-flow speed at each, with its summary. */
export interface SpeedCurve {
  /** Sample times, seconds (path time, or playback time for re-timed samples). */
  times: Float64Array;
  /** Image-flow speed at each time, metric units per second. */
  speeds: Float64Array;
  summary: SpeedSummary;
}

export interface MethodCurve extends SpeedCurve {
  method: Method;
  /** The samples (web/headless/core/layout.ts), e.g. for a ghost path. */
  samples: Float64Array;
}

/**
 * Every method in `methods` (default: all four) on `keys` (≥ 2, sorted) with the
 * other settings from `settings`. One sampling call and one speed call per method.
 * Throws the core's CoreError on keyframes the core refuses.
 */
export function compareMethods(
  core: Core,
  keys: readonly Keyframe[],
  settings: Settings,
  count: number = DEFAULT_COMPARE_SAMPLES,
  methods: readonly Method[] = METHODS,
): MethodCurve[] {
  return methods.map((method) => methodCurve(core, method, core.sampleUniform(keys, { ...settings, method }, count)));
}

/**
 * Every method on `keys` with the document's timing applied to each (its own warp),
 * `count` samples at equal playback steps; times and speeds are per playback second.
 * Keyframe timing without holds, eases or limit is exactly {@link compareMethods} (playback time = path time).
 */
export function compareWithTiming(core: Core, keys: readonly Keyframe[], settings: DocumentSettings, count = DEFAULT_COMPARE_SAMPLES): MethodCurve[] {
  if (isIdentityTiming(keys, settings)) return compareMethods(core, keys, settings, count);
  return METHODS.map((method) => {
    const methodSettings = { ...settings, method };
    const warp = buildTimeWarp(core, keys, methodSettings);
    return methodCurve(core, method, samplePlayback(core, keys, methodSettings, warp, evenTimes(warp.start, warp.end, count)));
  });
}

/** The speed curve of core samples: their times and image-flow speeds, with its summary. */
export function speedCurveOf(core: Pick<Core, 'imageFlowSpeed'>, samples: Float64Array): SpeedCurve {
  const speeds = core.imageFlowSpeed(samples);
  const times = sampleTimes(samples);
  return { times, speeds, summary: summarizeSpeeds(times, speeds) };
}

function methodCurve(core: Core, method: Method, samples: Float64Array): MethodCurve {
  return { method, samples, ...speedCurveOf(core, samples) };
}

/** The {@link SpeedSummary} of a speed curve (times increasing, seconds). */
export function summarizeSpeeds(times: Float64Array, speeds: Float64Array): SpeedSummary {
  const n = times.length;
  let length = 0;
  for (let i = 1; i < n; i++) length += 0.5 * (speeds[i - 1]! + speeds[i]!) * (times[i]! - times[i - 1]!);
  if (n === 0) return { length: 0, maxSpeed: 0, minSpeed: 0, ratio: 1 };
  const start = times[0]!;
  const end = times[n - 1]!;
  const trim = RATIO_END_TRIM * (end - start);
  let maxSpeed = 0;
  let minSpeed = Infinity;
  for (let i = 0; i < n; i++) {
    const t = times[i]!;
    if (n > 2 && (t < start + trim || t > end - trim)) continue;
    maxSpeed = Math.max(maxSpeed, speeds[i]!);
    minSpeed = Math.min(minSpeed, speeds[i]!);
  }
  const ratio = maxSpeed === 0 ? 1 : maxSpeed / minSpeed; // minSpeed 0 → Infinity
  return { length, maxSpeed, minSpeed, ratio };
}

/** One line for the UI, e.g. `length 12.3 · speed max/min 1.02`. */
export function formatSummary(summary: SpeedSummary): string {
  const ratio = Number.isFinite(summary.ratio) ? summary.ratio.toPrecision(3) : '∞ (stops)';
  return `length ${summary.length.toPrecision(3)} · speed max/min ${ratio}`;
}
