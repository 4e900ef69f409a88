/**
 * The speed limit ("Max perceived speed"): one run of playback (timing.ts) slowed down
 * where its image-flow speed would exceed the limit, by a piecewise-linear clock.
 *
 * A run maps its share of time x ∈ [0, 1] to path time through its ease and the base
 * timing (keyframe times or constant speed). Its playback speed (metric units per
 * playback second, the paper's Eq. 22 metric) at x is
 *   keyframes:      v(t(x)) · e′(x)        (v the path's own image-flow speed),
 *   constant speed: (ΔS / P) · e′(x)       (ΔS the run's metric length, P its duration).
 * Nodes: every node of the core's arc-length table inside the run (refined where v
 * changes by more than 2 %) and, for an eased run, EASE_NODES steps of x. On each
 * interval between nodes the peak speed is taken as the largest of the speeds at its
 * ends (one-sided at keyframes) and its chord speed; where that exceeds the limit
 * (times HEADROOM), the interval's playback time is stretched by peak / (limit ·
 * HEADROOM), and x runs linearly through it. So the speed there is at most the limit,
 * nothing changes where it does not bind, x stays monotone, and the path time always
 * comes from the same x → t map: the limit changes *when*, never *where*.
 */
import type { ArcLengthTable } from './arcLength';
import { arcLengthAt } from './arcLength';
import type { RunEase } from './ease';

/** Steps of x added as nodes in an eased run, so the ease's speed profile is resolved (its e′ changes by < 3 % of its peak per step). */
const EASE_NODES = 64;
/**
 * Target share of the limit where it binds: the peak estimate per interval (ends and
 * chord) can miss a bump inside it by about the table's 2 % refinement squared; aiming at
 * 0.5 % below keeps the sampled speed under the limit without a visible slowdown.
 */
export const SPEED_LIMIT_HEADROOM = 0.995;

/** One run as the limit sees it. */
export interface LimitRun {
  mode: 'keyframes' | 'constant-speed';
  /** Path times of the run's ends, seconds. */
  t0: number;
  t1: number;
  /** Arc length at the ends, metric units. */
  s0: number;
  s1: number;
  /** Playback duration without the limit, seconds (> 0). */
  base: number;
  ease: RunEase;
}

/** Where a run's playback is slowed: x as a piecewise-linear function of the run's local playback time w. */
export interface LimitedClock {
  /** Playback duration of the run with the limit, seconds (> base). */
  readonly duration: number;
  /** Share x ∈ [0, 1] of the run at local playback time w ∈ [0, duration]. */
  xAt(w: number): number;
  /** Local playback time at share x. */
  wAt(x: number): number;
  /** Local playback intervals [w0, w1] where the limit binds (merged, in order). */
  readonly bound: readonly (readonly [number, number])[];
}

/** The run's clock under `maxSpeed` (metric units per second), or null where the limit never binds. */
export function limitRun(run: LimitRun, table: ArcLengthTable, maxSpeed: number): LimitedClock | null {
  const target = maxSpeed * SPEED_LIMIT_HEADROOM;
  // A run that cannot reach the limit anywhere needs no nodes (most runs of a long shot).
  if (peakBound(run, table) < target * (1 - BOUND_MARGIN)) return null;
  const { xs, nodes } = runNodes(run, table);
  const n = xs.length;
  const { ease, base } = run;
  const spanT = run.t1 - run.t0;
  const spanS = run.s1 - run.s0;
  const constant = run.mode === 'constant-speed';
  const { times, lengths, startSpeeds, endSpeeds } = table;
  // Per node: arc length and path time (a table node's own, read from the table); per interval: the stretch factor.
  const s = new Float64Array(n);
  const t = new Float64Array(n);
  for (let k = 0; k < n; k++) {
    const j = nodes[k]!;
    if (constant) s[k] = run.s0 + ease.at(xs[k]!) * spanS;
    else if (j >= 0) {
      t[k] = times[j]!;
      s[k] = lengths[j]!;
    } else {
      t[k] = k === 0 ? run.t0 : k === n - 1 ? run.t1 : run.t0 + spanT * ease.at(xs[k]!);
      s[k] = arcLengthAt(table, t[k]!);
    }
  }
  const last = times.length - 1;
  /** The path's speed at node k; at a table node, the interval on `side` (one-sided at keyframes). */
  const nodeSpeed = (k: number, side: Side): number => {
    const j = nodes[k]!;
    if (j < 0) return pathSpeed(table, t[k]!, side);
    if (side === 'after') return j < last ? startSpeeds[j]! : endSpeeds[last - 1]!;
    return j > 0 ? endSpeeds[j - 1]! : startSpeeds[0]!;
  };
  const speedAt = (k: number, side: Side): number => (constant ? (spanS / base) * ease.slope(xs[k]!) : nodeSpeed(k, side) * (spanT / base) * ease.slope(xs[k]!));
  const stretch = new Float64Array(n - 1);
  let binds = false;
  for (let k = 0; k < n - 1; k++) {
    const dx = xs[k + 1]! - xs[k]!;
    if (!(dx > 0)) {
      stretch[k] = 1;
      continue;
    }
    const chord = (s[k + 1]! - s[k]!) / (base * dx);
    const peak = Math.max(chord, speedAt(k, 'after'), speedAt(k + 1, 'before'));
    stretch[k] = peak > target ? peak / target : 1;
    if (stretch[k]! > 1) binds = true;
  }
  if (!binds) return null;
  const ws = new Float64Array(n);
  for (let k = 0; k < n - 1; k++) ws[k + 1] = ws[k]! + base * (xs[k + 1]! - xs[k]!) * stretch[k]!;
  const bound: [number, number][] = [];
  for (let k = 0; k < n - 1; k++) {
    if (!(stretch[k]! > 1)) continue;
    const last = bound[bound.length - 1];
    if (last && last[1] === ws[k]) last[1] = ws[k + 1]!;
    else bound.push([ws[k]!, ws[k + 1]!]);
  }
  const duration = ws[n - 1]!;
  return {
    duration,
    bound,
    xAt(w) {
      if (!(w > 0)) return 0;
      if (w >= duration) return 1;
      const k = lastAtOrBelow(ws, w);
      const dw = ws[k + 1]! - ws[k]!;
      return dw > 0 ? Math.min(xs[k + 1]!, xs[k]! + ((w - ws[k]!) / dw) * (xs[k + 1]! - xs[k]!)) : xs[k]!;
    },
    wAt(x) {
      if (!(x > 0)) return 0;
      if (x >= 1) return duration;
      const k = lastAtOrBelow(xs, x);
      const dx = xs[k + 1]! - xs[k]!;
      return dx > 0 ? ws[k]! + ((x - xs[k]!) / dx) * (ws[k + 1]! - ws[k]!) : ws[k]!;
    },
  };
}

/** Relative room left for rounding between {@link peakBound} and the per-interval peaks it bounds. */
const BOUND_MARGIN = 1e-9;

/**
 * An upper bound of every peak limitRun estimates in the run: the run's playback speed is
 * v(t) · (Δt / P) · e′(x) (keyframes) or (ΔS / P) · e′(x) (constant speed), and each estimate
 * is a node speed or a chord, so it is at most the largest table speed or table chord over the
 * intervals the run touches, times Δt / P, times the ease's largest slope.
 */
function peakBound(run: LimitRun, table: ArcLengthTable): number {
  const { ease, base } = run;
  if (run.mode === 'constant-speed') return ((run.s1 - run.s0) / base) * ease.maxSlope;
  const { times, lengths, startSpeeds, endSpeeds } = table;
  const intervals = times.length - 1;
  let v = 0;
  for (let j = Math.min(intervals - 1, Math.max(0, firstAbove(times, run.t0) - 1)); j < intervals && times[j]! < run.t1; j++) {
    const dt = times[j + 1]! - times[j]!;
    const chord = dt > 0 ? (lengths[j + 1]! - lengths[j]!) / dt : 0;
    v = Math.max(v, startSpeeds[j]!, endSpeeds[j]!, chord);
  }
  return v * ((run.t1 - run.t0) / base) * ease.maxSlope;
}

/**
 * Sorted x nodes of the run, 0 and 1 included: the table's nodes inside it and, if eased,
 * EASE_NODES steps; with each node's index in the table (−1 for the ends and the steps).
 */
function runNodes(run: LimitRun, table: ArcLengthTable): { xs: Float64Array; nodes: Int32Array } {
  const { times, lengths } = table;
  const spanT = run.t1 - run.t0;
  const spanS = run.s1 - run.s0;
  const from = firstAbove(times, run.t0);
  let to = from;
  while (to < times.length && times[to]! < run.t1) to++;
  const inner = new Float64Array(to - from);
  let x = 0;
  for (let j = from; j < to; j++) {
    const y = run.mode === 'constant-speed' ? (spanS > 0 ? (lengths[j]! - run.s0) / spanS : 0) : (times[j]! - run.t0) / spanT;
    // The nodes are sorted, so the previous node's x starts the next inversion.
    x = run.ease.identity ? y : run.ease.inverse(y, x);
    inner[j - from] = x;
  }
  const steps = run.ease.identity ? 0 : EASE_NODES - 1;
  const xs = new Float64Array(inner.length + steps + 2);
  const nodes = new Int32Array(xs.length).fill(-1);
  let a = 0;
  let b = 1;
  let m = 1;
  while (a < inner.length || b <= steps) {
    const step = b / EASE_NODES;
    const takeInner = b > steps || (a < inner.length && inner[a]! <= step);
    const next = takeInner ? inner[a]! : step;
    if (takeInner) nodes[m] = from + a++;
    else b++;
    // Clamped to stay nondecreasing in [0, 1] whatever the inverse's last ulp.
    xs[m] = Math.min(1, Math.max(xs[m - 1]!, next));
    m++;
  }
  xs[m] = 1;
  return { xs, nodes };
}

type Side = 'before' | 'after';

/** The path's image-flow speed at path time t from the table: linear between an interval's end speeds; at a node, the interval on `side`. */
function pathSpeed(table: ArcLengthTable, t: number, side: Side): number {
  const { times, startSpeeds, endSpeeds } = table;
  const last = times.length - 1;
  let j = lastAtOrBelow(times, Math.min(Math.max(t, times[0]!), times[last]!));
  if (j >= last) j = last - 1;
  if (times[j] === t) {
    if (side === 'after') return startSpeeds[j]!;
    if (j > 0) return endSpeeds[j - 1]!;
    return startSpeeds[0]!;
  }
  if (times[j + 1] === t) return side === 'before' ? endSpeeds[j]! : j + 1 < last ? startSpeeds[j + 1]! : endSpeeds[j]!;
  const f = (t - times[j]!) / (times[j + 1]! - times[j]!);
  return startSpeeds[j]! + f * (endSpeeds[j]! - startSpeeds[j]!);
}

/** Largest j with a[j] ≤ x (0 when x < a[0]); a nondecreasing. */
function lastAtOrBelow(a: Float64Array, x: number): number {
  let lo = 0;
  let hi = a.length - 1;
  if (x >= a[hi]!) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (a[mid]! <= x) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** Smallest j with a[j] > x (a.length when none); a nondecreasing. */
function firstAbove(a: Float64Array, x: number): number {
  let lo = 0;
  let hi = a.length;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (a[mid]! <= x) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}
