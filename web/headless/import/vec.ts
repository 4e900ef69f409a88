/** The few f64 vector operations the importers need, on the model's `Vec3`. */
import type { Vec3 } from '../model/document';

export function sub(a: Vec3, b: Vec3): Vec3 {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}

export function add(a: Vec3, b: Vec3): Vec3 {
  return [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
}

export function scale(a: Vec3, k: number): Vec3 {
  return [a[0] * k, a[1] * k, a[2] * k];
}

export function dot(a: Vec3, b: Vec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

export function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

export function length(a: Vec3): number {
  return Math.hypot(a[0], a[1], a[2]);
}

/** `a / |a|`, or null for a zero or non-finite vector. */
export function normalized(a: Vec3): Vec3 | null {
  const n = length(a);
  return n > 0 && Number.isFinite(n) ? scale(a, 1 / n) : null;
}

/**
 * A frame's `forward` and `up` made unit and orthogonal (Gram–Schmidt on up); null when
 * either is zero or they are parallel (the roll is then undefined).
 */
export function orthonormalView(forward: Vec3, up: Vec3): { forward: Vec3; up: Vec3 } | null {
  const f = normalized(forward);
  if (!f) return null;
  const u = normalized(sub(up, scale(f, dot(up, f))));
  // An up within ~1e-6 rad of the view direction leaves no usable roll.
  if (!u || length(cross(f, normalized(up) ?? [0, 0, 0])) < 1e-6) return null;
  return { forward: f, up: u };
}
