/** The point size rule is installed into three's points shader (and fails loudly if three's shader changes). */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { POINT_SIZE_LIMITS } from '../../../headless/model/preferences';
import { POINT_CAP_FACTOR, pointMaterial, pointSizePx, setPointSizePx } from './pointMaterial';

function compiled(material: THREE.PointsMaterial): { vertexShader: string; uniforms: Record<string, THREE.IUniform> } {
  const shader = { vertexShader: THREE.ShaderLib.points.vertexShader, fragmentShader: THREE.ShaderLib.points.fragmentShader, uniforms: THREE.UniformsUtils.clone(THREE.ShaderLib.points.uniforms) };
  material.onBeforeCompile(shader as unknown as THREE.WebGLProgramParametersWithUniforms, undefined as unknown as THREE.WebGLRenderer);
  return shader;
}

describe('pointMaterial', () => {
  it('replaces the stock size with the clamped perspective size, keeping log depth, and linearises sRGB colours', () => {
    const shader = compiled(pointMaterial({ worldSize: 0.5, vertexColors: true, fadeBelowFloor: true, additive: true }));
    expect(shader.vertexShader).not.toContain('gl_PointSize = size;');
    expect(shader.vertexShader).toContain('gl_PointSize = clamp( projectedPx, floorPx,');
    expect(shader.vertexShader).toContain('#include <logdepthbuf_vertex>');
    expect(shader.vertexShader).toContain('vColor.rgb = mix( vColor.rgb / 12.92');
    expect(shader.vertexShader.indexOf('projectedPx =')).toBeLessThan(shader.vertexShader.indexOf('#include <logdepthbuf_vertex>'));
  });

  it('shares one "Point size" uniform between all clouds; the cap follows at 24x; values are clamped', () => {
    const a = compiled(pointMaterial({ worldSize: 1, vertexColors: false }));
    const b = compiled(pointMaterial({ worldSize: 2, vertexColors: true, sizeAttribute: true }));
    setPointSizePx(5);
    expect(a.uniforms.pointFloorPx!.value).toBe(5);
    expect(b.uniforms.pointFloorPx!.value).toBe(5);
    expect(b.uniforms.pointCapPx!.value).toBe(5 * POINT_CAP_FACTOR);
    setPointSizePx(100);
    expect(pointSizePx()).toBe(POINT_SIZE_LIMITS.max);
    setPointSizePx(Number.NaN);
    expect(pointSizePx()).toBe(POINT_SIZE_LIMITS.default);
    setPointSizePx(POINT_SIZE_LIMITS.default);
  });
});
