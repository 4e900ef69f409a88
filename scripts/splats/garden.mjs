/**
 * The splat sample scene "Garden boulder": what a phone capture of a mossy boulder in a
 * garden looks like once trained — a dense, surface-aligned ground of grass and soil, the
 * boulder with lichen, a small tree, grass blades, a sparse soft background (hedge and sky)
 * and a few floaters, colours with baked sunlight. Procedural and seeded (scripts/splats/
 * gaussians.mjs), so the same file comes out on every machine. Y up, metres, the boulder at
 * the origin on the ground (y = 0).
 */
import { GaussianSet, quatAxisAngle, quatFromZTo, quatMultiply, random } from './gaussians.mjs';

const SUN = normalize([0.45, 0.8, 0.35]);

function normalize(v) {
  const l = Math.hypot(v[0], v[1], v[2]) || 1;
  return [v[0] / l, v[1] / l, v[2] / l];
}

/** Smooth value noise from a few incommensurate sines (cheap, deterministic, band-limited). */
function noise(x, y, z) {
  return (
    0.5 * Math.sin(1.7 * x + 0.3 * z + 1.3) * Math.cos(1.3 * z - 0.7 * y + 0.2) +
    0.3 * Math.sin(3.9 * x - 2.3 * z + 2.1 + 1.1 * y) +
    0.2 * Math.sin(7.3 * z + 5.1 * x - 0.4 + 3.7 * y)
  );
}

const shade = (rgb, n, ambient = 0.5) => {
  const d = Math.max(0, n[0] * SUN[0] + n[1] * SUN[1] + n[2] * SUN[2]);
  const k = ambient + (1 - ambient) * d;
  return rgb.map((c) => Math.min(1, c * k));
};

const jitter = (rand, rgb, amount) => rgb.map((c) => Math.min(1, Math.max(0, c + (rand() - 0.5) * amount)));

/** A flat disk splat lying on the surface with normal `n`, random spin about it. */
function surfaceSplat(set, rand, p, n, size, flat, rgb, alpha, sh) {
  const q = quatMultiply(quatFromZTo(n), quatAxisAngle([0, 0, 1], rand() * Math.PI * 2));
  const s = size * (0.6 + 0.8 * rand());
  set.push(p, [s, s * (0.5 + 0.5 * rand()), s * flat], q, rgb, alpha, sh);
}

const groundHeight = (x, z) => 0.06 * noise(0.8 * x, 0, 0.8 * z) - 0.02;

/** The garden scene with about `count` Gaussians (SH degree 0). */
export function gardenGaussians(count = 160_000, seed = 18) {
  const rand = random(seed);
  const set = new GaussianSet(count + 16, 0);
  const share = (f) => Math.floor(count * f);

  // Ground: grass with soil patches, denser near the boulder (where the capture looked).
  for (let i = 0, n = share(0.42); i < n; i++) {
    const r = 12.5 * Math.sqrt(rand()) ** 1.6;
    const a = rand() * Math.PI * 2;
    const x = r * Math.cos(a);
    const z = r * Math.sin(a);
    const y = groundHeight(x, z);
    const soil = noise(0.9 * x + 4, 0, 0.9 * z - 2) > 0.45;
    const base = soil ? [0.42, 0.31, 0.2] : [0.3 + 0.12 * noise(2 * x, 0, 2 * z), 0.5 + 0.1 * noise(3 * z, 0, x), 0.18];
    const nrm = normalize([-0.1 * noise(x, 1, z), 1, -0.1 * noise(z, 2, x)]);
    surfaceSplat(set, rand, [x, y, z], nrm, 0.025 + 0.05 * (r / 12.5) ** 1.5, 0.12, shade(jitter(rand, base, 0.12), nrm, 0.6), 0.85 + 0.15 * rand());
  }
  // The boulder: a lumpy ellipsoid with grey stone, lichen and moss on top, darker underneath.
  for (let i = 0, n = share(0.3); i < n; i++) {
    const u = 2 * rand() - 1;
    const phi = rand() * Math.PI * 2;
    const sq = Math.sqrt(1 - u * u);
    const dir = [sq * Math.cos(phi), u, sq * Math.sin(phi)];
    const bump = 1 + 0.12 * noise(3 * dir[0], 3 * dir[1], 3 * dir[2]) + 0.04 * noise(9 * dir[0], 9 * dir[1], 9 * dir[2]);
    const radii = [1.05, 0.72, 0.85];
    const p = [dir[0] * radii[0] * bump, 0.55 + dir[1] * radii[1] * bump, dir[2] * radii[2] * bump];
    if (p[1] < -0.02) continue;
    const nrm = normalize([dir[0] / radii[0], dir[1] / radii[1], dir[2] / radii[2]]);
    const lichen = noise(5 * dir[0] + 1, 5 * dir[1], 5 * dir[2] - 3) > 0.5;
    const moss = dir[1] > 0.55 && noise(4 * dir[0], 2, 4 * dir[2]) > 0.1;
    let base = moss ? [0.25, 0.42, 0.14] : lichen ? [0.72, 0.7, 0.48] : [0.5, 0.49, 0.47];
    const occlusion = 0.55 + 0.45 * Math.min(1, Math.max(0, p[1] / 0.5));
    base = base.map((c) => c * occlusion);
    surfaceSplat(set, rand, p, nrm, 0.022, 0.15, shade(jitter(rand, base, 0.08), nrm, 0.45), 0.9 + 0.1 * rand());
  }
  // Tree: trunk and a crown of leaf clusters.
  const tree = [2.6, 0, -1.8];
  for (let i = 0, n = share(0.04); i < n; i++) {
    const h = 2.1 * rand();
    const a = rand() * Math.PI * 2;
    const rr = 0.14 - 0.04 * (h / 2.1);
    const nrm = [Math.cos(a), 0, Math.sin(a)];
    const p = [tree[0] + rr * nrm[0], h, tree[2] + rr * nrm[2]];
    surfaceSplat(set, rand, p, nrm, 0.02, 0.2, shade(jitter(rand, [0.36, 0.25, 0.16], 0.08), nrm, 0.5), 0.95);
  }
  const clusters = Array.from({ length: 14 }, () => [tree[0] + 1.1 * (rand() - 0.5) * 1.6, 2.5 + 0.9 * (rand() - 0.5) * 1.4, tree[2] + 1.1 * (rand() - 0.5) * 1.6]);
  for (let i = 0, n = share(0.14); i < n; i++) {
    const c = clusters[Math.floor(rand() * clusters.length)];
    const d = normalize([rand() - 0.5, rand() - 0.5, rand() - 0.5]);
    const r = 0.42 * Math.cbrt(rand());
    const p = [c[0] + d[0] * r, c[1] + d[1] * r, c[2] + d[2] * r];
    const outward = normalize([p[0] - tree[0], p[1] - 2.5, p[2] - tree[2]]);
    const leaf = [0.2 + 0.1 * rand(), 0.4 + 0.15 * rand(), 0.12];
    surfaceSplat(set, rand, p, normalize([d[0] + outward[0], d[1] + outward[1], d[2] + outward[2]]), 0.03, 0.3, shade(leaf, outward, 0.45), 0.8 + 0.2 * rand());
  }
  // Grass blades: thin upright splats.
  for (let i = 0, n = share(0.05); i < n; i++) {
    const r = 1.2 + 4.5 * rand();
    const a = rand() * Math.PI * 2;
    const x = r * Math.cos(a);
    const z = r * Math.sin(a);
    const q = quatMultiply(quatAxisAngle([0, 1, 0], rand() * Math.PI), quatAxisAngle([1, 0, 0], 0.25 * (rand() - 0.5)));
    set.push([x, groundHeight(x, z) + 0.02, z], [0.005, 0.022 + 0.018 * rand(), 0.003], q, jitter(rand, [0.3, 0.5, 0.17], 0.12), 0.75);
  }
  // Background: a hedge ring and a sky dome of large soft splats, as captures have at their edges.
  for (let i = 0, n = share(0.03); i < n; i++) {
    const a = rand() * Math.PI * 2;
    const r = 11 + 2 * rand();
    const p = [r * Math.cos(a), -0.2 + 2 * rand() ** 0.7, r * Math.sin(a)];
    const s = 0.12 + 0.15 * rand();
    set.push(p, [s, s, s], [1, 0, 0, 0], jitter(rand, [0.12, 0.24, 0.1], 0.08), 0.7);
  }
  for (let i = 0, n = share(0.015); i < n; i++) {
    const a = rand() * Math.PI * 2;
    const e = Math.asin(rand());
    const r = 26 + 4 * rand();
    const p = [r * Math.cos(a) * Math.cos(e), 2 + r * Math.sin(e), r * Math.sin(a) * Math.cos(e)];
    const s = 1.4 + 1.6 * rand();
    const t = Math.sin(e);
    set.push(p, [s, s, s * 0.5], quatFromZTo(normalize([-p[0], -p[1], -p[2]])), [0.62 + 0.2 * t, 0.74 + 0.12 * t, 0.9], 0.5);
  }
  // Floaters: faint specks in the air, the artefact every capture has.
  for (let i = 0, n = share(0.005); i < n; i++) {
    const p = [(rand() - 0.5) * 10, 0.3 + 2.5 * rand(), (rand() - 0.5) * 10];
    const s = 0.01 + 0.03 * rand();
    set.push(p, [s, s, s], [1, 0, 0, 0], jitter(rand, [0.6, 0.6, 0.55], 0.3), 0.25 * rand());
  }
  return set;
}

/**
 * A compact test subject for fixtures and benchmarks: a ball of `count` splats (radius 1,
 * centre at the origin) in saturated orange with a blue band, SH degree `shDegree` (the rest
 * coefficients small, so every degree looks the same from the front).
 */
export function ballGaussians(count, shDegree = 0, seed = 7) {
  const rand = random(seed);
  const set = new GaussianSet(count, shDegree);
  const rest = 3 * ((shDegree + 1) ** 2 - 1);
  const sh = new Float32Array(rest);
  for (let i = 0; i < count; i++) {
    const u = 2 * rand() - 1;
    const phi = rand() * Math.PI * 2;
    const sq = Math.sqrt(1 - u * u);
    const n = [sq * Math.cos(phi), u, sq * Math.sin(phi)];
    const band = Math.abs(u) < 0.2;
    const rgb = band ? [0.15, 0.35, 0.95] : [0.98, 0.55, 0.1];
    for (let k = 0; k < rest; k++) sh[k] = 0.02 * (rand() - 0.5);
    // Dense enough that the 1σ ellipsoids (what Spark's raycast hits) cover the shell.
    const size = Math.max(0.004, 3.4 / Math.sqrt(count));
    surfaceSplat(set, rand, n, n, size, 0.2, shade(rgb, n, 0.6), 0.95, sh);
  }
  return set;
}
