/**
 * The "star-field" sample: a procedural galaxy of about a million stars in light years (ly), Y up,
 * the galactic plane y ≈ 0, the home star at the origin. In the paper's spirit (Fig. 9, Gaia Sky):
 * one default path zooms from 1e-4 ly (6 AU) beside a star to 1.2e5 ly above the whole galaxy,
 * a factor of 1.2e9 in distance (and view width).
 *
 * Populations (counts in STAR_FIELD_COUNTS), all from one seeded generator (deterministic):
 * - the home system: a Sun-like star at the origin with a K companion 23 AU away and a red dwarf
 *   at 0.2 ly (an Alpha-Centauri-like triple), a cloud of its own so its chunk origin is the star;
 * - the solar neighbourhood: the measured local density (0.004 stars / ly³) to 50 ly, falling as r⁻³
 *   to where it meets the disc's density (2000 ly);
 * - the disc: exponential in radius (scale length 8500 ly, to 60000 ly), sech² in height (700 ly),
 *   most stars on four logarithmic spiral arms (pitch 12°) where young hot stars gather;
 * - the bulge: a flattened, barred Hernquist-like core (scale 2800 ly), old red stars;
 * - twenty globular clusters in the halo.
 * Colours come from a temperature per star (blackbody → sRGB); world sizes grow as √luminosity,
 * so with the points' fade below the floor a star's light falls as 1/distance² (pointMaterial.ts).
 */
import * as THREE from 'three';
import { buildPointCloud, type PointStyle } from '../points/pointCloudObject';
import type { PointCloud } from '../points/pointCloud';
import { seededRandom } from './procedural';
import { sceneContent, type SceneContent } from './sceneContent';

/** Where the galactic centre is, ly (the home star sits 26000 ly out, 60 ly above the plane). */
export const GALACTIC_CENTRE: readonly [number, number, number] = [26000, -60, 0];
/** The home system's stars (ly): position, temperature (K), luminosity (Sun = 1). */
export const HOME_STARS = [
  { name: 'home A', position: [0, 0, 0], temperature: 5790, luminosity: 1.5 },
  { name: 'home B', position: [3.2e-4, 0.4e-4, -1.6e-4], temperature: 5260, luminosity: 0.5 },
  { name: 'home C', position: [-0.13, 0.05, 0.15], temperature: 3040, luminosity: 0.0017 },
] as const;
export const STAR_FIELD_COUNTS = { neighbourhood: 25_000, disc: 790_000, bulge: 150_000, clusters: 20, clusterStars: 1_500 } as const;
/** World diameter (ly) of a star of the Sun's luminosity: 2 px at 4 ly, the cap (48 px at the default size) within 0.16 ly. */
export const SUN_WORLD_SIZE_LY = 0.01;

const DISC_SCALE_LENGTH = 8500;
const DISC_RADIUS = 60000;
const DISC_SCALE_HEIGHT = 700;
const ARM_PITCH = (12 * Math.PI) / 180;
const BULGE_SCALE = 2800;

/** sRGB bytes of a blackbody at `kelvin` (Tanner Helland's fit of the CIE colour, 1000–40000 K). */
export function temperatureColour(kelvin: number): [number, number, number] {
  const t = Math.min(40000, Math.max(1000, kelvin)) / 100;
  const r = t <= 66 ? 255 : 329.698727446 * (t - 60) ** -0.1332047592;
  const g = t <= 66 ? 99.4708025861 * Math.log(t) - 161.1195681661 : 288.1221695283 * (t - 60) ** -0.0755148492;
  const b = t >= 66 ? 255 : t <= 19 ? 0 : 138.5177312231 * Math.log(t - 10) - 305.0447927307;
  const clamp = (v: number) => Math.max(0, Math.min(255, Math.round(v)));
  return [clamp(r), clamp(g), clamp(b)];
}

/** Main-sequence-like luminosity (Sun = 1) for a temperature, with a giant now and then. */
function luminosityOf(kelvin: number, giant: boolean): number {
  const main = (kelvin / 5790) ** 6;
  return Math.min(3e4, giant ? Math.max(main * 200, 60) : Math.max(main, 3e-4));
}

type Random = () => number;
const gaussian = (random: Random) => Math.sqrt(-2 * Math.log(1 - random())) * Math.cos(2 * Math.PI * random());

/** A temperature drawn for a population: `young` favours hot blue stars (arms), `old` cool red ones (bulge). */
function temperatureFor(random: Random, kind: 'young' | 'field' | 'old'): number {
  const u = random();
  if (kind === 'young' && u < 0.35) return 9000 + 16000 * random() ** 2;
  if (kind === 'old') return 3000 + 2800 * random() ** 0.7;
  if (u < 0.45) return 3000 + 900 * random();
  if (u < 0.72) return 3900 + 1300 * random();
  if (u < 0.88) return 5200 + 800 * random();
  if (u < 0.97) return 6000 + 1500 * random();
  return 7500 + 4000 * random();
}

/** temperatureColour at 512 log-spaced temperatures, 1000–40000 K, 3 bytes each (the writer's lookup). */
const COLOUR_TABLE_SIZE = 512;
const COLOUR_TABLE = (() => {
  const table = new Uint8Array(COLOUR_TABLE_SIZE * 3);
  for (let i = 0; i < COLOUR_TABLE_SIZE; i++) table.set(temperatureColour(1000 * 40 ** (i / (COLOUR_TABLE_SIZE - 1))), 3 * i);
  return table;
})();
const COLOUR_TABLE_STEP = (COLOUR_TABLE_SIZE - 1) / Math.log(40);

class StarWriter {
  readonly positions: Float64Array;
  readonly colors: Uint8Array;
  readonly sizes: Float32Array;
  count = 0;
  constructor(capacity: number) {
    this.positions = new Float64Array(capacity * 3);
    this.colors = new Uint8Array(capacity * 3);
    this.sizes = new Float32Array(capacity);
  }
  add(x: number, y: number, z: number, kelvin: number, luminosity: number): void {
    const i = this.count++;
    this.positions[3 * i] = x;
    this.positions[3 * i + 1] = y;
    this.positions[3 * i + 2] = z;
    const k = 3 * Math.round(Math.max(0, Math.min(COLOUR_TABLE_SIZE - 1, Math.log(kelvin / 1000) * COLOUR_TABLE_STEP)));
    this.colors[3 * i] = COLOUR_TABLE[k]!;
    this.colors[3 * i + 1] = COLOUR_TABLE[k + 1]!;
    this.colors[3 * i + 2] = COLOUR_TABLE[k + 2]!;
    this.sizes[i] = SUN_WORLD_SIZE_LY * Math.sqrt(luminosity);
  }
  addStar(random: Random, x: number, y: number, z: number, kind: 'young' | 'field' | 'old'): void {
    const kelvin = temperatureFor(random, kind);
    const giant = random() < (kind === 'old' ? 0.05 : 0.01);
    this.add(x, y, z, giant ? 3500 + 1500 * random() : kelvin, luminosityOf(kelvin, giant));
  }
}

function neighbourhood(out: StarWriter, random: Random): void {
  const core = 50;
  const edge = 2000;
  const coreShare = 1 / 3 / (1 / 3 + Math.log(edge / core)); // n ∝ 1 inside, ∝ r⁻³ outside
  for (let i = 0; i < STAR_FIELD_COUNTS.neighbourhood; i++) {
    const u = random();
    const r = u < coreShare ? core * Math.cbrt(u / coreShare) : core * Math.exp(((u - coreShare) / (1 - coreShare)) * Math.log(edge / core));
    const z = 2 * random() - 1;
    const phi = 2 * Math.PI * random();
    const s = Math.sqrt(1 - z * z);
    // Round out to the disc's scale height, flattened into the disc beyond it.
    const x = r * s * Math.cos(phi);
    const y = z * Math.min(r, DISC_SCALE_HEIGHT);
    const zz = r * s * Math.sin(phi);
    if (Math.hypot(x, y, zz) < 1) continue; // keep the home system's own space clear
    out.addStar(random, x, y, zz, 'field');
  }
}

function disc(out: StarWriter, random: Random): void {
  const [cx, cy, cz] = GALACTIC_CENTRE;
  for (let i = 0; i < STAR_FIELD_COUNTS.disc; i++) {
    let r = 0;
    do r = -DISC_SCALE_LENGTH * Math.log((1 - random()) * (1 - random()));
    while (r > DISC_RADIUS || r < 1500);
    const onArm = random() < 0.7;
    const arm = Math.floor(random() * 4);
    const armAngle = Math.log(r / 4000) / Math.tan(ARM_PITCH) + (arm * Math.PI) / 2;
    const phi = onArm ? armAngle + gaussian(random) * (0.18 + 900 / r) : 2 * Math.PI * random();
    const height = DISC_SCALE_HEIGHT * Math.atanh(Math.min(0.999999, 2 * random() - 1)) * (onArm ? 0.6 : 1);
    out.addStar(random, cx - r * Math.cos(phi), cy + height, cz + r * Math.sin(phi), onArm ? 'young' : 'field');
  }
}

function bulge(out: StarWriter, random: Random): void {
  const [cx, cy, cz] = GALACTIC_CENTRE;
  const barAngle = 0.45;
  for (let i = 0; i < STAR_FIELD_COUNTS.bulge; i++) {
    // Hernquist: M(<r) ∝ r² / (r + a)² → r = a √u / (1 − √u).
    const q = Math.sqrt(random() * 0.8); // out to 8.5 scale radii (24000 ly)
    const r = (BULGE_SCALE * q) / (1 - q);
    const z = 2 * random() - 1;
    const phi = 2 * Math.PI * random();
    const s = Math.sqrt(1 - z * z);
    const bx = r * s * Math.cos(phi) * 1.7;
    const bz = r * s * Math.sin(phi) * 0.8;
    const x = bx * Math.cos(barAngle) - bz * Math.sin(barAngle);
    const zz = bx * Math.sin(barAngle) + bz * Math.cos(barAngle);
    out.addStar(random, cx + x, cy + r * z * 0.55, cz + zz, 'old');
  }
}

function clusters(out: StarWriter, random: Random): void {
  const [cx, cy, cz] = GALACTIC_CENTRE;
  for (let c = 0; c < STAR_FIELD_COUNTS.clusters; c++) {
    const distance = 8000 + 50000 * random();
    const z = 2 * random() - 1;
    const phi = 2 * Math.PI * random();
    const s = Math.sqrt(1 - z * z);
    const centre = [cx + distance * s * Math.cos(phi), cy + distance * z * 0.7, cz + distance * s * Math.sin(phi)];
    const core = 15 + 30 * random();
    for (let i = 0; i < STAR_FIELD_COUNTS.clusterStars; i++) {
      const r = core * Math.abs(gaussian(random)) ** 1.5;
      const u = 2 * random() - 1;
      const p = 2 * Math.PI * random();
      const w = Math.sqrt(1 - u * u);
      out.addStar(random, centre[0]! + r * w * Math.cos(p), centre[1]! + r * u, centre[2]! + r * w * Math.sin(p), 'old');
    }
  }
}

/** A soft round star: a bright core in a gaussian glow (alpha in every channel; PointsMaterial reads green). */
function starGlowTexture(size = 64): THREE.DataTexture {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - size / 2, y + 0.5 - size / 2) / (size / 2);
      const a = Math.min(1, Math.exp(-r * r * 5.5) + 0.9 * Math.max(0, 1 - r * 2.8)) * Math.max(0, Math.min(1, (1 - r) * 5));
      data.fill(Math.round(255 * a), 4 * (y * size + x), 4 * (y * size + x) + 4);
    }
  }
  const texture = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  texture.magFilter = THREE.LinearFilter;
  texture.minFilter = THREE.LinearFilter;
  texture.needsUpdate = true;
  return texture;
}

/** The stars of the galaxy (everything but the home system), deterministic for a seed. */
export function generateGalaxyStars(seed = 1): StarWriter {
  const c = STAR_FIELD_COUNTS;
  const out = new StarWriter(c.neighbourhood + c.disc + c.bulge + c.clusters * c.clusterStars);
  const random = seededRandom(seed);
  neighbourhood(out, random);
  disc(out, random);
  bulge(out, random);
  clusters(out, random);
  return out;
}

/** Builds the star field: the galaxy cloud and the home system's own small cloud, both pickable. */
export function buildStarField(): SceneContent {
  const stars = generateGalaxyStars();
  const style = (): PointStyle => ({ worldSize: 1, sizes: undefined, fadeBelowFloor: true, additive: true, alphaMap: starGlowTexture() });
  const galaxy = buildPointCloud({ positions: stars.positions.subarray(0, 3 * stars.count), colors: stars.colors.subarray(0, 3 * stars.count), count: stars.count }, 'galaxy', {
    ...style(),
    sizes: stars.sizes.subarray(0, stars.count),
  });
  const home = new StarWriter(HOME_STARS.length);
  for (const star of HOME_STARS) home.add(star.position[0], star.position[1], star.position[2], star.temperature, star.luminosity);
  const system = buildPointCloud({ positions: home.positions, colors: home.colors, count: home.count }, 'home system', { ...style(), sizes: home.sizes });
  const root = new THREE.Group();
  root.name = 'star-field-sample';
  root.add(galaxy.object, system.object);
  const clouds: PointCloud[] = [galaxy, system];
  const box = galaxy.bounds.clone().union(system.bounds);
  const sphere = box.getBoundingSphere(new THREE.Sphere());
  const content = sceneContent(root, { center: sphere.center.toArray(), radius: sphere.radius }, 1e-6, nearestHomeStar);
  content.dispose = () => clouds.forEach((cloud) => cloud.dispose());
  content.pick = (ray, pixelAngle) => {
    let best: THREE.Vector3 | null = null;
    for (const cloud of clouds) {
      const hit = cloud.pick(ray, pixelAngle);
      if (hit && (!best || hit.distanceTo(ray.origin) < best.distanceTo(ray.origin))) best = hit;
    }
    return best;
  };
  return content;
}

/** Distance (ly) from `eye` to the nearest home star, so the near plane follows the camera in to a few AU. */
function nearestHomeStar(eye: THREE.Vector3): number {
  let best = Infinity;
  for (const star of HOME_STARS) best = Math.min(best, Math.hypot(eye.x - star.position[0], eye.y - star.position[1], eye.z - star.position[2]));
  return Math.max(best, 1e-9);
}
