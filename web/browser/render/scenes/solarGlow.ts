/**
 * Screen-space size floor for the solar bodies: a glow sprite that stays at
 * least `diameterPx` CSS pixels wide (a solid core of `corePx` plus a soft halo)
 * at any distance, in any viewport (main view, camera-view inset, export
 * target), so a star or planet 1e17 m away is still a clear, coloured dot.
 *
 * The sprite sits at the body's centre with depth testing on, so the body's
 * real disc, drawn in front of it, covers it; once the disc's radius grows
 * past the core, the floor fades out and the real disc (and corona) take over.
 * Colours are literal sRGB (no tone mapping) so the Sun reads warm, the second
 * star bluish and the planet blue on every screen.
 *
 * Scale safety: the sprite's geometry is three.js's unit quad; its world size
 * is set every render from f64 distances on the CPU (`onBeforeRender`), and
 * the position comes from the parent's f64 matrix, as for every other mesh.
 */
import * as THREE from 'three';
import type { Rgb } from './procedural';

/** How one body's floor glow looks. Colours are sRGB in [0, 1]. */
export interface FloorGlowStyle {
  /** Centre colour of the solid core. */
  core: Rgb;
  /** Colour of the halo around the core. */
  halo: Rgb;
  /** Diameter of the whole glow (core + halo), CSS px. */
  diameterPx: number;
  /** Diameter of the opaque core, CSS px (< diameterPx). */
  corePx: number;
}

/** What a floor glow needs to know about one view, all in f64. */
export interface FloorView {
  /** Camera-to-body-centre distance, scene units. */
  distance: number;
  /** World length per CSS pixel at unit distance (perspective) or absolute (orthographic). */
  worldPerPixelAtUnitDistance: number;
  /** True for a perspective camera (world per px grows with distance). */
  perspective: boolean;
}

/** Size (world units) and opacity of a floor glow for a body of `radius` seen in `view`. */
export function floorGlowFor(style: FloorGlowStyle, radius: number, view: FloorView): { diameter: number; opacity: number } {
  const perPixel = view.perspective ? view.worldPerPixelAtUnitDistance * view.distance : view.worldPerPixelAtUnitDistance;
  const diameter = style.diameterPx * perPixel;
  // The disc's apparent radius: tangent of the angular radius, projected at the body's distance.
  const inside = view.distance <= radius;
  const discRadius = inside ? Infinity : view.perspective ? (radius * view.distance) / Math.sqrt(view.distance ** 2 - radius ** 2) : radius;
  const discRadiusPx = discRadius / perPixel;
  const opacity = 1 - smoothstep(style.corePx / 2, style.diameterPx / 2, discRadiusPx);
  return { diameter, opacity };
}

/** World length per CSS px at unit distance (perspective) or overall (orthographic), for a viewport `heightPx` tall. */
export function worldPerPixel(camera: THREE.Camera, heightPx: number): { perUnit: number; perspective: boolean } {
  const h = Math.max(1, heightPx);
  if ((camera as THREE.PerspectiveCamera).isPerspectiveCamera) {
    const c = camera as THREE.PerspectiveCamera;
    return { perUnit: (2 * Math.tan(THREE.MathUtils.degToRad(c.fov) / 2)) / c.zoom / h, perspective: true };
  }
  const o = camera as THREE.OrthographicCamera;
  return { perUnit: (o.top - o.bottom) / o.zoom / h, perspective: false };
}

/** Height (CSS px; target px for a render target) of the viewport the renderer is drawing into now. */
export function currentViewportHeightPx(renderer: THREE.WebGLRenderer): number {
  const viewport = renderer.getCurrentViewport(new THREE.Vector4());
  return renderer.getRenderTarget() ? viewport.w : viewport.w / renderer.getPixelRatio();
}

/**
 * A sprite that keeps `style`'s pixel size in every render. Add it as a child
 * of an unscaled group at the body's centre; `radius` is the body's (scene
 * units), used to hand over to the real disc.
 */
export function floorGlowSprite(style: FloorGlowStyle, radius: number): THREE.Sprite {
  const material = new THREE.SpriteMaterial({ map: floorGlowTexture(style), depthWrite: false, transparent: true, toneMapped: false });
  const sprite = new THREE.Sprite(material);
  sprite.name = 'floor-glow';
  sprite.frustumCulled = false;
  sprite.renderOrder = 1;
  const centre = new THREE.Vector3();
  const eye = new THREE.Vector3();
  sprite.onBeforeRender = (renderer, _scene, camera) => {
    const { perUnit, perspective } = worldPerPixel(camera, currentViewportHeightPx(renderer));
    centre.setFromMatrixPosition(sprite.matrixWorld);
    eye.setFromMatrixPosition(camera.matrixWorld);
    const { diameter, opacity } = floorGlowFor(style, radius, { distance: eye.distanceTo(centre), worldPerPixelAtUnitDistance: perUnit, perspective });
    material.opacity = opacity;
    sprite.scale.setScalar(diameter);
    sprite.updateMatrixWorld();
  };
  return sprite;
}

/**
 * The glow's picture, 64 × 64 sRGB: an opaque disc of `core` colour
 * (the core diameter's share of the sprite) with an anti-aliased edge, then a
 * halo of `halo` colour whose alpha falls from 0.6 to 0 at the rim.
 */
export function floorGlowTexture(style: FloorGlowStyle, size = 64): THREE.DataTexture {
  const data = new Uint8Array(size * size * 4);
  const coreRadius = style.corePx / style.diameterPx; // in sprite radii
  const edge = 1.5 / (size / 2); // ~1.5 texels of anti-aliasing
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - size / 2, y + 0.5 - size / 2) / (size / 2);
      const inCore = 1 - smoothstep(coreRadius - edge, coreRadius + edge, r);
      const haloT = Math.max(0, (r - coreRadius) / (1 - coreRadius));
      const haloAlpha = r >= 1 ? 0 : 0.6 * (1 - Math.min(1, haloT)) ** 2;
      const alpha = inCore + (1 - inCore) * haloAlpha;
      const rgb = style.core.map((c, k) => c * inCore + style.halo[k]! * (1 - inCore));
      data.set([...rgb.map((c) => Math.round(255 * Math.min(1, Math.max(0, c)))), Math.round(255 * alpha)], 4 * (y * size + x));
    }
  }
  const texture = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.magFilter = THREE.LinearFilter;
  texture.minFilter = THREE.LinearFilter;
  texture.needsUpdate = true;
  return texture;
}

function smoothstep(edge0: number, edge1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - edge0) / (edge1 - edge0)));
  return t * t * (3 - 2 * t);
}
