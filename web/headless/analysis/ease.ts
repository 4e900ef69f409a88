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
  /** The x with at(x) = y, to an ulp or two; `near` (optional) is a guess close to it (the previous x of a sorted sweep). */
  inverse(y: number, near?: number): number;
  /** True for a = b = 0: at(x) === x. */
  readonly identity: boolean;
  /** An upper bound of slope(x) over [0, 1] (the peak speed relative to the run's average). */
  readonly maxSlope: number;
}

export function runEase(strengthA: number, strengthB: number): RunEase {
  // A strength whose square underflows (below 1.5e-154) eases nothing visible, and would divide by 0.
  const a = strengthA * strengthA > 0 ? strengthA : 0;
  const b = strengthB * strengthB > 0 ? strengthB : 0;
  if (!(a > 0) && !(b > 0)) return { at: (x) => clamp01(x), slope: (x) => (x >= 0 && x <= 1 ? 1 : 0), inverse: (y) => clamp01(y), identity: true, maxSlope: 1 };
  // smootherstep′ = 30x²(1 − x)² peaks at x = ½: 30/16.
  if (a >= 1 && b >= 1) return { at: smootherstep, slope: smootherstepSlope, inverse: inverseSmootherstep, identity: false, maxSlope: 30 / 16 };
  return new RampEase(a, b);
}

/** Newton steps of {@link RampEase.inverse} before it settles for the bracket (each step at least halves it or converges). */
const NEWTON_STEPS = 80;

/**
 * The ramp ease of {@link runEase} for a, b ∈ [0, 1], not both 0 nor both 1. A class, not
 * closures, so that every run's ease is one shape to the JIT: the speed limit calls it at
 * every arc-length node of every run (speedLimit.ts), and monomorphic calls stay inlined.
 */
class RampEase implements RunEase {
  readonly identity = false;
  /** g = r_a · r_b ≤ 1, so the slope g / G(1) is at most 1 / G(1). */
  readonly maxSlope: number;
  /** G on [0, lo] is the start ramp alone, on [hi, 1] the end ramp alone; between them even speed or (a > 1 − b) both ramps. */
  private readonly lo: number;
  private readonly hi: number;
  private readonly a2: number;
  private readonly b2: number;
  private readonly overlap: boolean;
  private readonly gLo: number;
  private readonly gHi: number;
  private readonly total: number;

  constructor(
    private readonly a: number,
    private readonly b: number,
  ) {
    this.lo = Math.min(a, 1 - b);
    this.hi = Math.max(a, 1 - b);
    this.a2 = a * a;
    this.b2 = b * b;
    this.overlap = a > 1 - b;
    this.gLo = this.head(this.lo);
    this.gHi = this.gLo + this.middle(this.hi);
    this.total = this.primitive(1);
    this.maxSlope = 1 / this.total;
  }

  /** On [0, lo]: only the start ramp (or nothing, when a = 0 there: lo = 0). */
  private head(x: number): number {
    return this.a > 0 ? (x * x * x) / (3 * this.a2) : x;
  }

  /** Overlap (a > 1 − b): y²(1 − y)² / (a²b²), whose antiderivative's polynomial is Q; else even speed. */
  private middle(x: number): number {
    return this.overlap ? (quintic(x) - quintic(this.lo)) / (this.a2 * this.b2) : x - this.lo;
  }

  /** G(x) = ∫₀ˣ r_a(y) r_b(1 − y) dy for 0 ≤ x ≤ 1; from hi on, the end ramp alone: ∫ (1 − y)² / b². */
  private primitive(x: number): number {
    if (x <= this.lo) return this.head(x);
    if (x <= this.hi) return this.gLo + this.middle(x);
    if (!(this.b > 0)) return this.gHi + (x - this.hi);
    const from = 1 - this.hi;
    const to = 1 - x;
    return this.gHi + (from * from * from - to * to * to) / (3 * this.b2);
  }

  at(x: number): number {
    return !(x > 0) ? 0 : x >= 1 ? 1 : Math.min(1, this.primitive(x) / this.total);
  }

  slope(x: number): number {
    return x >= 0 && x <= 1 ? (ramp(x, this.a) * ramp(1 - x, this.b)) / this.total : 0;
  }

  /**
   * In closed form where G is a cubic ramp or linear (a cube root, or a subtraction); where
   * the ramps overlap (a quintic) by {@link RampEase.newton}. To within an ulp or two of y.
   */
  inverse(y: number, near = y): number {
    if (!(y > 0)) return 0;
    if (y >= 1) return 1;
    const g = y * this.total;
    let x: number;
    if (g <= this.gLo) x = this.a > 0 ? Math.cbrt(3 * this.a2 * g) : g;
    else if (g > this.gHi) {
      if (!(this.b > 0)) x = this.hi + (g - this.gHi);
      else {
        const from = 1 - this.hi;
        x = 1 - Math.cbrt(Math.max(0, from * from * from - 3 * this.b2 * (g - this.gHi)));
      }
    } else if (!this.overlap) x = this.lo + (g - this.gLo);
    else return this.newton(y, near);
    return Math.min(1, Math.max(0, x));
  }

  /**
   * Newton's steps inside a shrinking bracket, a bisection step wherever Newton would leave
   * it or stall (the slope vanishes at an eased end): a few steps instead of bisection's ~53,
   * to within an ulp or two of y. `near` starts it (the previous node of a sorted sweep).
   */
  private newton(y: number, near: number): number {
    let lo = 0;
    let hi = 1;
    let x = near > 0 && near < 1 ? near : y;
    for (let i = 0; i < NEWTON_STEPS && hi - lo > Number.EPSILON; i++) {
      const r = this.at(x) - y;
      // Within an ulp of y (at's own rounding): no step can do better.
      if (Math.abs(r) <= Number.EPSILON * y) return x;
      if (r < 0) lo = x;
      else hi = x;
      const d = this.slope(x);
      const next = d > 0 ? x - r / d : NaN;
      // Newton when it stays strictly inside the bracket; else bisect.
      const newton = next > lo && next < hi;
      const step = newton ? next : 0.5 * (lo + hi);
      if (step === x) return x;
      if (newton && Math.abs(step - x) <= 2 * Number.EPSILON * x) return step;
      x = step;
    }
    return x;
  }
}

/** y³(1/3 − y/2 + y²/5): the antiderivative of y²(1 − y)². */
function quintic(y: number): number {
  return y * y * y * (1 / 3 - y / 2 + (y * y) / 5);
}

function clamp01(x: number): number {
  return !(x > 0) ? 0 : x >= 1 ? 1 : x;
}

function ramp(y: number, s: number): number {
  if (!(s > 0) || y >= s) return 1;
  const z = y / s;
  return z * z;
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
