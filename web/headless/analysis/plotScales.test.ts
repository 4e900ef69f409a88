import { describe, expect, it } from 'vitest';
import { formatTick, linearScale, logScale, logTicks, nearestIndex, niceTicks, positiveExtent, shouldUseLogY } from './plotScales';

describe('scales', () => {
  it('linear maps both ways, also reversed (y down)', () => {
    const y = linearScale(0, 10, 200, 0);
    expect([y.toPixel(0), y.toPixel(10), y.toPixel(2.5)]).toEqual([200, 0, 150]);
    expect(y.fromPixel(150)).toBeCloseTo(2.5, 12);
    expect(linearScale(3, 3, 0, 100).domain).toEqual([1.5, 4.5]);
  });
  it('log maps decades to equal distances', () => {
    const y = logScale(1e-3, 1e3, 600, 0);
    expect(y.toPixel(1e-3)).toBeCloseTo(600, 9);
    expect(y.toPixel(1)).toBeCloseTo(300, 9);
    expect(y.fromPixel(100)).toBeCloseTo(100, 9);
    expect(logScale(5, 5, 0, 1).domain[1] / logScale(5, 5, 0, 1).domain[0]).toBeCloseTo(10, 9);
  });
});

describe('ticks', () => {
  it('nice linear ticks are 1/2/5 multiples inside the domain', () => {
    expect(niceTicks(0, 10, 5)).toEqual([0, 2, 4, 6, 8, 10]);
    expect(niceTicks(0.13, 0.87, 4)).toEqual([0.2, 0.4, 0.6, 0.8]);
    expect(niceTicks(-1, 1, 4)).toEqual([-1, -0.5, 0, 0.5, 1]);
    expect(niceTicks(1, 1, 4)).toEqual([]);
  });
  it('log ticks are powers of ten, thinned when many, with 2 and 5 inside one decade', () => {
    expect(logTicks(1e-3, 1e3, 10)).toEqual([1e-3, 1e-2, 1e-1, 1, 10, 100, 1000]);
    expect(logTicks(1e-12, 1e12, 6).map((v) => Math.round(Math.log10(v)))).toEqual([-12, -7, -2, 3, 8]);
    expect(logTicks(1.5, 9, 5)).toEqual([2, 5]);
    expect(logTicks(3, 9, 5).length).toBeGreaterThanOrEqual(2);
  });
  it('labels are short', () => {
    expect([0, 0.25, 12, 1e5, 2.5e-7, 1e-12, 9.1e17].map(formatTick)).toEqual(['0', '0.25', '12', '1e5', '2.5e-7', '1e-12', '9.1e17']);
    expect(formatTick(0.123456)).toBe('0.123');
  });
});

describe('log y choice, extent, nearest sample', () => {
  it('uses log y above a factor 100 of positive speeds', () => {
    expect(shouldUseLogY([[0, 1, 50]])).toBe(false);
    expect(shouldUseLogY([[0, 1, 50], [200]])).toBe(true);
    expect(shouldUseLogY([[0, 0]])).toBe(false);
    expect(positiveExtent([[0, 2, NaN, Infinity, 5]])).toEqual({ min: 2, max: 5 });
  });
  it('finds the nearest sample by bisection', () => {
    const t = [0, 1, 2, 4, 8];
    expect([-1, 0.4, 0.6, 3, 3.1, 7, 100].map((x) => nearestIndex(t, x))).toEqual([0, 0, 1, 2, 3, 4, 4]);
    expect(nearestIndex([], 1)).toBe(-1);
    expect(nearestIndex([5], 1)).toBe(0);
  });
});
