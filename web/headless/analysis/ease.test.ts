import { describe, expect, it } from 'vitest';
import { runEase, smootherstep, smootherstepSlope } from './ease';

const STRENGTHS = [0, 0.1, 0.3, 0.5, 0.7, 1];

describe('runEase', () => {
  it('is the exact identity without eases and exactly smootherstep with both at full strength', () => {
    const none = runEase(0, 0);
    const full = runEase(1, 1);
    expect(none.identity).toBe(true);
    for (let i = 0; i <= 1000; i++) {
      const x = i / 1000;
      expect(none.at(x)).toBe(x);
      expect(full.at(x)).toBe(smootherstep(x));
      expect(full.slope(x)).toBe(smootherstepSlope(x));
    }
  });

  it.each(STRENGTHS.flatMap((a) => STRENGTHS.map((b) => [a, b] as const)))('a = %s, b = %s: ends exact, increasing, slope = derivative, rest where eased', (a, b) => {
    const e = runEase(a, b);
    expect([e.at(0), e.at(1), e.at(-1), e.at(2)]).toEqual([0, 1, 0, 1]);
    let previous = 0;
    const h = 1e-6;
    for (let i = 1; i < 1000; i++) {
      const x = i / 1000;
      const y = e.at(x);
      expect(y, `increasing at ${x}`).toBeGreaterThan(previous);
      previous = y;
      const numeric = (e.at(x + h) - e.at(x - h)) / (2 * h);
      expect(Math.abs(numeric - e.slope(x)), `slope at ${x}: ${e.slope(x)} vs ${numeric}`).toBeLessThan(1e-5 * Math.max(1, e.slope(x)));
      expect(Math.abs(e.at(e.inverse(y)) - y), `inverse at ${x}`).toBeLessThanOrEqual(1e-14);
    }
    // Leaves from rest where it eases out, arrives at rest where it eases in; full speed otherwise.
    if (a > 0) expect(e.slope(0)).toBe(0);
    else expect(e.slope(0)).toBeGreaterThan(0.9);
    if (b > 0) expect(e.slope(1)).toBe(0);
    else expect(e.slope(1)).toBeGreaterThan(0.9);
    // The average speed is 1 (the run keeps its duration).
    let integral = 0;
    const n = 20000;
    for (let i = 0; i < n; i++) integral += e.slope((i + 0.5) / n) / n;
    expect(integral).toBeCloseTo(1, 6);
  });

  it('a strength too small to square (a denormal) eases nothing and stays finite', () => {
    for (const [a, b] of [[5e-324, 0], [5e-324, 0.5], [0.6, 1e-200], [1e-160, 1e-160]] as const) {
      const e = runEase(a, b);
      for (let i = 0; i <= 100; i++) {
        const x = i / 100;
        expect(Number.isFinite(e.at(x)) && Number.isFinite(e.slope(x)), `a = ${a}, b = ${b}, x = ${x}`).toBe(true);
        expect(Math.abs(e.at(e.inverse(x)) - x)).toBeLessThanOrEqual(1e-14);
      }
    }
    expect(runEase(5e-324, 5e-324).identity).toBe(true);
  });

  it('inverts in one sweep: a guess near the answer gives the same x', () => {
    const e = runEase(0.6, 0.6);
    let x = 0;
    for (let i = 1; i < 1000; i++) {
      const y = i / 1000;
      const swept = e.inverse(y, x);
      expect(Math.abs(swept - e.inverse(y))).toBeLessThanOrEqual(4 * Number.EPSILON);
      x = swept;
    }
  });

  it('a weaker ease is shorter: with strength 0.25 the speed is even from x = 0.25 to 0.75', () => {
    const e = runEase(0.25, 0.25);
    const cruise = e.slope(0.5);
    for (const x of [0.25, 0.4, 0.6, 0.75]) expect(e.slope(x)).toBeCloseTo(cruise, 12);
    expect(cruise).toBeCloseTo(1 / (1 - (2 * 0.25 * 2) / 3), 12);
    expect(e.slope(0.1)).toBeLessThan(cruise);
  });
});
