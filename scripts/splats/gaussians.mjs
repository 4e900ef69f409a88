/**
 * Procedural 3D Gaussians and the 3DGS `.ply` writer behind the splat sample scene, the splat
 * e2e fixtures and the splat benchmarks (scripts/splats/). Plain Node, no dependencies.
 *
 * The `.ply` is the layout the original 3DGS training code writes (binary little endian, one
 * `vertex` element): x y z, nx ny nz, f_dc_0..2, f_rest_0..(3·((d+1)²−1)−1) for SH degree d,
 * opacity (logit), scale_0..2 (natural log), rot_0..3 (w x y z, unnormalised allowed).
 * Colours are stored as the degree-0 SH coefficient: f_dc = (rgb − 0.5) / SH_C0.
 * Conventions: right-handed, Y up (the editor's world), metres.
 */

/** The degree-0 spherical-harmonic basis constant, 1 / (2·sqrt(π)). */
export const SH_C0 = 0.28209479177387814;

/** Deterministic PRNG (mulberry32): the same seed gives the same scene on every machine. */
export function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Coefficients per colour channel beyond the DC term, for SH degree 0–3. */
export const shRestPerChannel = (degree) => (degree + 1) ** 2 - 1;

/** A growing list of Gaussians (positions, linear scales, unit quaternions w x y z, rgb 0–1, opacity 0–1). */
export class GaussianSet {
  constructor(capacity, shDegree = 0) {
    this.shDegree = shDegree;
    this.count = 0;
    this.capacity = capacity;
    this.position = new Float32Array(capacity * 3);
    this.scale = new Float32Array(capacity * 3);
    this.rotation = new Float32Array(capacity * 4);
    this.color = new Float32Array(capacity * 3);
    this.opacity = new Float32Array(capacity);
    this.shRest = new Float32Array(capacity * 3 * shRestPerChannel(shDegree));
  }

  /** Adds one Gaussian; `sh` (optional) holds the rest coefficients channel by channel (r…, g…, b…). */
  push(p, s, q, rgb, alpha, sh) {
    if (this.count >= this.capacity) throw new Error(`GaussianSet: capacity ${this.capacity} exceeded`);
    const i = this.count++;
    this.position.set(p, 3 * i);
    this.scale.set(s, 3 * i);
    this.rotation.set(q, 4 * i);
    this.color.set(rgb, 3 * i);
    this.opacity[i] = alpha;
    const rest = 3 * shRestPerChannel(this.shDegree);
    if (sh && rest > 0) this.shRest.set(sh.slice(0, rest), rest * i);
  }
}

/** The property names of a 3DGS vertex for SH degree `degree`, in file order. */
export function plyProperties(degree) {
  const rest = 3 * shRestPerChannel(degree);
  return ['x', 'y', 'z', 'nx', 'ny', 'nz', 'f_dc_0', 'f_dc_1', 'f_dc_2', ...Array.from({ length: rest }, (_, k) => `f_rest_${k}`), 'opacity', 'scale_0', 'scale_1', 'scale_2', 'rot_0', 'rot_1', 'rot_2', 'rot_3'];
}

const logit = (a) => {
  const c = Math.min(1 - 1e-6, Math.max(1e-6, a));
  return Math.log(c / (1 - c));
};

/** The set as a binary 3DGS `.ply` (Uint8Array). */
export function writeGaussianPly(set) {
  const names = plyProperties(set.shDegree);
  const header = `ply\nformat binary_little_endian 1.0\ncomment procedural Gaussians (optflowcam scripts/splats)\nelement vertex ${set.count}\n${names.map((n) => `property float ${n}`).join('\n')}\nend_header\n`;
  const headerBytes = new TextEncoder().encode(header);
  const stride = names.length;
  const body = new Float32Array(set.count * stride);
  const rest = 3 * shRestPerChannel(set.shDegree);
  for (let i = 0; i < set.count; i++) {
    const o = i * stride;
    body[o] = set.position[3 * i];
    body[o + 1] = set.position[3 * i + 1];
    body[o + 2] = set.position[3 * i + 2];
    // nx ny nz stay 0 (3DGS writes zeros).
    for (let c = 0; c < 3; c++) body[o + 6 + c] = (set.color[3 * i + c] - 0.5) / SH_C0;
    for (let k = 0; k < rest; k++) body[o + 9 + k] = set.shRest[rest * i + k];
    const after = o + 9 + rest;
    body[after] = logit(set.opacity[i]);
    for (let c = 0; c < 3; c++) body[after + 1 + c] = Math.log(Math.max(1e-9, set.scale[3 * i + c]));
    for (let c = 0; c < 4; c++) body[after + 4 + c] = set.rotation[4 * i + c];
  }
  const out = new Uint8Array(headerBytes.length + body.byteLength);
  out.set(headerBytes, 0);
  out.set(new Uint8Array(body.buffer), headerBytes.length);
  return out;
}

/** The unit quaternion (w x y z) turning +Z onto the unit vector `n`. */
export function quatFromZTo(n) {
  const [x, y, z] = n;
  if (z < -0.999999) return [0, 1, 0, 0]; // 180° about X
  const w = 1 + z;
  const len = Math.hypot(w, -y, x);
  return [w / len, -y / len, x / len, 0];
}

/** The unit quaternion (w x y z) of a rotation by `angle` about the unit `axis`. */
export function quatAxisAngle(axis, angle) {
  const s = Math.sin(angle / 2);
  return [Math.cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s];
}

/** Hamilton product a·b of quaternions (w x y z). */
export function quatMultiply(a, b) {
  const [aw, ax, ay, az] = a;
  const [bw, bx, by, bz] = b;
  return [aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw];
}
