import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { keepScreenSize, worldSizeForPixels } from './screenSize';

describe('screen-size glyphs', () => {
  it('covers the whole view height with viewportHeight pixels', () => {
    const d = 7;
    expect(worldSizeForPixels(d, 90, 800, 800)).toBeCloseTo(2 * d, 12);
  });

  it('keeps the same pixel size at 1e-12 and at 1e17', () => {
    for (const d of [1e-12, 1, 1e17]) {
      const camera = new THREE.PerspectiveCamera(50, 1, d * 1e-3, d * 10);
      camera.position.set(1e3, 0, 0);
      camera.updateMatrixWorld();
      const marker = new THREE.Object3D();
      marker.position.set(1e3, 0, -d);
      keepScreenSize(marker, camera, 600, 12);
      const pixels = (marker.scale.x / (2 * d * Math.tan((25 * Math.PI) / 180))) * 600;
      expect(pixels, `pixels at distance ${d}`).toBeCloseTo(12, 2);
    }
  });
});
