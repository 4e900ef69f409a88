/**
 * A keyframe's camera is stored as the POI plus the eye's offset from it
 * (`eyeOffset = eye − poi`, schema.ts). These helpers are the one place that converts
 * between that and an absolute eye, so no caller repeats `poi + offset` arithmetic.
 *
 * Precision: the offset keeps full relative precision at any zoom. Forming the absolute
 * eye (`eyeOf`) rounds it to the precision of the POI's magnitude, which is what drawing
 * and exporting absolute positions need anyway; `withPoi` moves the POI without going
 * through the absolute eye, so the eye stays exactly where it was.
 */
import type { CameraView, KeyframeCamera, Vec3 } from './schema';

/** `a + b`. */
export function addVec3(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

/** `a − b`. */
export function subVec3(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

/** The keyframe's absolute eye, `poi + eyeOffset` (rounded to the POI's magnitude). */
export function eyeOf(k: Pick<KeyframeCamera, 'poi' | 'eyeOffset'>): Vec3 {
  return addVec3(k.poi, k.eyeOffset);
}

/** The keyframe's camera as a look-at view with an absolute eye (for navigation and drawing). */
export function viewOf(k: KeyframeCamera): CameraView {
  return { eye: eyeOf(k), poi: [...k.poi], up: [...k.up], fov: k.fov };
}

/**
 * Keyframe camera fields from a look-at view: `eyeOffset = eye − poi`. The offset is as
 * precise as the view's absolute eye; a caller that knows the offset more precisely (the
 * navigation camera keeps its own) builds the fields directly.
 */
export function keyframeFromView(view: CameraView): KeyframeCamera {
  return { poi: [...view.poi], eyeOffset: subVec3(view.eye, view.poi), up: [...view.up], fov: view.fov };
}

/** The fields that move the eye to `eye`, keeping the POI: a new offset `eye − poi`. */
export function withEye(k: Pick<KeyframeCamera, 'poi'>, eye: Vec3): Pick<KeyframeCamera, 'eyeOffset'> {
  return { eyeOffset: subVec3(eye, k.poi) };
}

/**
 * The fields that move the POI to `poi` and keep the eye where it is: the offset becomes
 * `(old poi − poi) + old offset`, which never forms the absolute eye (exact for a POI moved
 * by a small step at any magnitude).
 */
export function withPoi(k: Pick<KeyframeCamera, 'poi' | 'eyeOffset'>, poi: Vec3): Pick<KeyframeCamera, 'poi' | 'eyeOffset'> {
  return { poi: [...poi], eyeOffset: addVec3(subVec3(k.poi, poi), k.eyeOffset) };
}
