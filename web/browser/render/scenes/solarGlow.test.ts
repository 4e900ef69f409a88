import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { floorGlowFor, floorGlowSprite, floorGlowTexture, worldPerPixel, type FloorGlowStyle } from './solarGlow';
import { buildSolar, SOLAR_BODIES, SOLAR_GLOW_FLOORS } from './solar';

const STYLE: FloorGlowStyle = { core: [1, 0.9, 0.7], halo: [1, 0.7, 0.3], diameterPx: 26, corePx: 9 };

/** Projected diameter in px of a world length `size` at `distance`, fov 50°, viewport `heightPx`. */
const pixelsOf = (size: number, distance: number, heightPx: number) => (size / (2 * distance * Math.tan((25 * Math.PI) / 180))) * heightPx;

/** A stand-in for the renderer calls the sprite makes: viewport (physical px), pixel ratio, no render target. */
function fakeRenderer(heightCssPx: number, pixelRatio: number): THREE.WebGLRenderer {
  return {
    getCurrentViewport: (v: THREE.Vector4) => v.set(0, 0, 16 * heightCssPx * pixelRatio / 9, heightCssPx * pixelRatio),
    getRenderTarget: () => null,
    getPixelRatio: () => pixelRatio,
  } as unknown as THREE.WebGLRenderer;
}

describe('solar floor glow', () => {
  it('keeps its pixel diameter at 3.9 pc and at 1 AU, in a 132 px inset and a 720 px view', () => {
    const camera = new THREE.PerspectiveCamera(50, 16 / 9, 1, 1e20);
    for (const heightPx of [132, 720]) {
      const { perUnit } = worldPerPixel(camera, heightPx);
      for (const distance of [1.2e17, 1.496e11]) {
        const { diameter, opacity } = floorGlowFor(STYLE, 6.96e8, { distance, worldPerPixelAtUnitDistance: perUnit, perspective: true });
        expect(pixelsOf(diameter, distance, heightPx)).toBeCloseTo(26, 6);
        expect(opacity).toBe(1);
      }
    }
  });

  it('fades out once the real disc is wider than the core, and is gone when the disc covers it', () => {
    const { perUnit } = worldPerPixel(new THREE.PerspectiveCamera(50, 16 / 9, 1, 1e20), 720);
    const at = (distance: number) => floorGlowFor(STYLE, 6.96e8, { distance, worldPerPixelAtUnitDistance: perUnit, perspective: true }).opacity;
    const discPx = (distance: number) => pixelsOf(2 * 6.96e8, distance, 720);
    const coreEdge = 6.96e8 * 2 / (9 * perUnit); // distance where the disc is 9 px wide
    const rimEdge = 6.96e8 * 2 / (26 * perUnit);
    expect(discPx(coreEdge * 1.01)).toBeLessThan(9);
    expect(at(coreEdge * 1.01)).toBe(1);
    const half = at((coreEdge + rimEdge) / 2);
    expect(half).toBeGreaterThan(0.05);
    expect(half).toBeLessThan(0.95);
    expect(at(rimEdge * 0.99)).toBe(0);
    expect(at(3.22e9)).toBe(0); // key B: the Sun's disc fills the view
    expect(at(6e8)).toBe(0); // inside the body
  });

  it('sizes itself from the viewport it is drawn into (CSS px, any pixel ratio)', () => {
    const sprite = floorGlowSprite(STYLE, 1);
    const camera = new THREE.PerspectiveCamera(50, 16 / 9, 1, 1e20);
    camera.position.set(0, 0, 1e16);
    camera.updateMatrixWorld();
    sprite.updateMatrixWorld();
    for (const [height, ratio] of [[132, 1], [720, 2]] as const) {
      sprite.onBeforeRender(fakeRenderer(height, ratio), new THREE.Scene(), camera, new THREE.BufferGeometry(), sprite.material, new THREE.Group());
      expect(pixelsOf(sprite.scale.x, 1e16, height)).toBeCloseTo(26, 6);
      expect(sprite.matrixWorld.elements[0]).toBeCloseTo(sprite.scale.x, -1);
    }
  });

  it('paints an opaque core of the core colour and a fading halo of the halo colour', () => {
    const size = 64;
    const data = floorGlowTexture(STYLE, size).image.data as Uint8Array;
    const texel = (x: number, y: number) => Array.from(data.subarray(4 * (y * size + x), 4 * (y * size + x) + 4));
    expect(texel(32, 32)).toEqual([255, 230, 179, 255]);
    const halo = texel(32 + 18, 32); // r ≈ 0.58, between core (0.35) and rim
    expect(halo.slice(0, 3)).toEqual([255, 179, 77]);
    expect(halo[3]).toBeGreaterThan(10);
    expect(halo[3]).toBeLessThan(153);
    expect(texel(0, 0)[3]).toBe(0);
  });

  it('gives each body a floor: warm Sun, bluish second star, blue planet', () => {
    const root = buildSolar().root;
    const floors = new Map<string, FloorGlowStyle>();
    for (const [name, key] of [['sun', 'sun'], ['second-star', 'secondStar'], ['planet', 'planet']] as const) {
      const group = root.getObjectByName(name)!;
      expect(group.getObjectByName('floor-glow'), name).toBeInstanceOf(THREE.Sprite);
      expect(group.position.distanceTo(SOLAR_BODIES[key].position)).toBe(0);
      floors.set(name, SOLAR_GLOW_FLOORS[key]);
    }
    const sun = floors.get('sun')!, second = floors.get('second-star')!, planet = floors.get('planet')!;
    expect(sun.halo[0] - sun.halo[2]).toBeGreaterThan(0.4);
    expect(second.core[2] - second.core[0]).toBeGreaterThan(0.05);
    expect(second.halo[2] - second.halo[0]).toBeGreaterThan(0.3);
    expect(planet.core[2] - planet.core[0]).toBeGreaterThan(0.3);
    for (const f of floors.values()) expect(f.corePx).toBeGreaterThanOrEqual(6);
  });
});
