import { describe, expect, it } from 'vitest';
import { MIN_SPAN_FACTOR, rampPosition, speedColors, speedRange, srgbToLinear, viridis } from './heatmap';

describe('viridis', () => {
  it('runs from dark violet to yellow and gets lighter all the way', () => {
    expect(viridis(0).map((c) => Math.round(c * 255))).toEqual([68, 1, 84]);
    expect(viridis(1).map((c) => Math.round(c * 255))).toEqual([253, 231, 37]);
    expect(viridis(-1)).toEqual(viridis(0));
    expect(viridis(NaN)).toEqual(viridis(0));
    const luminance = (x: number) => {
      const [r, g, b] = viridis(x).map(srgbToLinear) as [number, number, number];
      return 0.2126 * r + 0.7152 * g + 0.0722 * b;
    };
    for (let i = 1; i <= 100; i++) expect(luminance(i / 100)).toBeGreaterThan(luminance((i - 1) / 100));
  });
});

describe('speedRange and rampPosition', () => {
  it('spans the positive speeds on a log scale', () => {
    const range = speedRange([0, 1e-3, 1, 1e3, NaN, Infinity])!;
    expect(range).toEqual({ min: 1e-3, max: 1e3 });
    expect(rampPosition(1, range)).toBeCloseTo(0.5, 12);
    expect(rampPosition(1e-3, range)).toBe(0);
    expect(rampPosition(1e3, range)).toBe(1);
    expect(rampPosition(0, range)).toBe(0);
    expect(rampPosition(1e9, range)).toBe(1);
  });
  it('keeps a near-constant speed in one colour', () => {
    const range = speedRange([0.99, 1, 1.01])!;
    expect(range.max / range.min).toBeCloseTo(MIN_SPAN_FACTOR, 12);
    expect(Math.abs(rampPosition(1.01, range) - rampPosition(0.99, range))).toBeLessThan(0.02);
  });
  it('is undefined when nothing moves', () => {
    expect(speedRange([0, 0])).toBeUndefined();
  });
});

describe('speedColors', () => {
  it('gives three linear-light floats per sample, slow dark and fast bright', () => {
    const colors = speedColors(new Float64Array([1e-6, 1e-3, 1]));
    expect(colors).toBeInstanceOf(Float32Array);
    expect(colors.length).toBe(9);
    expect(Array.from(colors.slice(0, 3))).toEqual(viridis(0).map((c) => Math.fround(srgbToLinear(c))));
    expect(Array.from(colors.slice(6, 9))).toEqual(viridis(1).map((c) => Math.fround(srgbToLinear(c))));
    const srgb = speedColors(new Float64Array([1e-6, 1e-3, 1]), { colorSpace: 'srgb' });
    expect(Array.from(srgb.slice(3, 6))).toEqual(viridis(0.5).map(Math.fround));
  });
  it('uses a shared range when given, and the slow colour for a still camera', () => {
    const shared = { min: 1, max: 100 };
    expect(Array.from(speedColors([10], { range: shared, colorSpace: 'srgb' }))).toEqual(viridis(0.5).map(Math.fround));
    expect(Array.from(speedColors([0, 0], { colorSpace: 'srgb' }).slice(0, 3))).toEqual(viridis(0).map(Math.fround));
  });
});
