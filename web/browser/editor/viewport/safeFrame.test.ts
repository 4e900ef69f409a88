import { describe, expect, it } from 'vitest';
import { safeFrameLayout } from './safeFrame';

describe('safeFrameLayout', () => {
  it('shows the union of the document frame and the picture, and the picture inside it', () => {
    const strip = safeFrameLayout(16 / 9, { aspect: 9 / 16, keep: 'vertical' });
    expect(strip.union).toEqual({ width: 1, height: 1 });
    expect(strip.picture.width).toBeCloseTo(81 / 256, 12);
    const tall = safeFrameLayout(16 / 9, { aspect: 9 / 16, keep: 'horizontal' });
    expect(tall.union.height).toBeCloseTo(256 / 81, 12);
    expect(tall.picture).toEqual({ width: 1, height: 1 });
    const wide = safeFrameLayout(16 / 9, { aspect: 21 / 9, keep: 'vertical' });
    expect(wide.union.width).toBeCloseTo(21 / 16, 12);
    expect(wide.picture.width).toBeCloseTo(1, 12);
  });
});
