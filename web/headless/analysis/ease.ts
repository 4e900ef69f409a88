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
  if (!(y > 0)) return 0;
  if (y >= 1) return 1;
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < INVERSE_BISECTION_STEPS && hi - lo > Number.EPSILON; i++) {
    const mid = 0.5 * (lo + hi);
    if (smootherstep(mid) < y) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}
