import { describe, expect, it } from 'vitest';
import { encodeSrgb, LinearAccumulator, linearToSrgb, srgbToLinear } from './linearAccumulator';

/** A picture of `w`×`h` RGBA pixels, bottom row first, from a function of (x, y-from-bottom). */
function picture(w: number, h: number, f: (x: number, y: number) => [number, number, number, number]): Uint8Array {
  const p = new Uint8Array(4 * w * h);
  for (let y = 0; y < h; y++) for (let x = 0; x < w; x++) p.set(f(x, y), 4 * (y * w + x));
  return p;
}

describe('LinearAccumulator', () => {
  it('sRGB decode and encode are inverse at every byte', () => {
    for (let v = 0; v < 256; v++) expect(encodeSrgb(srgbToLinear(v / 255))).toBe(v);
    expect(linearToSrgb(0.5)).toBeCloseTo(0.7353569, 6);
  });

  it('averages black and white in linear light (188, not 128)', () => {
    const acc = new LinearAccumulator(1, 1);
    acc.add(picture(1, 1, () => [0, 0, 0, 255]), 1);
    acc.add(picture(1, 1, () => [255, 255, 255, 255]), 1);
    const out = acc.resolve(new Uint8Array(4), false);
    expect([...out]).toEqual([188, 188, 188, 255]);
  });

  it('filters each k×k block onto one pixel and flips the rows to top first', () => {
    const acc = new LinearAccumulator(2, 1);
    // 4×2 input: the left 2×2 block white, the right block one white pixel of four.
    acc.add(picture(4, 2, (x, y) => (x < 2 || (x === 3 && y === 0) ? [255, 255, 255, 255] : [0, 0, 0, 255])), 2);
    const out = acc.resolve(new Uint8Array(8), false);
    expect([...out]).toEqual([255, 255, 255, 255, encodeSrgb(0.25), encodeSrgb(0.25), encodeSrgb(0.25), 255]);
    const tall = new LinearAccumulator(1, 2);
    tall.add(picture(1, 2, (_x, y) => (y === 0 ? [10, 20, 30, 255] : [40, 50, 60, 255])), 1);
    expect([...tall.resolve(new Uint8Array(8), false)]).toEqual([40, 50, 60, 255, 10, 20, 30, 255]);
  });

  it('keeps alpha: a half-covered pixel over transparency has alpha 128 and the object\'s own colour', () => {
    const block = new LinearAccumulator(1, 1);
    block.add(picture(2, 2, (x) => (x === 0 ? [200, 100, 50, 255] : [0, 0, 0, 0])), 2);
    expect([...block.resolve(new Uint8Array(4), true)]).toEqual([200, 100, 50, 128]);
    const empty = new LinearAccumulator(1, 1);
    empty.add(picture(1, 1, () => [0, 0, 0, 0]), 1);
    expect([...empty.resolve(new Uint8Array(4), true)]).toEqual([0, 0, 0, 0]);
    expect([...empty.resolve(new Uint8Array(4), false)]).toEqual([0, 0, 0, 255]);
  });

  it('un-premultiplies a premultiplied edge pixel', () => {
    const acc = new LinearAccumulator(1, 1);
    // (200, 100, 50) at half coverage reads as (100, 50, 25, 128) from a premultiplied canvas.
    acc.add(picture(1, 1, () => [100, 50, 25, 128]), 1);
    const [r, g, b, a] = acc.resolve(new Uint8Array(4), true);
    expect(a).toBe(128);
    expect(Math.abs(r! - 199)).toBeLessThanOrEqual(1);
    expect(Math.abs(g! - 100)).toBeLessThanOrEqual(1);
    expect(Math.abs(b! - 50)).toBeLessThanOrEqual(1);
  });
});
