/**
 * Playback timing: the warp from playback time u to path time t (both seconds).
 *
 * The path (where the camera can be) is the interpolation's; timing only
 * decides *when* it is where, so no warp changes the path's shape. Playback
 * spans the same interval as the keyframes, [first key time, last key time],
 * and every warp keeps both ends exactly.
 *
 * With x = (u − start) / duration the normalised playback time:
 * - `keyframes`: t = start + duration · e(x);
 * - `constant-speed`: t = S⁻¹(e(x) · L), S the metric arc length (arcLength.ts)
 *   and L the path's metric length, so the image-flow speed is L / duration
 *   everywhere (times the ease's slope);
 * where e is the ease: the identity for `none`, smootherstep for `in-out`.
 * `keyframes` with `none` is the identity: pathTime(u) === u.
 */
import type { Core, CorePath } from '../core/index';
import { sampleOffset } from '../core/layout';
import type { DocumentSettings, Keyframe, Timing } from '../model/document';
import { arcLengthAt, measureArcLength, timeAtArcLength, type ArcLengthTable, type PathMeasurer } from './arcLength';
import { inverseSmootherstep, smootherstep } from './ease';

export interface TimeWarp {
  /** The timing this warp implements (as in the document, or the fallback, see {@link buildTimeWarp}). */
  readonly timing: Timing;
  /** True for keyframe timing without easing: pathTime(u) === u exactly. */
  readonly identity: boolean;
  /** First keyframe time, seconds: playback and path both start here. */
  readonly start: number;
  /** Last keyframe time, seconds: playback and path both end here. */
  readonly end: number;
  /** Metric length of the path (metric units); 0 when not measured (keyframe timing) or fewer than 2 keys. */
  readonly metricLength: number;
  /** Path time (seconds) at playback time `u` (seconds; clamped to [start, end] unless identity). */
  pathTime(u: number): number;
  /** {@link pathTime} of each playback time. */
  pathTimes(us: Float64Array): Float64Array;
  /** Playback time (seconds) at which the camera is at keyframe `i` (time order). */
  playbackTimeOfKey(i: number): number;
}

/**
 * The warp for `settings.timing` on `keys` (sorted by time, as in a document).
 * `constant-speed` measures the path's arc length in the core (one call; give
 * the CorePath the caller holds for these keys, or a core that builds one;
 * null will do for the other timings, which measure nothing);
 * rebuild the warp whenever the keyframes or the settings change. A path that
 * does not move in the metric (length 0), or fewer than 2 keys, falls back to
 * keyframe timing with the same ease. Throws the core's CoreError on keyframes
 * the core refuses.
 */
export function buildTimeWarp(core: PathMeasurer | CorePath | null, keys: readonly Keyframe[], settings: DocumentSettings): TimeWarp {
  const { mode, ease } = settings.timing;
  const start = keys[0]?.time ?? 0;
  const end = keys[keys.length - 1]?.time ?? start;
  if (mode === 'constant-speed' && keys.length >= 2 && !core) throw new RangeError('constant-speed timing needs the core to measure the path');
  const table = mode === 'constant-speed' && keys.length >= 2 && core ? measureArcLength(core, keys, settings) : undefined;
  if (table && table.total > 0) return arcLengthWarp(keys, table, ease);
  if (ease === 'none') return identityWarp(keys, start, end);
  return easedKeyframeWarp(keys, start, end);
}

/** `count` playback times from `warp.start` to `warp.end`, equally spaced, both ends exact (count ≥ 2; 1 gives start). */
export function evenTimes(start: number, end: number, count: number): Float64Array {
  const out = new Float64Array(Math.max(0, Math.floor(count)));
  const last = out.length - 1;
  for (let i = 0; i <= last; i++) out[i] = i === last && last > 0 ? end : start + ((end - start) * i) / Math.max(1, last);
  return out;
}

/**
 * Samples for playback: the path at `warp.pathTimes(playbackTimes)`, with the
 * samples' time field (offset 0) set to the playback time. So
 * `core.imageFlowSpeed(result)` is the perceived speed per playback second, and
 * exporters that frame by `round(time · fps)` frame playback. Layout: web/headless/core/layout.ts.
 */
export function samplePlayback(core: Pick<Core, 'samplePath'> | CorePath, keys: readonly Keyframe[], settings: DocumentSettings, warp: TimeWarp, playbackTimes: Float64Array): Float64Array {
  const pathTimes = warp.pathTimes(playbackTimes);
  const samples = 'sampleAt' in core ? core.sampleAt(pathTimes) : core.samplePath(keys, settings, pathTimes);
  for (let i = 0; i < playbackTimes.length; i++) samples[sampleOffset(i, 'time')] = playbackTimes[i]!;
  return samples;
}

function identityWarp(keys: readonly Keyframe[], start: number, end: number): TimeWarp {
  return {
    timing: { mode: 'keyframes', ease: 'none' },
    identity: true,
    start,
    end,
    metricLength: 0,
    pathTime: (u) => u,
    pathTimes: (us) => us.slice(),
    playbackTimeOfKey: (i) => keyTime(keys, i),
  };
}

function easedKeyframeWarp(keys: readonly Keyframe[], start: number, end: number): TimeWarp {
  const span = end - start;
  const pathTime = (u: number): number => {
    const x = fraction(u, start, span);
    return x <= 0 ? start : x >= 1 ? end : start + span * smootherstep(x);
  };
  return {
    timing: { mode: 'keyframes', ease: 'in-out' },
    identity: false,
    start,
    end,
    metricLength: 0,
    pathTime,
    pathTimes: (us) => us.map(pathTime),
    playbackTimeOfKey: (i) => fromFraction(inverseSmootherstep(fraction(keyTime(keys, i), start, span)), start, end),
  };
}

function arcLengthWarp(keys: readonly Keyframe[], table: ArcLengthTable, ease: Timing['ease']): TimeWarp {
  const start = keys[0]!.time;
  const end = keys[keys.length - 1]!.time;
  const span = end - start;
  const total = table.total;
  const e = ease === 'in-out' ? smootherstep : (x: number) => x;
  const eInverse = ease === 'in-out' ? inverseSmootherstep : (y: number) => y;
  const pathTime = (u: number): number => {
    const x = fraction(u, start, span);
    return x <= 0 ? start : x >= 1 ? end : timeAtArcLength(table, e(x) * total);
  };
  // Keyframe times are nodes of the table, so their arc lengths are the nodes' values.
  const keyLengths = keys.map((k) => arcLengthAt(table, k.time));
  return {
    timing: { mode: 'constant-speed', ease },
    identity: false,
    start,
    end,
    metricLength: total,
    pathTime,
    pathTimes: (us) => us.map(pathTime),
    playbackTimeOfKey: (i) => {
      const s = keyLengths[checkedIndex(keys, i)]!;
      return fromFraction(eInverse(s / total), start, end);
    },
  };
}

/** (u − start) / span, 0 for an empty span. */
function fraction(u: number, start: number, span: number): number {
  return span > 0 ? (u - start) / span : 0;
}

/** start + x · (end − start), exact at x = 0 and x = 1. */
function fromFraction(x: number, start: number, end: number): number {
  return x <= 0 ? start : x >= 1 ? end : start + x * (end - start);
}

function checkedIndex(keys: readonly Keyframe[], i: number): number {
  if (!Number.isInteger(i) || i < 0 || i >= keys.length) {
    throw new RangeError(`Keyframe index ${i} is out of range; there are ${keys.length} keyframes.`);
  }
  return i;
}

function keyTime(keys: readonly Keyframe[], i: number): number {
  return keys[checkedIndex(keys, i)]!.time;
}
