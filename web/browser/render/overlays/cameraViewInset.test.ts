import { describe, expect, it } from 'vitest';
import { insetLayout, INSET_MARGIN } from './cameraViewInset';

describe('insetLayout', () => {
  it('letterboxes a wide shot inside the 16:9 box (bars top and bottom)', () => {
    const { box, picture } = insetLayout(1000, 600, 2.39);
    expect(picture.width).toBeCloseTo(box.width, 9);
    expect(picture.width / picture.height).toBeCloseTo(2.39, 9);
    expect(picture.y).toBeGreaterThan(box.y);
    expect(picture.y + picture.height).toBeLessThan(box.y + box.height);
  });

  it('pillarboxes a square shot (bars left and right) and stays inside the viewport', () => {
    const { box, picture } = insetLayout(1280, 560, 1);
    expect(picture.height).toBeCloseTo(box.height, 9);
    expect(picture.width).toBeCloseTo(picture.height, 9);
    expect(box.x + box.width).toBe(1280 - INSET_MARGIN);
    expect(box.y + box.height).toBe(560 - INSET_MARGIN);
    expect(box.x).toBeGreaterThanOrEqual(0);
  });
});
