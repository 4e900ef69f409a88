/**
 * How much precision a camera path loses when its eye positions are stored as float32 (glTF
 * accessors are float32).
 *
 * A float32 keeps 24 significant bits, so a coordinate of magnitude M is off by up to
 * M·2⁻²⁴ (we use the full relative epsilon 2⁻²⁴ as the bound). What matters for a camera
 * path is each frame-to-frame step compared with the rounding of *that* step's endpoints:
 * `relativeError = max over steps of M_i·2⁻²⁴ / |eye_i − eye_{i−1}|`, with M_i the larger
 * max-norm of the two eyes (after subtracting the origin). Per-step magnitudes matter for
 * zoom paths: with the origin at the final POI, the tiny steps near the target have tiny
 * coordinates, and the huge coordinates far away come with huge steps.
 */
import { distance, sampleCount } from './pose';
import { sampleEye } from '../core/layout';
import type { Vec3 } from '../model/document';

/** float32 relative rounding bound, 2⁻²⁴. */
export const FLOAT32_RELATIVE_EPSILON = 2 ** -24;

/** Above this relative error of the smallest eye step we warn (0.1 % of a frame's motion). */
export const STEP_RELATIVE_ERROR_LIMIT = 1e-3;

export interface PrecisionReport {
  /** Largest |coordinate| of an eye position after subtracting `origin`, scene units. */
  magnitude: number;
  /** Smallest non-zero distance between consecutive eyes, scene units (Infinity if the eye never moves). */
  smallestStep: number;
  /** The worst step's M_i·2⁻²⁴ / step_i (0 if the eye never moves). */
  relativeError: number;
  /** Index of the sample that ends the worst step (0 if none). */
  worstSample: number;
  /** relativeError > {@link STEP_RELATIVE_ERROR_LIMIT}. */
  lossy: boolean;
}

const maxNorm = (e: Vec3, o: Vec3) => Math.max(Math.abs(e[0] - o[0]), Math.abs(e[1] - o[1]), Math.abs(e[2] - o[2]));

export function float32Precision(samples: Float64Array, origin: Vec3 = [0, 0, 0]): PrecisionReport {
  const n = sampleCount(samples);
  let magnitude = 0;
  for (let i = 0; i < n; i++) magnitude = Math.max(magnitude, maxNorm(sampleEye(samples, i), origin));
  let smallestStep = Infinity;
  let relativeError = 0;
  let worstSample = 0;
  let b = n > 0 ? sampleEye(samples, 0) : origin;
  for (let i = 1; i < n; i++) {
    const a = b;
    b = sampleEye(samples, i);
    const d = distance(b, a);
    if (d === 0) continue;
    smallestStep = Math.min(smallestStep, d);
    const err = (Math.max(maxNorm(b, origin), maxNorm(a, origin)) * FLOAT32_RELATIVE_EPSILON) / d;
    if (err > relativeError) {
      relativeError = err;
      worstSample = i;
    }
  }
  return { magnitude, smallestStep, relativeError, worstSample, lossy: relativeError > STEP_RELATIVE_ERROR_LIMIT };
}
