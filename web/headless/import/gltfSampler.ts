/**
 * Evaluating one glTF animation sampler at a time (glTF 2.0 spec §3.11 and Appendix C):
 * STEP, LINEAR (spherical for rotations, by the shortest arc as three.js plays it) and
 * CUBICSPLINE (Hermite with the in/out tangents scaled by the key interval; rotations
 * normalized afterwards). Before the first key and after the last the end values hold.
 */
import { ImportError } from './recording';

export type Interpolation = 'STEP' | 'LINEAR' | 'CUBICSPLINE';

export interface Sampler {
  /** Key times, seconds, increasing. */
  input: Float64Array;
  /** Values, `size` per key (three per key for CUBICSPLINE: in-tangent, value, out-tangent). */
  output: Float64Array;
  size: number;
  interpolation: Interpolation;
  /** Unit quaternions (x, y, z, w): slerp and normalization. */
  rotation: boolean;
}

/** Checks counts and order; throws ImportError naming `what`. */
export function makeSampler(what: string, input: Float64Array, output: Float64Array, size: number, interpolation: string | undefined, rotation: boolean): Sampler {
  const mode = (interpolation ?? 'LINEAR') as Interpolation;
  if (mode !== 'STEP' && mode !== 'LINEAR' && mode !== 'CUBICSPLINE') throw new ImportError(`${what}: unknown interpolation "${interpolation}"`);
  const perKey = (mode === 'CUBICSPLINE' ? 3 : 1) * size;
  if (input.length === 0) throw new ImportError(`${what} has no keys`);
  if (output.length !== input.length * perKey) throw new ImportError(`${what}: ${input.length} key times but ${output.length / size} values`);
  for (let i = 1; i < input.length; i++) {
    if (!(input[i]! > input[i - 1]!)) throw new ImportError(`${what}: key times do not increase (${input[i - 1]} then ${input[i]} s)`);
  }
  return { input, output, size, interpolation: mode, rotation };
}

function valueAt(s: Sampler, key: number): number[] {
  const size = s.size;
  const base = s.interpolation === 'CUBICSPLINE' ? (3 * key + 1) * size : key * size;
  return Array.from(s.output.subarray(base, base + size));
}

function slerp(a: number[], b0: number[], u: number): number[] {
  let cos = a[0]! * b0[0]! + a[1]! * b0[1]! + a[2]! * b0[2]! + a[3]! * b0[3]!;
  const b = cos < 0 ? b0.map((v) => -v) : b0;
  cos = Math.abs(cos);
  if (cos > 1 - 1e-12) return normalize(a.map((v, i) => v + (b[i]! - v) * u));
  const angle = Math.acos(Math.min(1, cos));
  const sin = Math.sin(angle);
  const wa = Math.sin((1 - u) * angle) / sin;
  const wb = Math.sin(u * angle) / sin;
  return normalize(a.map((v, i) => wa * v + wb * b[i]!));
}

function normalize(q: number[]): number[] {
  const n = Math.hypot(...q);
  return n > 0 ? q.map((v) => v / n) : [0, 0, 0, 1];
}

function hermite(s: Sampler, k: number, u: number, dt: number): number[] {
  const size = s.size;
  const at = (key: number, part: number) => s.output.subarray((3 * key + part) * size, (3 * key + part + 1) * size);
  const [v0, b0, a1, v1] = [at(k, 1), at(k, 2), at(k + 1, 0), at(k + 1, 1)];
  const u2 = u * u;
  const u3 = u2 * u;
  const out = Array.from({ length: size }, (_, i) =>
    (2 * u3 - 3 * u2 + 1) * v0[i]! + dt * (u3 - 2 * u2 + u) * b0[i]! + (-2 * u3 + 3 * u2) * v1[i]! + dt * (u3 - u2) * a1[i]!,
  );
  return s.rotation ? normalize(out) : out;
}

/** The sampler's value at time `t` (seconds). */
export function sampleAt(s: Sampler, t: number): number[] {
  const { input } = s;
  const n = input.length;
  if (t <= input[0]! || n === 1) return valueAt(s, 0);
  if (t >= input[n - 1]!) return valueAt(s, n - 1);
  // The key interval containing t: input[k] ≤ t < input[k + 1].
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (input[mid]! <= t) lo = mid;
    else hi = mid;
  }
  const dt = input[lo + 1]! - input[lo]!;
  const u = (t - input[lo]!) / dt;
  switch (s.interpolation) {
    case 'STEP':
      return valueAt(s, lo);
    case 'CUBICSPLINE':
      return hermite(s, lo, u, dt);
    case 'LINEAR': {
      const a = valueAt(s, lo);
      const b = valueAt(s, lo + 1);
      return s.rotation ? slerp(a, b, u) : a.map((v, i) => v + (b[i]! - v) * u);
    }
  }
}
