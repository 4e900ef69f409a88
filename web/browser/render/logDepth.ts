/**
 * Scale-invariant logarithmic depth for three.js.
 *
 * three.js's stock log depth writes `log2(1 + w) / log2(1 + far)` with w the
 * clip-space w (= view distance). In float32, `1 + w` rounds to 1 for
 * w < 6e−8, so every fragment nearer than that gets the same depth: the
 * deep-zoom scene (distances of 1e−12) would lose all depth ordering.
 * `installScaleInvariantLogDepth` replaces the two log-depth shader chunks with
 *
 *     depth = log2(1 + w / near) / log2(1 + LOG_DEPTH_MAX_RANGE)
 *
 * where `near` is recovered in the vertex shader from the projection matrix
 * (`near = P[3][2] / (P[2][2] − 1)`, exact for three.js perspective matrices,
 * well-conditioned in float32 even for far/near ≫ 1e7). The depth resolution
 * is then the same relative distance at every scale: with a 24-bit buffer two
 * surfaces resolve when they differ by ≳ 2.5e−6 of their distance. Geometry
 * beyond `near · LOG_DEPTH_MAX_RANGE` shares the far depth (see clipPlanes.ts,
 * which keeps far/near within that range).
 *
 * The vertex chunk also sets clip-space z to 0 for perspective cameras: with
 * far/near > 1e7 the float32 projection puts distant vertices on or past the
 * far clip plane (P[2][2] rounds to −1), which dropped a star at 1.2e17 m.
 * So the GPU does no near/far clipping; geometry behind the eye (w ≤ 0) is
 * still clipped, and three.js still frustum-culls against near/far in f64.
 * It then divides gl_Position by `near` (a positive constant per draw, so
 * image and varyings are unchanged): clip w is then in units of near, O(1) to
 * O(far/near), instead of 1e−12 or 1e17 — SwiftShader drew nothing for
 * w ≳ 2e16 (a star at 1.2e17 m vanished).
 * Orthographic cameras keep `gl_FragCoord.z`, as in stock three.js.
 *
 * The patch is global to the imported three.js module (ShaderChunk is shared)
 * and must run before the first shader compiles; createRenderer calls it.
 */
import * as THREE from 'three';

/** Largest far/near ratio the depth range spans (log2 ≈ 59.8 → 24-bit step ≈ 2.5e−6 relative). */
export const LOG_DEPTH_MAX_RANGE = 1e18;

const INV_LOG2_RANGE = 1 / Math.log2(1 + LOG_DEPTH_MAX_RANGE);

const VERTEX_CHUNK = /* glsl */ `
#ifdef USE_LOGARITHMIC_DEPTH_BUFFER
	vIsPerspective = float( isPerspectiveMatrix( projectionMatrix ) );
	// Near plane of a three.js perspective matrix: P[3][2] / (P[2][2] - 1).
	float scaleSafeNear = projectionMatrix[ 3 ][ 2 ] / ( projectionMatrix[ 2 ][ 2 ] - 1.0 );
	vFragDepth = 1.0 + gl_Position.w / max( scaleSafeNear, 1e-37 );
	if ( vIsPerspective != 0.0 ) {
		// Depth comes from gl_FragDepth. In float32, P[2][2] rounds to -1 once far/near > 1e7, so clip z
		// lands on (or past) w and far geometry gets clipped; z = 0 keeps every vertex with w > 0 inside.
		gl_Position.z = 0.0;
		// Scale-free clip coordinates (w in near units): rasterizers fail for w beyond ~1e16.
		// A positive factor shared by the whole draw changes neither the image nor the interpolation.
		gl_Position /= max( scaleSafeNear, 1e-37 );
	}
#endif
`;

const FRAGMENT_CHUNK = /* glsl */ `
#if defined( USE_LOGARITHMIC_DEPTH_BUFFER )
	gl_FragDepth = vIsPerspective == 0.0 ? gl_FragCoord.z : log2( vFragDepth ) * ${INV_LOG2_RANGE.toPrecision(9)};
#endif
`;

/** Replaces three.js's log-depth chunks with the near-relative formula above. Idempotent. */
export function installScaleInvariantLogDepth(): void {
  THREE.ShaderChunk.logdepthbuf_vertex = VERTEX_CHUNK;
  THREE.ShaderChunk.logdepthbuf_fragment = FRAGMENT_CHUNK;
}

/** True once installScaleInvariantLogDepth has run. */
export function isScaleInvariantLogDepthInstalled(): boolean {
  return THREE.ShaderChunk.logdepthbuf_vertex === VERTEX_CHUNK;
}

/** The depth the patched shader writes for view distance `w` and near plane `near` (both scene units), in [0, 1]. */
export function scaleInvariantLogDepth(w: number, near: number): number {
  const f32 = Math.fround;
  const ratio = f32(f32(w) / f32(near));
  return Math.min(1, f32(Math.log2(f32(1 + ratio)) * f32(INV_LOG2_RANGE)));
}

/** The depth stock three.js log depth writes for view distance `w` (float32 arithmetic), for comparison. */
export function stockThreeLogDepth(w: number, far: number): number {
  const f32 = Math.fround;
  return f32(Math.log2(f32(1 + f32(w))) * f32(2 / Math.log2(far + 1)) * 0.5);
}
