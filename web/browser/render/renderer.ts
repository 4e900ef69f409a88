/** The editor's WebGL renderer, configured for scenes from 1e−12 to 1e17 units. */
import * as THREE from 'three';
import { installScaleInvariantLogDepth } from './logDepth';

/** The colour of empty space in the editor's viewport, its camera view and every rendered shot (sRGB). */
export const SHOT_BACKGROUND = 0x24272d;

/**
 * A WebGLRenderer for `canvas`: antialiased, logarithmic depth (made
 * scale-invariant, see logDepth.ts), sRGB output, ACES filmic tone mapping at
 * exposure 1, PCF shadow maps enabled (scenes opt in per light), device pixel
 * ratio capped at 2; `alpha` gives the canvas an alpha channel (premultiplied; the frame renderer's, for
 * transparent backgrounds). The caller sets the size.
 */
export function createRenderer(canvas: HTMLCanvasElement | OffscreenCanvas, options: { alpha?: boolean } = {}): THREE.WebGLRenderer {
  installScaleInvariantLogDepth();
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, logarithmicDepthBuffer: true, powerPreference: 'high-performance', alpha: options.alpha ?? false });
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  renderer.toneMapping = THREE.ACESFilmicToneMapping;
  renderer.toneMappingExposure = 1;
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  renderer.setPixelRatio(Math.min(2, globalThis.devicePixelRatio ?? 1));
  return renderer;
}
