/**
 * Playback timing: the warp from playback time u to path time t (both seconds).
 *
 * The path (where the camera can be) is the interpolation's, its knots the keyframes'
 * `time`s; timing only decides *when* it is where, so no warp changes the path's shape.
 *
 * The timing points are the keyframes, and for a loop (settings.loop, model/time.ts
 * `pathEnd`) one more: the **closing point** at the loop end, which is keyframe 0 again.
 * The camera arrives there with keyframe 0's `easeIn`; keyframe 0 at the start keeps its
 * `easeOut` and its `hold` (held at the start of playback), so on repeat the camera
 * arrives, holds and leaves again. An open path ignores the first key's ease-in and the
 * last key's ease-out (nothing arrives at the one, nothing leaves the other).
 *
 * Playback is a sequence of **runs** and **holds**. A point is a rest point when it is
 * the first or the last, or has a hold, an ease in or an ease out; a run is the motion
 * between two consecutive rest points, a hold the keyframe's `hold` seconds after the
 * camera arrives at it (the camera stands exactly at that keyframe). In a run from path
 * time t0 to t1, with x = (u − u0) / P its share of playback time (P its duration) and e
 * its ease (ease.ts `runEase`: the start key's ease-out and the end key's ease-in):
 * - `keyframes`: t = t0 + (t1 − t0) · e(x), P = t1 − t0;
 * - `constant-speed`: t = S⁻¹(S(t0) + e(x) · (S(t1) − S(t0))), S the metric arc length
 *   (arcLength.ts), P = D · ΔS / L with D = path end − first key time and L the path's
 *   metric length — the image-flow speed is L / D everywhere outside eases;
 * - with `maxSpeed`, x runs through a piecewise-linear clock that slows the run where
 *   its speed would exceed the limit (speedLimit.ts): P grows by what the limit needs.
 * Playback starts at the first key time and ends at the path's end (the last key time, or
 * the loop end) plus every hold (plus the limit's extension). Keyframe timing without
 * holds, eases and limit is the exact identity: pathTime(u) === u. A version-2 "Ease
 * in/out" is one run with both strengths 1 (a loop: key 0's ease-out and ease-in): the same
 * smootherstep over [first key, path end], bit for bit (migrate.ts).
 */
import type { Core, CorePath } from '../core/index';
import { sampleOffset } from '../core/layout';
import type { DocumentSettings, Keyframe, Timing } from '../model/document';
import { loopClosing } from '../model/time';
import { arcLengthAt, measureArcLength, timeAtArcLength, type ArcLengthTable, type PathMeasurer } from './arcLength';
import { runEase, type RunEase } from './ease';
import { limitRun, type LimitedClock } from './speedLimit';

/** What the speed limit did to a warp. */
export interface LimitEffect {
  /** The limit, metric units per second. */
  readonly maxSpeed: number;
  /** Seconds the limit added to playback (0 when it never binds). */
  readonly extension: number;
  /** Playback intervals [u0, u1] where it binds, in order. */
  readonly bound: readonly (readonly [number, number])[];
}

export interface TimeWarp {
  /** The timing this warp implements (as in the document, or the fallback, see {@link buildTimeWarp}). */
  readonly timing: Timing;
  /** True for keyframe timing without holds, eases or limit: pathTime(u) === u exactly. */
  readonly identity: boolean;
  /** True when it was built from the path's measured arc length (constant speed, a speed limit): it depends on the path's shape, not only on the times. */
  readonly measured: boolean;
  /** Playback start, seconds: the first keyframe time. */
  readonly start: number;
  /** Playback end, seconds: the path's end plus every hold and the limit's extension. */
  readonly end: number;
  /** First keyframe time and the path's end (the last keyframe time, or a loop's end): the path's own time range, seconds. */
  readonly pathStart: number;
  readonly pathEnd: number;
  /** Metric length of the path (metric units); 0 when not measured or fewer than 2 keys. */
  readonly metricLength: number;
  /** The speed limit's effect; null without a limit (or when the path could not be measured). */
  readonly limit: LimitEffect | null;
  /** Path time (seconds) at playback time `u` (seconds; clamped to [start, end] unless identity). */
  pathTime(u: number): number;
  /** {@link pathTime} of each playback time. */
  pathTimes(us: Float64Array): Float64Array;
  /** Playback time (seconds) at which the camera arrives at keyframe `i` (time order). */
  playbackTimeOfKey(i: number): number;
  /** Playback time (seconds) at which the camera leaves keyframe `i`: its arrival plus its hold. */
  leaveTimeOfKey(i: number): number;
  /**
   * Whether keyframe `i` arrives one-for-one with its time (arrival = time + the holds
   * before it): keyframe timing without a limit, at a rest keyframe or in an uneased run.
   * Then moving the keyframe's time moves its marker by as much (the timeline drags it).
   */
  retimable(i: number): boolean;
}

/**
 * The warp for `settings.timing` and the keyframes' holds and eases on `keys` (sorted by
 * time, as in a document). `constant-speed` and a speed limit measure the path's arc length
 * in the core (one call; give the CorePath the caller holds for these keys, or a core that
 * builds one; null will do for the other timings, which measure nothing); rebuild the warp
 * whenever the keyframes or the settings change. A path that does not move in the metric
 * (length 0), or fewer than 2 keys, plays keyframe timing with the same holds and eases.
 * Throws the core's CoreError on keyframes the core refuses.
 */
export function buildTimeWarp(core: PathMeasurer | CorePath | null, keys: readonly Keyframe[], settings: DocumentSettings): TimeWarp {
  const timing = settings.timing;
  const needsTable = keys.length >= 2 && (timing.mode === 'constant-speed' || timing.maxSpeed !== undefined);
  if (needsTable && !core) {
    throw new RangeError(`${timing.mode === 'constant-speed' ? 'constant-speed timing' : 'a speed limit'} needs the core to measure the path`);
  }
  return timeWarpFromTable(keys, settings, needsTable && core ? measureArcLength(core, keys, settings) : null);
}

/** The settings a warp depends on besides the keyframes: the timing, and the loop's closing segment. */
export type WarpSettings = Pick<DocumentSettings, 'timing' | 'loop'>;

/** {@link buildTimeWarp} with the arc length already measured (`table` may be null when neither constant speed nor a limit needs it). */
export function timeWarpFromTable(keys: readonly Keyframe[], settings: WarpSettings, table: ArcLengthTable | null): TimeWarp {
  const timing = settings.timing;
  const points = timingPoints(keys, settings);
  const start = points[0]?.time ?? 0;
  const end = points[points.length - 1]?.time ?? start;
  const measured = table !== null && table.total > 0 && keys.length >= 2;
  const mode = timing.mode === 'constant-speed' && measured ? 'constant-speed' : 'keyframes';
  const limit = measured && timing.maxSpeed !== undefined ? timing.maxSpeed : undefined;
  if (mode === 'keyframes' && limit === undefined && !points.some(restsOrEases)) return identityWarp(keys, start, end);
  return runWarp(keys, points, { mode, ...(limit === undefined ? {} : { maxSpeed: limit }) }, measured ? table : null);
}

/** Whether any keyframe holds or eases where it counts (an open path's first ease-in and last ease-out do not). */
export function hasHoldsOrEases(keys: readonly Keyframe[], settings: Pick<DocumentSettings, 'loop'>): boolean {
  return timingPoints(keys, settings).some(restsOrEases);
}

/** Whether `settings.timing` with `keys` is the identity warp (keyframe timing, no limit, no holds or eases): playback time is path time. */
export function isIdentityTiming(keys: readonly Keyframe[], settings: WarpSettings): boolean {
  return settings.timing.mode === 'keyframes' && settings.timing.maxSpeed === undefined && !hasHoldsOrEases(keys, settings);
}

/** A timing point: a keyframe, or a loop's closing point (module docs), with the holds and eases that count. */
interface TimingPoint {
  readonly time: number;
  readonly hold: number;
  readonly easeIn: number;
  readonly easeOut: number;
}

/** The keyframes as timing points, plus a loop's closing point (keyframe 0 again at the loop end, with its ease-in). */
function timingPoints(keys: readonly Keyframe[], settings: Pick<DocumentSettings, 'loop'>): TimingPoint[] {
  const n = keys.length;
  const closing = loopClosing(keys, settings);
  const points: TimingPoint[] = keys.map((k, i) => ({
    time: k.time,
    hold: k.hold ?? 0,
    easeIn: i === 0 ? 0 : (k.easeIn ?? 0),
    easeOut: i === n - 1 && closing === null ? 0 : (k.easeOut ?? 0),
  }));
  if (closing !== null) points.push({ time: keys[n - 1]!.time + closing, hold: 0, easeIn: keys[0]!.easeIn ?? 0, easeOut: 0 });
  return points;
}

function restsOrEases(p: TimingPoint): boolean {
  return p.hold > 0 || p.easeIn > 0 || p.easeOut > 0;
}

/** `count` playback times from `start` to `end`, equally spaced, both ends exact (count ≥ 2; 1 gives start). */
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

/** Keyframe timing without holds, eases or limit over [start, end] (end: the path's end). */
function identityWarp(keys: readonly Keyframe[], start: number, end: number): TimeWarp {
  const keyTime = (i: number) => keys[checkedIndex(keys, i)]!.time;
  return {
    timing: { mode: 'keyframes' },
    identity: true,
    measured: false,
    start,
    end,
    pathStart: start,
    pathEnd: end,
    metricLength: 0,
    limit: null,
    pathTime: (u) => u,
    pathTimes: (us) => us.slice(),
    playbackTimeOfKey: keyTime,
    leaveTimeOfKey: keyTime,
    retimable: () => true,
  };
}

/** One run of motion between two rest points (module docs). */
interface Run {
  /** Its first and last timing point. */
  first: number;
  last: number;
  t0: number;
  t1: number;
  s0: number;
  s1: number;
  /** Playback start, seconds. */
  u0: number;
  /** Playback duration without the limit, and with it. */
  base: number;
  duration: number;
  ease: RunEase;
  clock: LimitedClock | null;
}

function isRest(points: readonly TimingPoint[], i: number): boolean {
  return i === 0 || i === points.length - 1 || restsOrEases(points[i]!);
}

function runWarp(keys: readonly Keyframe[], points: readonly TimingPoint[], timing: Timing, table: ArcLengthTable | null): TimeWarp {
  const m = points.length;
  const start = points[0]?.time ?? 0;
  const pathEnd = points[m - 1]?.time ?? start;
  const span = pathEnd - start;
  const constant = timing.mode === 'constant-speed' && table !== null;
  const total = table?.total ?? 0;
  const runs: Run[] = [];
  const runOfPoint = new Int32Array(m);
  const hold = (i: number) => points[i]!.hold;
  // Playback time offset of everything after a hold or a slowed run.
  let shift = hold(0);
  let extension = 0;
  let first = 0;
  for (let i = 1; i < m; i++) {
    if (!isRest(points, i)) continue;
    const t0 = points[first]!.time;
    const t1 = points[i]!.time;
    // Arc length at the run's ends (exactly 0 and L at the path's ends).
    const s0 = table ? arcLengthAt(table, t0) : 0;
    const s1 = table ? arcLengthAt(table, t1) : 0;
    const offset = constant ? span * (s0 / total) : t0 - start;
    const base = constant ? span * ((s1 - s0) / total) : t1 - t0;
    const ease = runEase(points[first]!.easeOut, points[i]!.easeIn);
    const clock = table && timing.maxSpeed !== undefined && base > 0
      ? limitRun({ mode: constant ? 'constant-speed' : 'keyframes', t0, t1, s0, s1, base, ease }, table, timing.maxSpeed)
      : null;
    const duration = clock ? clock.duration : base;
    runs.push({ first, last: i, t0, t1, s0, s1, u0: start + offset + shift, base, duration, ease, clock });
    for (let k = first; k < i; k++) runOfPoint[k] = runs.length - 1;
    shift += hold(i) + (duration - base);
    extension += duration - base;
    first = i;
  }
  runOfPoint[m - 1] = runs.length - 1;
  const end = pathEnd + shift;
  const runEnd = (r: Run) => r.u0 + r.duration;

  const pathTimeInRun = (r: Run, u: number): number => {
    const x = r.clock ? r.clock.xAt(u - r.u0) : r.base > 0 ? (u - r.u0) / r.base : 1;
    if (x <= 0) return r.t0;
    if (x >= 1) return r.t1;
    const y = r.ease.at(x);
    return constant ? timeAtArcLength(table, r.s0 + y * (r.s1 - r.s0)) : r.t0 + (r.t1 - r.t0) * y;
  };
  /** The last run starting at or before u (u > the first run's start); `from` is a run at or before it (a sorted sweep's last). */
  const runAt = (u: number, from: number): number => {
    let lo = from;
    // A few steps forward first: consecutive samples mostly stay in a run or enter the next.
    for (let k = 0; k < 4 && lo + 1 < runs.length && runs[lo + 1]!.u0 <= u; k++) lo++;
    if (lo + 1 >= runs.length || runs[lo + 1]!.u0 > u) return lo;
    let hi = runs.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >>> 1;
      if (runs[mid]!.u0 <= u) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  };
  // Past a run's end the camera holds at its last point.
  const inRun = (r: Run, u: number): number => (u >= runEnd(r) ? r.t1 : pathTimeInRun(r, u));
  const pathTime = (u: number): number => (runs.length === 0 || !(u > runs[0]!.u0) ? start : inRun(runs[runAt(u, 0)]!, u));
  const pathTimes = (us: Float64Array): Float64Array => {
    const out = new Float64Array(us.length);
    let at = 0;
    for (let i = 0; i < us.length; i++) {
      const u = us[i]!;
      if (runs.length === 0 || !(u > runs[0]!.u0)) {
        out[i] = start;
        continue;
      }
      if (runs[at]!.u0 > u) at = 0; // not sorted: search from the start
      at = runAt(u, at);
      out[i] = inRun(runs[at]!, u);
    }
    return out;
  };
  /** Playback time at which the camera arrives at timing point `i`. */
  const arrival = (i: number): number => {
    if (m < 2 || i === 0) return start;
    const r = runs[runOfPoint[i]!]!;
    if (i === r.first) return r.u0 - hold(i);
    if (i === m - 1) return runEnd(r);
    // A point inside a run: the x at which the run reaches it.
    const t = points[i]!.time;
    const y = constant ? (r.s1 > r.s0 ? (arcLengthAt(table, t) - r.s0) / (r.s1 - r.s0) : 0) : (t - r.t0) / (r.t1 - r.t0);
    const x = r.ease.inverse(y);
    return r.u0 + (r.clock ? r.clock.wAt(x) : x * r.base);
  };
  const bound = runs.flatMap((r) => (r.clock ? r.clock.bound.map(([a, b]) => [r.u0 + a, r.u0 + b] as const) : []));
  return {
    timing,
    identity: false,
    measured: table !== null,
    start,
    end,
    pathStart: start,
    pathEnd,
    metricLength: total,
    limit: timing.maxSpeed === undefined ? null : { maxSpeed: timing.maxSpeed, extension, bound },
    pathTime,
    pathTimes,
    playbackTimeOfKey: (i) => arrival(checkedIndex(keys, i)),
    leaveTimeOfKey: (i) => arrival(checkedIndex(keys, i)) + hold(i),
    retimable: (i) => !constant && timing.maxSpeed === undefined && (isRest(points, checkedIndex(keys, i)) || runs[runOfPoint[i]!]!.ease.identity),
  };
}

function checkedIndex(keys: readonly Keyframe[], i: number): number {
  if (!Number.isInteger(i) || i < 0 || i >= keys.length) {
    throw new RangeError(`Keyframe index ${i} is out of range; there are ${keys.length} keyframes.`);
  }
  return i;
}
