/**
 * Move / rotate / scale the whole path (line a path up with a scene that moved):
 * every keyframe's POI goes through `p ↦ pivot + s·R·(p − pivot) + t`, its eye offset
 * and up through `R` (the offset also scaled by `s`), so the eye follows the same map.
 * Times, FOV and every setting stay as they are; the camera sees the moved scene as it
 * saw the old one. A pure edit (edit.ts); the editor applies it as one undo entry.
 *
 * Rotation: Euler angles in degrees about the world X, then Y, then Z axes (R = Rz·Ry·Rx),
 * right-handed, Y up.
 */
import type { CameraDocument, Keyframe, Vec3 } from './schema';
import { validateCurrentDocument } from './validate';

export interface PathTransform {
  /** Added after rotating and scaling, scene units. */
  translate: Vec3;
  /** Degrees about X, Y, Z (applied in that order). */
  rotateDeg: Vec3;
  /** Uniform scale (> 0). */
  scale: number;
  /** The fixed point of rotation and scale (e.g. {@link pathCentre}). */
  pivot: Vec3;
}

type Mat3 = [Vec3, Vec3, Vec3];

/** Row-major R = Rz·Ry·Rx for angles in degrees. */
export function rotationMatrix([ax, ay, az]: Vec3): Mat3 {
  const r = Math.PI / 180;
  const [cx, sx, cy, sy, cz, sz] = [Math.cos(ax * r), Math.sin(ax * r), Math.cos(ay * r), Math.sin(ay * r), Math.cos(az * r), Math.sin(az * r)];
  return [
    [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
    [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
    [-sy, cy * sx, cy * cx],
  ];
}

function apply(m: Mat3, v: Vec3, s = 1): Vec3 {
  return [0, 1, 2].map((i) => s * (m[i]![0] * v[0] + m[i]![1] * v[1] + m[i]![2] * v[2])) as Vec3;
}

/** The mean of the keyframes' POIs: where rotate and scale pivot by default. [0, 0, 0] without keyframes. */
export function pathCentre(keys: readonly Keyframe[]): Vec3 {
  if (keys.length === 0) return [0, 0, 0];
  const sum = keys.reduce<Vec3>((acc, k) => [acc[0] + k.poi[0], acc[1] + k.poi[1], acc[2] + k.poi[2]], [0, 0, 0]);
  return [sum[0] / keys.length, sum[1] / keys.length, sum[2] / keys.length];
}

/** Whether `t` changes nothing. */
export function isIdentity(t: Omit<PathTransform, 'pivot'>): boolean {
  return t.scale === 1 && t.translate.every((x) => x === 0) && t.rotateDeg.every((x) => x === 0);
}

/**
 * The document with every keyframe transformed (module docs). Returns the input document
 * for an identity, a scale that is not a positive finite number, or a result the
 * document's limits refuse (e.g. coordinates beyond LIMITS.maxAbsCoordinate).
 */
export function transformPath(doc: CameraDocument, t: PathTransform): CameraDocument {
  if (!(t.scale > 0) || !Number.isFinite(t.scale) || isIdentity(t)) return doc;
  if (![...t.translate, ...t.rotateDeg, ...t.pivot].every(Number.isFinite)) return doc;
  const m = rotationMatrix(t.rotateDeg);
  const keyframes = doc.keyframes.map((k): Keyframe => {
    const rel: Vec3 = [k.poi[0] - t.pivot[0], k.poi[1] - t.pivot[1], k.poi[2] - t.pivot[2]];
    const moved = apply(m, rel, t.scale);
    return {
      ...k,
      poi: [t.pivot[0] + moved[0] + t.translate[0], t.pivot[1] + moved[1] + t.translate[1], t.pivot[2] + moved[2] + t.translate[2]],
      eyeOffset: apply(m, k.eyeOffset, t.scale),
      up: apply(m, k.up),
    };
  });
  const next = { ...doc, keyframes };
  return validateCurrentDocument(next).ok ? next : doc;
}
