/**
 * Reference-vector cameras `(m, s, R)` as editor keyframes, for tests and
 * benchmarks that run a vector case through the user-facing API.
 *
 * The vectors use `f = 1`; with output aspect 1 that is a vertical FOV of
 * `2·atan(1/2)` (ARCHITECTURE.md: `f = 1/(2·aspect·tan(vfov/2))`). The keyframe
 * stores them as the document does: POI `m` and the eye offset `−f·s·a` (Eq. 9), which
 * keeps full precision however small `s` is. Use settings with `aspect: 1`.
 */
import type { Keyframe, Vec3 } from '../model/document';

/** A camera as the vectors store it: `R` row-major, columns r, u, a. */
export interface VectorCamera {
  m: number[];
  s: number;
  R: number[][];
}

/** Vertical FOV (degrees) for which `f = 1` at aspect 1. */
export const UNIT_FOCAL_FOV = (2 * Math.atan(0.5) * 180) / Math.PI;

/** Keyframes for `cameras` at `knots`, times = knots / `framesPerSecond`. */
export function keyframesFromVectors(cameras: readonly VectorCamera[], knots: readonly number[], framesPerSecond: number): Keyframe[] {
  return cameras.map((c, i) => {
    const column = (j: number): Vec3 => [c.R[0]![j]!, c.R[1]![j]!, c.R[2]![j]!];
    const a = column(2);
    const m: Vec3 = [c.m[0]!, c.m[1]!, c.m[2]!];
    return {
      id: `k${i}`,
      time: knots[i]! / framesPerSecond,
      poi: m,
      eyeOffset: [-c.s * a[0], -c.s * a[1], -c.s * a[2]],
      up: column(1),
      fov: UNIT_FOCAL_FOV,
      origin: 'user',
    };
  });
}
