/**
 * The material every point cloud draws with: three's PointsMaterial (log depth, fog, alpha map
 * and colour management come with it) with its size rule replaced by
 *
 *     diameter = clamp(worldSize · P[1][1] · (viewport height / 2) / depth, floor, cap)   (device px)
 *
 * — true perspective size, so a point nearer than its world size allows still covers the screen
 * it should, but never thinner than `floor` nor fatter than `cap` (CSS px × pixel ratio). `floor`
 * is the user's "Point size" (a preference, `setPointSizePx`), shared by every cloud through one
 * uniform; `cap` is POINT_CAP_FACTOR × floor. Below the floor a "fade" material dims the point by
 * the area it lost ((size / floor)², at least POINT_MIN_FADE) so a far star adds the light of its
 * true size — distance-aware brightness under additive blending.
 *
 * Vertex colours arrive as sRGB bytes and are linearised in the vertex shader. Point clouds are
 * drawn without tone mapping: their colours are the capture's.
 */
import * as THREE from 'three';
import { POINT_SIZE_LIMITS } from '../../../headless/model/preferences';
import { dotAlphaTexture } from '../dotTexture';

const DEFAULT_POINT_SIZE_PX = POINT_SIZE_LIMITS.default;

/** The largest diameter a point grows to up close, as a multiple of the floor. */
export const POINT_CAP_FACTOR = 24;
/** The dimmest a fading point gets below the floor (fraction of its colour). */
export const POINT_MIN_FADE = 0.02;

const shared = {
  pointFloorPx: { value: DEFAULT_POINT_SIZE_PX as number },
  pointCapPx: { value: (DEFAULT_POINT_SIZE_PX as number) * POINT_CAP_FACTOR },
  pointPixelRatio: { value: 1 },
};

/** Sets the smallest on-screen diameter (CSS px) of every point cloud's points; clamped to POINT_SIZE_LIMITS. */
export function setPointSizePx(px: number): void {
  const value = Math.min(POINT_SIZE_LIMITS.max, Math.max(POINT_SIZE_LIMITS.min, Number.isFinite(px) ? px : DEFAULT_POINT_SIZE_PX));
  shared.pointFloorPx.value = value;
  shared.pointCapPx.value = value * POINT_CAP_FACTOR;
}

/** The current "Point size", CSS px. */
export function pointSizePx(): number {
  return shared.pointFloorPx.value;
}

/** Keeps the shaders' pixel ratio that of the renderer drawing (the editor's canvas or a video frame). */
export function trackPixelRatio(renderer: THREE.WebGLRenderer): void {
  shared.pointPixelRatio.value = renderer.getPixelRatio();
}

export interface PointMaterialOptions {
  /** World diameter of a point, scene units (multiplied by the `pointSize` attribute when `sizeAttribute`). */
  worldSize: number;
  /** Per-point world diameters in a float attribute `pointSize`. */
  sizeAttribute?: boolean;
  /** Dim points drawn at the floor by their lost area (for self-luminous points, with additive blending). */
  fadeBelowFloor?: boolean;
  /** Additive blending, no depth writes: stars and glows. Default: opaque round dots that write depth. */
  additive?: boolean;
  /** Colours are in a `color` attribute of sRGB bytes (normalized). */
  vertexColors: boolean;
  /** Round sprite alpha, default a hard anti-aliased dot (dotTexture.ts). */
  alphaMap?: THREE.Texture;
}

const SIZE_RULE = /* glsl */ `
	#ifdef POINT_SIZE_ATTRIBUTE
		float pointWorldSize = size * pointSize;
	#else
		float pointWorldSize = size;
	#endif
	float pointDepth = max( - mvPosition.z, 1e-30 );
	float projectedPx = isPerspectiveMatrix( projectionMatrix ) ? pointWorldSize * projectionMatrix[ 1 ][ 1 ] * scale / pointDepth : pointFloorPx * pointPixelRatio;
	float floorPx = pointFloorPx * pointPixelRatio;
	gl_PointSize = clamp( projectedPx, floorPx, max( floorPx, pointCapPx * pointPixelRatio ) );
	#if defined( POINT_FADE ) && defined( USE_COLOR )
		float lost = projectedPx / floorPx;
		vColor.rgb *= projectedPx < floorPx ? max( ${POINT_MIN_FADE.toFixed(3)}, lost * lost ) : 1.0;
	#endif
`;

const SRGB_TO_LINEAR = /* glsl */ `
	#include <color_vertex>
	#ifdef USE_COLOR
		vColor.rgb = mix( vColor.rgb / 12.92, pow( ( vColor.rgb + 0.055 ) / 1.055, vec3( 2.4 ) ), step( vec3( 0.04045 ), vColor.rgb ) );
	#endif
`;

/** A points material following the size rule above. */
export function pointMaterial(options: PointMaterialOptions): THREE.PointsMaterial {
  const additive = options.additive ?? false;
  const material = new THREE.PointsMaterial({
    size: options.worldSize,
    sizeAttenuation: true,
    vertexColors: options.vertexColors,
    alphaMap: options.alphaMap ?? dotAlphaTexture(),
    transparent: additive,
    alphaTest: additive ? 0 : 0.5,
    depthWrite: !additive,
    blending: additive ? THREE.AdditiveBlending : THREE.NormalBlending,
    toneMapped: false,
  });
  const defines: Record<string, string> = {};
  if (options.sizeAttribute) defines.POINT_SIZE_ATTRIBUTE = '';
  if (options.fadeBelowFloor) defines.POINT_FADE = '';
  material.defines = defines;
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, shared);
    const head = `uniform float pointFloorPx;\nuniform float pointCapPx;\nuniform float pointPixelRatio;\n#ifdef POINT_SIZE_ATTRIBUTE\nattribute float pointSize;\n#endif\n`;
    const sizeStart = shader.vertexShader.indexOf('gl_PointSize = size;');
    const sizeEnd = shader.vertexShader.indexOf('#include <logdepthbuf_vertex>');
    if (sizeStart < 0 || sizeEnd < sizeStart) throw new Error('three.js points shader changed: the point size rule cannot be installed');
    shader.vertexShader = head + shader.vertexShader.slice(0, sizeStart) + SIZE_RULE + shader.vertexShader.slice(sizeEnd);
    if (options.vertexColors) shader.vertexShader = shader.vertexShader.replace('#include <color_vertex>', SRGB_TO_LINEAR);
  };
  material.customProgramCacheKey = () => `optflowcam-points:${Object.keys(defines).join(',')}:${options.vertexColors}`;
  return material;
}
