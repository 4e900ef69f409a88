/**
 * Deterministic procedural helpers shared by the sample scenes: a seeded
 * random generator, smooth value noise and textures painted from a function.
 * Textures are `DataTexture`s, so they build in the browser and in node alike.
 */
import * as THREE from 'three';

/** Seeded uniform random numbers in [0, 1) (mulberry32). Same seed, same sequence. */
export function seededRandom(seed: number): () => number {
  let state = seed >>> 0;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function hash2(ix: number, iy: number, seed: number): number {
  let h = Math.imul(ix, 374761393) ^ Math.imul(iy, 668265263) ^ Math.imul(seed, 2246822519);
  h = Math.imul(h ^ (h >>> 13), 1274126177);
  return ((h ^ (h >>> 16)) >>> 0) / 4294967296;
}

/** Smooth 2D value noise in [0, 1], period-free; `seed` picks the pattern. */
export function valueNoise(x: number, y: number, seed = 0): number {
  const ix = Math.floor(x);
  const iy = Math.floor(y);
  const fx = x - ix;
  const fy = y - iy;
  const sx = fx * fx * (3 - 2 * fx);
  const sy = fy * fy * (3 - 2 * fy);
  const a = hash2(ix, iy, seed);
  const b = hash2(ix + 1, iy, seed);
  const c = hash2(ix, iy + 1, seed);
  const d = hash2(ix + 1, iy + 1, seed);
  return a + (b - a) * sx + (c - a) * sy + (a - b - c + d) * sx * sy;
}

/** Fractal sum of `octaves` value-noise layers, normalised to [0, 1]. */
export function fractalNoise(x: number, y: number, octaves: number, seed = 0): number {
  let sum = 0;
  let amplitude = 1;
  let total = 0;
  for (let o = 0; o < octaves; o++) {
    sum += amplitude * valueNoise(x * 2 ** o, y * 2 ** o, seed + o);
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}

/** An sRGB colour as three bytes-to-be in [0, 1]. */
export type Rgb = [number, number, number];

/**
 * A `size`×`size` sRGB texture whose texel at (u, v) ∈ [0, 1]² (v up) is `paint(u, v)`.
 * Mipmapped, repeat-wrapped; `size` must be a power of two.
 */
export function paintedTexture(size: number, paint: (u: number, v: number) => Rgb): THREE.DataTexture {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const [r, g, b] = paint((x + 0.5) / size, (y + 0.5) / size);
      const i = 4 * (y * size + x);
      data[i] = Math.round(255 * Math.min(1, Math.max(0, r)));
      data[i + 1] = Math.round(255 * Math.min(1, Math.max(0, g)));
      data[i + 2] = Math.round(255 * Math.min(1, Math.max(0, b)));
      data[i + 3] = 255;
    }
  }
  const texture = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.generateMipmaps = true;
  texture.minFilter = THREE.LinearMipmapLinearFilter;
  texture.magFilter = THREE.LinearFilter;
  texture.anisotropy = 4;
  texture.needsUpdate = true;
  return texture;
}

/** Linear blend of two colours, `t` ∈ [0, 1]. */
export function mix(a: Rgb, b: Rgb, t: number): Rgb {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

function hash3(ix: number, iy: number, iz: number, seed: number): number {
  return hash2(ix ^ Math.imul(iz, 1440662683), iy, seed);
}

/** Smooth 3D value noise in [0, 1]; for seamless patterns on spheres. */
export function valueNoise3(x: number, y: number, z: number, seed = 0): number {
  const ix = Math.floor(x);
  const iy = Math.floor(y);
  const iz = Math.floor(z);
  const s = (t: number) => t * t * (3 - 2 * t);
  const fx = s(x - ix);
  const fy = s(y - iy);
  const fz = s(z - iz);
  const lerp = (a: number, b: number, t: number) => a + (b - a) * t;
  const plane = (k: number) =>
    lerp(lerp(hash3(ix, iy, k, seed), hash3(ix + 1, iy, k, seed), fx), lerp(hash3(ix, iy + 1, k, seed), hash3(ix + 1, iy + 1, k, seed), fx), fy);
  return lerp(plane(iz), plane(iz + 1), fz);
}

/** Fractal sum of 3D value noise, normalised to [0, 1]. */
export function fractalNoise3(x: number, y: number, z: number, octaves: number, seed = 0): number {
  let sum = 0;
  let amplitude = 1;
  let total = 0;
  for (let o = 0; o < octaves; o++) {
    const f = 2 ** o;
    sum += amplitude * valueNoise3(x * f, y * f, z * f, seed + o);
    total += amplitude;
    amplitude *= 0.5;
  }
  return sum / total;
}

/** The unit-sphere point at equirectangular texture coordinates (u, v) ∈ [0, 1]² (three.js SphereGeometry mapping). */
export function spherePoint(u: number, v: number): [number, number, number] {
  const lon = 2 * Math.PI * u;
  const lat = Math.PI * (v - 0.5);
  return [-Math.cos(lat) * Math.cos(lon), Math.sin(lat), Math.cos(lat) * Math.sin(lon)];
}
