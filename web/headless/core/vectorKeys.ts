/**
 * Reference-vector cameras `(m, s, R)` as editor keyframes, for tests and
 * benchmarks that run a vector case through the user-facing API.
 *
 * Each case gives its `f` (the public ones use `f = 1`); with output aspect 1 the
 * vertical FOV is `2·atan(1/(2f))` (ARCHITECTURE.md: `f = 1/(2·aspect·tan(vfov/2))`),
 * `2·atan(1/2)` for `f = 1`. The keyframe stores the camera as the document does: POI `m`
 * and the eye offset `−f·s·a` (Eq. 9), which keeps full precision however small `s` is.
 * Use settings with `aspect: 1`.
 */
import type { Keyframe, Vec3 } from '../model/document';

/** A camera as the vectors store it: `R` row-major, columns r, u, a. */
export interface VectorCamera {
  m: number[];
  s: number;
  R: number[][];
}

/** Vertical FOV (degrees) for which the focal factor is `f` at aspect 1. */
export function focalFov(f: number): number {
  return (2 * Math.atan(0.5 / f) * 180) / Math.PI;
}

/** Vertical FOV (degrees) for which `f = 1` at aspect 1. */
export const UNIT_FOCAL_FOV = focalFov(1);

/** Keyframes for `cameras` at `knots`, times = knots / `framesPerSecond`, focal factor `f`. */
export function keyframesFromVectors(cameras: readonly VectorCamera[], knots: readonly number[], framesPerSecond: number, f = 1): Keyframe[] {
  return cameras.map((c, i) => {
    const column = (j: number): Vec3 => [c.R[0]![j]!, c.R[1]![j]!, c.R[2]![j]!];
    const a = column(2);
    const m: Vec3 = [c.m[0]!, c.m[1]!, c.m[2]!];
    return {
      id: `k${i}`,
      time: knots[i]! / framesPerSecond,
      poi: m,
      eyeOffset: [-f * c.s * a[0], -f * c.s * a[1], -f * c.s * a[2]],
      up: column(1),
      fov: focalFov(f),
      origin: 'user',
    };
  });
}
