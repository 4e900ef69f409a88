import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { installScaleInvariantLogDepth, isScaleInvariantLogDepthInstalled, scaleInvariantLogDepth, stockThreeLogDepth } from './logDepth';

/** Depth as stored in a 24-bit fixed-point depth buffer. */
const quantise24 = (depth: number) => Math.round(depth * (2 ** 24 - 1));

describe('scale-invariant log depth', () => {
  it('separates surfaces 1e-5 of their distance apart at every scale from 1e-12 to 1e17', () => {
    for (let exponent = -12; exponent <= 17; exponent++) {
      const w = 10 ** exponent;
      const near = w * 1e-2;
      const a = quantise24(scaleInvariantLogDepth(w, near));
      const b = quantise24(scaleInvariantLogDepth(w * (1 + 1e-5), near));
      expect(b, `depth steps at w = ${w}`).toBeGreaterThan(a);
    }
  });

  it('is what stock three.js cannot do below w ≈ 1e-7 (documents why the patch exists)', () => {
    expect(quantise24(stockThreeLogDepth(1e-12, 10))).toBe(quantise24(stockThreeLogDepth(2e-12, 10)));
    expect(quantise24(scaleInvariantLogDepth(1e-12, 1e-14))).toBeLessThan(quantise24(scaleInvariantLogDepth(2e-12, 1e-14)));
  });

  it('recovers near from a three.js perspective matrix in float32 even for far/near = 1e16', () => {
    const camera = new THREE.PerspectiveCamera(50, 1, 1e-15, 10);
    const e = new Float32Array(camera.projectionMatrix.elements);
    const f32 = Math.fround;
    const near = f32(e[14]! / f32(e[10]! - 1));
    expect(Math.abs(near - 1e-15) / 1e-15).toBeLessThan(1e-6);
  });

  it('installs into three.js ShaderChunk', () => {
    installScaleInvariantLogDepth();
    expect(isScaleInvariantLogDepthInstalled()).toBe(true);
    expect(THREE.ShaderChunk.logdepthbuf_vertex).toContain('projectionMatrix[ 3 ][ 2 ]');
    expect(THREE.ShaderChunk.logdepthbuf_vertex).toContain('gl_Position /= max( scaleSafeNear');
    expect(THREE.ShaderChunk.logdepthbuf_fragment).toContain('gl_FragDepth');
  });
});
