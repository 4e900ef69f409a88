/**
 * Pure maths of the speed plot: scales (value ↔ pixel), tick positions and
 * labels, log-y choice, and the nearest sample to a time. No DOM.
 */

/** Log y by default when the positive speeds span more than this factor. */
export const LOG_Y_FACTOR = 100;

export interface Scale {
  readonly kind: 'linear' | 'log';
  /** Value range, `[lo, hi]` with lo < hi (both > 0 for log). */
  readonly domain: readonly [number, number];
  /** Pixel range the domain maps to (may be reversed, e.g. y down). */
  readonly range: readonly [number, number];
  toPixel(value: number): number;
  fromPixel(pixel: number): number;
  /** About `count` tick values inside the domain, increasing. */
  ticks(count: number): number[];
}

/** Linear map of [d0, d1] onto [r0, r1]; a degenerate domain is widened by ±0.5 (or ±|d|/2). */
export function linearScale(d0: number, d1: number, r0: number, r1: number): Scale {
  const [lo, hi] = widen(d0, d1);
  const k = (r1 - r0) / (hi - lo);
  return {
    kind: 'linear',
    domain: [lo, hi],
    range: [r0, r1],
    toPixel: (v) => r0 + (v - lo) * k,
    fromPixel: (p) => lo + (p - r0) / k,
    ticks: (count) => niceTicks(lo, hi, count),
  };
}

/** Log map of [d0, d1] (both > 0) onto [r0, r1]; a degenerate domain is widened to a factor 10. */
export function logScale(d0: number, d1: number, r0: number, r1: number): Scale {
  let lo = Math.log10(d0);
  let hi = Math.log10(d1);
  if (!(hi > lo)) [lo, hi] = [lo - 0.5, lo + 0.5];
  const k = (r1 - r0) / (hi - lo);
  return {
    kind: 'log',
    domain: [10 ** lo, 10 ** hi],
    range: [r0, r1],
    toPixel: (v) => r0 + (Math.log10(v) - lo) * k,
    fromPixel: (p) => 10 ** (lo + (p - r0) / k),
    ticks: (count) => logTicks(10 ** lo, 10 ** hi, count),
  };
}

function widen(d0: number, d1: number): [number, number] {
  if (d1 > d0) return [d0, d1];
  const pad = d0 === 0 ? 0.5 : Math.abs(d0) / 2;
  return [d0 - pad, d0 + pad];
}

/** Ticks at multiples of 1, 2 or 5 × 10ᵏ, about `count` of them, inside [lo, hi]. */
export function niceTicks(lo: number, hi: number, count: number): number[] {
  if (!(hi > lo) || !(count >= 1)) return [];
  const raw = (hi - lo) / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) ?? 10 * power;
  const ticks: number[] = [];
  for (let i = Math.ceil(lo / step - 1e-9); i * step <= hi + step * 1e-9; i++) ticks.push(cleanZero(i * step));
  return ticks;
}

/** CSS pixels per time label on the timeline ruler and on the speed plot's time axis. */
export const TIME_LABEL_SPACING_PX = 70;

/**
 * How many time ticks an axis `widthPx` wide asks for. The timeline ruler and the speed plot's
 * time axis (which lines up with the ruler) both ask `niceTicks` with this count over the same
 * range, so they show the same steps at every width.
 */
export function timeTickCount(widthPx: number): number {
  return Math.max(2, Math.floor(widthPx / TIME_LABEL_SPACING_PX));
}

/** Powers of 10 inside [lo, hi] (every m-th if there are too many); with fewer than 2, also 2× and 5×; else linear ticks. */
export function logTicks(lo: number, hi: number, count: number): number[] {
  const first = Math.ceil(Math.log10(lo) - 1e-9);
  const last = Math.floor(Math.log10(hi) + 1e-9);
  const decades = last - first + 1;
  if (decades >= 2) {
    const every = Math.max(1, Math.ceil(decades / Math.max(1, count)));
    const ticks: number[] = [];
    for (let e = first; e <= last; e += every) ticks.push(10 ** e);
    return ticks;
  }
  const ticks: number[] = [];
  for (let e = first - 1; e <= last; e++) {
    for (const m of [1, 2, 5]) {
      const v = m * 10 ** e;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push(v);
    }
  }
  return ticks.length >= 2 ? ticks : niceTicks(lo, hi, count);
}

function cleanZero(v: number): number {
  return Math.abs(v) < 1e-12 ? 0 : Number(v.toPrecision(12));
}

/** A short tick label: plain numbers from 0.001 to 9999 (3 significant digits), else `1e5`, `2.5e-7`. */
export function formatTick(v: number): string {
  if (v === 0) return '0';
  const a = Math.abs(v);
  if (a >= 1e4 || a < 1e-3) {
    const [mantissa, exponent] = v.toExponential(2).split('e') as [string, string];
    const m = mantissa.replace(/\.?0+$/, '');
    return `${m}e${exponent.replace('+', '')}`;
  }
  return String(Number(v.toPrecision(3)));
}

/** True when the positive finite values of all series span more than LOG_Y_FACTOR. */
export function shouldUseLogY(series: readonly ArrayLike<number>[]): boolean {
  const { min, max } = positiveExtent(series);
  return max > 0 && max / min > LOG_Y_FACTOR;
}

/** Smallest and largest positive finite value over all series ({min: Infinity, max: 0} when none). */
export function positiveExtent(series: readonly ArrayLike<number>[]): { min: number; max: number } {
  let min = Infinity;
  let max = 0;
  for (const values of series) {
    for (let i = 0; i < values.length; i++) {
      const v = values[i]!;
      if (v > 0 && Number.isFinite(v)) {
        if (v < min) min = v;
        if (v > max) max = v;
      }
    }
  }
  return { min, max };
}

/** Index of the sample nearest to `t` in increasing `times` (−1 when empty; ties go to the earlier one). */
export function nearestIndex(times: ArrayLike<number>, t: number): number {
  const n = times.length;
  if (n === 0) return -1;
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >>> 1;
    if (times[mid]! <= t) lo = mid;
    else hi = mid;
  }
  return Math.abs(times[hi]! - t) < Math.abs(t - times[lo]!) ? hi : lo;
}
