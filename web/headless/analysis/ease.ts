/**
 * Easing of normalised playback time, x ∈ [0, 1] → [0, 1]. Warps time only.
 *
 * `smootherstep` (Perlin's quintic, 6x⁵ − 15x⁴ + 10x³) starts and ends with zero
 * velocity *and* zero acceleration, so an eased camera neither jerks into motion
 * nor stops abruptly. It is symmetric (e(1 − x) = 1 − e(x)), strictly increasing
 * on (0, 1), and exact at both ends: e(0) = 0, e(1) = 1.
 */

/** Perlin's smootherstep; inputs outside [0, 1] are clamped. */
export function smootherstep(x: number): number {
  if (!(x > 0)) return 0;
  if (x >= 1) return 1;
  return x * x * x * (x * (6 * x - 15) + 10);
}

/** Derivative of {@link smootherstep}: 30x²(1 − x)² (0 outside [0, 1]). */
export function smootherstepSlope(x: number): number {
  if (!(x > 0) || x >= 1) return 0;
  const w = x * (1 - x);
  return 30 * w * w;
}

/** Bisection steps of {@link inverseSmootherstep}: 2⁻⁶⁰ is below one ulp of 1. */
const INVERSE_BISECTION_STEPS = 60;

/**
 * The x with smootherstep(x) = y, for y ∈ [0, 1] (clamped), to within one ulp.
 * Bisection, because the slope vanishes at both ends (Newton would stall there).
 */
export function inverseSmootherstep(y: number): number {
  return bisectInverse(smootherstep, y);
}

/**
 * The ease of one run of playback between two rest points (web/analysis/timing.ts):
 * x ∈ [0, 1] → [0, 1], leaving from rest with strength `a` (the start's ease-out) and
 * arriving at rest with strength `b` (the end's ease-in), each in [0, 1].
 *
 * Velocity profile g(x) = r_a(x) · r_b(1 − x) with the ramp r_s(y) = (y / s)² below s and
 * 1 above (r_0 ≡ 1): the speed grows quadratically from 0 over the first share `a` of the
 * run, is even in the middle, and falls back to 0 over the last share `b`; e = G / G(1),
 * G = ∫g, in closed form (piecewise polynomials of degree ≤ 5). Where the ramps overlap
 * (a + b > 1) they multiply: at a = b = 1, g ∝ x²(1 − x)², which is Perlin's smootherstep —
 * returned exactly (same operations as {@link smootherstep}), so the version-2 global
 * "Ease in/out" migrates bit for bit. a = b = 0 is the exact identity.
 */
export interface RunEase {
  /** Position (share of the run's path) at time share x; exact at 0 and 1. */
  at(x: number): number;
  /** Its slope e′(x): speed relative to the run's average. */
  slope(x: number): number;
  /** The x with at(x) = y (bisection to one ulp). */
  inverse(y: number): number;
  /** True for a = b = 0: at(x) === x. */
  readonly identity: boolean;
}

export function runEase(a: number, b: number): RunEase {
  if (!(a > 0) && !(b > 0)) return { at: (x) => clamp01(x), slope: (x) => (x >= 0 && x <= 1 ? 1 : 0), inverse: (y) => clamp01(y), identity: true };
  if (a >= 1 && b >= 1) return { at: smootherstep, slope: smootherstepSlope, inverse: inverseSmootherstep, identity: false };
  const g = (x: number): number => ramp(x, a) * ramp(1 - x, b);
  const primitive = rampPrimitive(a, b);
  const total = primitive(1);
  const at = (x: number): number => (!(x > 0) ? 0 : x >= 1 ? 1 : Math.min(1, primitive(x) / total));
  return {
    at,
    slope: (x) => (x >= 0 && x <= 1 ? g(x) / total : 0),
    inverse: (y) => bisectInverse(at, y),
    identity: false,
  };
}

function clamp01(x: number): number {
  return !(x > 0) ? 0 : x >= 1 ? 1 : x;
}

function ramp(y: number, s: number): number {
  if (!(s > 0) || y >= s) return 1;
  const z = y / s;
  return z * z;
}

/** G(x) = ∫₀ˣ r_a(y) r_b(1 − y) dy for 0 ≤ x ≤ 1, with a, b ∈ [0, 1], not both 1. */
function rampPrimitive(a: number, b: number): (x: number) => number {
  const lo = Math.min(a, 1 - b);
  const hi = Math.max(a, 1 - b);
  const a2 = a * a;
  const b2 = b * b;
  // On [0, lo]: only the start ramp (or nothing, when a = 0 there: lo = 0).
  const head = (x: number) => (a > 0 ? (x * x * x) / (3 * a2) : x);
  // ∫ of (1 − y)² / b² from 1 − b … : the end ramp alone.
  const tailFrom = (x0: number, x: number) => (((1 - x0) ** 3 - (1 - x) ** 3) / (3 * b2));
  // Overlap (a > 1 − b): y²(1 − y)² / (a²b²); Q is its antiderivative's polynomial.
  const q = (y: number) => y * y * y * (1 / 3 - y / 2 + (y * y) / 5);
  const G_lo = head(lo);
  const overlap = a > 1 - b;
  const middle = (x: number) => (overlap ? (q(x) - q(lo)) / (a2 * b2) : x - lo);
  const G_hi = G_lo + middle(hi);
  return (x) => {
    if (x <= lo) return head(x);
    if (x <= hi) return G_lo + middle(x);
    return G_hi + (b > 0 ? tailFrom(hi, x) : x - hi);
  };
}

/** The x ∈ [0, 1] with f(x) = y for an increasing f with f(0) = 0, f(1) = 1 (y clamped), to one ulp. Bisection: the slope may vanish at the ends. */
function bisectInverse(f: (x: number) => number, y: number): number {
  if (!(y > 0)) return 0;
  if (y >= 1) return 1;
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < INVERSE_BISECTION_STEPS && hi - lo > Number.EPSILON; i++) {
    const mid = 0.5 * (lo + hi);
    if (f(mid) < y) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
