/**
 * Speed → colour for the eye-path heatmap: a perceptual ramp (viridis: dark
 * violet = slow, yellow = fast) on log-normalised image-flow speed, one RGB
 * triple per sample, ready for `new THREE.BufferAttribute(colors, 3)`.
 *
 * Log, because perceived speed spans orders of magnitude on extreme zooms and
 * ratios are what the eye notices. A near-constant speed keeps one colour: the
 * ramp always spans at least a factor MIN_SPAN_FACTOR (around the geometric
 * mean), so 1% wobble is not painted as the whole ramp.
 */

/** The ramp covers at least this max/min speed factor. */
export const MIN_SPAN_FACTOR = 4;

/** Viridis (matplotlib, CC0) at 9 equally spaced stops, sRGB 0–255. */
const VIRIDIS: readonly (readonly [number, number, number])[] = [
  [68, 1, 84], [72, 40, 120], [62, 73, 137], [49, 104, 142], [38, 130, 142],
  [31, 158, 137], [53, 183, 121], [110, 206, 88], [253, 231, 37],
];

export type ColorSpace = 'linear' | 'srgb';

export interface SpeedRange {
  /** Metric units per second, > 0. */
  min: number;
  max: number;
}

/** Ramp colour at x ∈ [0, 1] (clamped; NaN → 0) as sRGB components in [0, 1]. */
export function viridis(x: number): [number, number, number] {
  const clamped = x > 0 ? Math.min(x, 1) : 0;
  const f = clamped * (VIRIDIS.length - 1);
  const i = Math.min(Math.floor(f), VIRIDIS.length - 2);
  const w = f - i;
  const a = VIRIDIS[i]!;
  const b = VIRIDIS[i + 1]!;
  return [0, 1, 2].map((c) => (a[c]! + w * (b[c]! - a[c]!)) / 255) as [number, number, number];
}

/**
 * The range the ramp spans for `speeds`: the smallest and largest positive finite
 * speed, widened to at least MIN_SPAN_FACTOR about their geometric mean.
 * Undefined when no speed is positive (the camera never moves).
 * Pass one range to several paths to colour them comparably.
 */
export function speedRange(speeds: ArrayLike<number>): SpeedRange | undefined {
  let min = Infinity;
  let max = 0;
  for (let i = 0; i < speeds.length; i++) {
    const v = speeds[i]!;
    if (v > 0 && Number.isFinite(v)) {
      min = Math.min(min, v);
      max = Math.max(max, v);
    }
  }
  if (max === 0) return undefined;
  if (max / min >= MIN_SPAN_FACTOR) return { min, max };
  const mean = Math.sqrt(min * max);
  const half = Math.sqrt(MIN_SPAN_FACTOR);
  return { min: mean / half, max: mean * half };
}

/** Position of `speed` on the ramp, 0–1: log-normalised in `range`; 0 for 0, NaN or below. */
export function rampPosition(speed: number, range: SpeedRange): number {
  if (!(speed > 0)) return 0;
  const x = Math.log(speed / range.min) / Math.log(range.max / range.min);
  return x > 0 ? Math.min(x, 1) : 0;
}

/**
 * RGB per sample (length 3 · speeds.length). `colorSpace` 'linear' (default)
 * is what three.js expects in a vertex-colour attribute; 'srgb' for canvas/CSS.
 * Without a usable range (no positive speed) every sample gets the slow colour.
 */
export function speedColors(speeds: ArrayLike<number>, options: { range?: SpeedRange; colorSpace?: ColorSpace } = {}): Float32Array {
  const range = options.range ?? speedRange(speeds);
  const linear = (options.colorSpace ?? 'linear') === 'linear';
  const out = new Float32Array(3 * speeds.length);
  for (let i = 0; i < speeds.length; i++) {
    const rgb = viridis(range ? rampPosition(speeds[i]!, range) : 0);
    for (let c = 0; c < 3; c++) out[3 * i + c] = linear ? srgbToLinear(rgb[c]!) : rgb[c]!;
  }
  return out;
}

/** The sRGB transfer function, inverted (IEC 61966-2-1). */
export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : Math.pow((c + 0.055) / 1.055, 2.4);
}
