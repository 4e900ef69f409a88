/**
 * Metric arc length of a camera path and its inverse.
 *
 * S(t) = ∫ v dt from the first keyframe time, with v the image-flow speed of the
 * core (the paper's metric, Eq. 22; metric units per second), so S is in metric
 * units. The core measures it in one call (core-rs/src/arc_length.rs: a grid of
 * path times whose nodes include every keyframe time, refined where the speed
 * changes quickly; chord speeds by the midpoint rule — exactly 0 where the
 * camera stands still, nothing averaged across a keyframe — and one-sided speeds
 * at keyframe nodes). Here: S at a time, and the inverse t(S), a monotone cubic
 * Hermite interpolant through the nodes (slope dt/dS = 1/v, limited per
 * interval by the Fritsch–Carlson condition α, β ≤ 3), so it never runs
 * backwards and stays finite where the camera stands still (v = 0, e.g. two
 * identical consecutive keyframes).
 */
import type { ArcLengthTable, Core, CorePath } from '../core/index';
import type { Keyframe, Settings } from '../model/document';

export type { ArcLengthTable } from '../core/index';

/** What measuring a path needs from the core facade (a full `Core` is one). */
export type PathMeasurer = Pick<Core, 'path'>;

/**
 * Measures S(t) for `keys` (≥ 2, sorted, as in a document) with `settings`, or
 * for a path the caller holds. Throws the core's CoreError on keyframes the core refuses.
 */
export function measureArcLength(source: PathMeasurer | CorePath, keys: readonly Keyframe[], settings: Settings): ArcLengthTable {
  if ('arcLengthTable' in source) return source.arcLengthTable();
  const path = source.path(keys, settings);
  try {
    return path.arcLengthTable();
  } finally {
    path.free();
  }
}

/** S at path time `t` (seconds; clamped to the path), exact at nodes, linear between them. */
export function arcLengthAt(table: ArcLengthTable, t: number): number {
  const { times, lengths } = table;
  const n = times.length;
  if (!(t > times[0]!)) return 0;
  if (t >= times[n - 1]!) return table.total;
  const j = lastAtOrBelow(times, t);
  const t0 = times[j]!;
  if (t === t0) return lengths[j]!;
  const f = (t - t0) / (times[j + 1]! - t0);
  return lengths[j]! + f * (lengths[j + 1]! - lengths[j]!);
}

/**
 * The path time (seconds) at which S reaches `s` (metric units; clamped to [0, total]).
 * Monotone cubic Hermite between nodes; at a node value it returns that node's time
 * (the first one, when the camera stands still there). Exact at both ends.
 */
export function timeAtArcLength(table: ArcLengthTable, s: number): number {
  const { times, lengths } = table;
  const n = times.length;
  if (!(s > 0)) return times[0]!;
  if (s >= table.total) return times[n - 1]!;
  let j = lastAtOrBelow(lengths, s);
  if (lengths[j] === s) {
    while (j > 0 && lengths[j - 1] === s) j--; // standing still: the first time it is there
    return times[j]!;
  }
  // lengths[j] < s < lengths[j + 1], so this interval has positive length.
  const dS = lengths[j + 1]! - lengths[j]!;
  const dt = times[j + 1]! - times[j]!;
  const tau = (s - lengths[j]!) / dS;
  // α, β = (dt/dS at the ends) / (secant dt/dS) = secant speed / end speed, limited to 3.
  const secantSpeed = dS / dt;
  const alpha = slopeRatio(secantSpeed, table.startSpeeds[j]!);
  const beta = slopeRatio(secantSpeed, table.endSpeeds[j]!);
  const u = 1 - tau;
  const shape = tau * tau * (3 - 2 * tau) + alpha * tau * u * u - beta * tau * tau * u;
  return times[j]! + dt * shape;
}

/** Fritsch–Carlson: a Hermite slope at most 3× the secant keeps the interpolant monotone. */
const MAX_SLOPE_RATIO = 3;

function slopeRatio(secantSpeed: number, nodeSpeed: number): number {
  // nodeSpeed = 0 (standing still): dt/dS is infinite, so the limit applies.
  return nodeSpeed * MAX_SLOPE_RATIO <= secantSpeed ? MAX_SLOPE_RATIO : secantSpeed / nodeSpeed;
}

/** Largest j with a[j] ≤ x, for nondecreasing a with a[0] ≤ x < a[n − 1]. */
function lastAtOrBelow(a: Float64Array, x: number): number {
  let lo = 0;
  let hi = a.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (a[mid]! <= x) lo = mid;
    else hi = mid;
  }
  return lo;
}
