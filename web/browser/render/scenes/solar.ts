/**
 * The "solar" sample (paper Fig. 9, a stand-in for Gaia Sky): metres, Y up.
 * A Sun-like star (radius 6.96e8 m) at the origin, an Earth-like planet
 * (radius 6.371e6 m) at 1.496e11 m, and a second star 1.2e17 m (≈ 3.9 pc)
 * away. Each body carries a glow sprite with a screen-space size floor
 * (solarGlow.ts), so it stays a clear, coloured dot of several pixels from any
 * distance and hands over to its real disc up close; a camera-following star
 * field gives orientation. Each mesh has O(1) vertices; object scale carries metres.
 */
import * as THREE from 'three';
import { fractalNoise3, mix, paintedTexture, seededRandom, spherePoint, type Rgb } from './procedural';
import { sceneContent, type SceneContent } from './sceneContent';
import { floorGlowSprite, type FloorGlowStyle } from './solarGlow';

/** Body positions (metres) and radii (metres). */
export const SOLAR_BODIES = {
  sun: { position: new THREE.Vector3(0, 0, 0), radius: 6.96e8 },
  planet: { position: new THREE.Vector3(1.496e11 * Math.cos(0.4), 0, -1.496e11 * Math.sin(0.4)), radius: 6.371e6 },
  secondStar: { position: new THREE.Vector3(-0.62, 0.26, 0.74).normalize().multiplyScalar(1.2e17), radius: 9.0e8 },
} as const;

/**
 * Screen-space floors (CSS px, sRGB colours): stars a 9 px core in a 26 px
 * halo, the planet a 7 px core in an 18 px halo, all well above the 1.6 px
 * background stars. Sun warm white on yellow, second star bluish white
 * (its documented colour 0xbcd4ff as the halo), planet light blue on blue.
 */
export const SOLAR_GLOW_FLOORS = {
  sun: { core: [1, 0.94, 0.78], halo: [1, 0.77, 0.36], diameterPx: 26, corePx: 9 },
  secondStar: { core: [0.88, 0.92, 1], halo: [0.62, 0.75, 1], diameterPx: 26, corePx: 9 },
  planet: { core: [0.6, 0.78, 1], halo: [0.3, 0.52, 1], diameterPx: 18, corePx: 7 },
} as const satisfies Record<keyof typeof SOLAR_BODIES, FloorGlowStyle>;

/**
 * Surface palettes of the star discs (dark to bright granulation, sRGB, shown
 * untone-mapped so a small disc matches its floor glow's core colour).
 */
const SUN_SURFACE: [Rgb, Rgb] = [[1, 0.8, 0.48], [1, 0.96, 0.84]];
const BLUE_STAR_SURFACE: [Rgb, Rgb] = [[0.66, 0.77, 1], [0.9, 0.94, 1]];

/** The corona's radial glow (white; the sprite colour tints it). Alpha in the alpha channel. */
function coronaTexture(): THREE.DataTexture {
  const size = 64;
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - size / 2, y + 0.5 - size / 2) / (size / 2);
      const a = Math.max(0, 1 - r) ** 2.2 + 0.6 * Math.max(0, 1 - r * 4);
      const i = 4 * (y * size + x);
      data.set([255, 255, 255, Math.round(255 * Math.min(1, a))], i);
    }
  }
  const texture = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  texture.magFilter = THREE.LinearFilter;
  texture.minFilter = THREE.LinearFilter;
  texture.needsUpdate = true;
  return texture;
}

/** An additive, world-sized glow sprite `size` scene units across. */
function corona(texture: THREE.Texture, color: THREE.ColorRepresentation, size: number): THREE.Sprite {
  const material = new THREE.SpriteMaterial({ map: texture, color, depthWrite: false, blending: THREE.AdditiveBlending, transparent: true });
  const sprite = new THREE.Sprite(material);
  sprite.scale.setScalar(size);
  sprite.frustumCulled = false;
  return sprite;
}

/** A star: emissive disc painted with `surface`, a corona of `coronaColor` (7 radii), and its floor glow. */
function star(name: string, radius: number, surface: [Rgb, Rgb], coronaColor: number, floor: FloorGlowStyle, coronaMap: THREE.Texture): THREE.Group {
  const group = new THREE.Group();
  group.name = name;
  const map = paintedTexture(256, (u, v) => {
    const [x, y, z] = spherePoint(u, v);
    const n = fractalNoise3(x * 5 + 3, y * 5 + 3, z * 5 + 3, 5, name.length);
    return mix(surface[0], surface[1], n);
  });
  const body = new THREE.Mesh(new THREE.SphereGeometry(1, 64, 32), new THREE.MeshBasicMaterial({ map, toneMapped: false }));
  body.scale.setScalar(radius);
  group.add(body, corona(coronaMap, coronaColor, radius * 7), floorGlowSprite(floor, radius));
  return group;
}

function planet(): THREE.Group {
  const group = new THREE.Group();
  group.name = 'planet';
  const map = paintedTexture(1024, (u, v) => {
    const [x, y, z] = spherePoint(u, v);
    const land = fractalNoise3(x * 2.2 + 9, y * 2.2 + 9, z * 2.2 + 9, 6, 77);
    const cloud = fractalNoise3(x * 3.5 + 20, y * 7 + 20, z * 3.5 + 20, 4, 13);
    const ground = land > 0.55 ? mix([0.25, 0.45, 0.2], [0.6, 0.5, 0.33], (land - 0.55) * 4) : mix([0.04, 0.12, 0.35], [0.08, 0.3, 0.55], land * 1.6);
    const ice = Math.min(1, Math.max(0, (Math.abs(y) - 0.82) * 10 + (land - 0.5) * 2));
    return mix(mix(ground, [0.93, 0.95, 0.97], ice), [1, 1, 1], Math.max(0, cloud - 0.56) * 2.2);
  });
  const body = new THREE.Mesh(new THREE.SphereGeometry(1, 96, 48), new THREE.MeshStandardMaterial({ map, roughness: 0.8 }));
  body.scale.setScalar(SOLAR_BODIES.planet.radius);
  body.rotation.z = 0.41;
  group.add(body, floorGlowSprite(SOLAR_GLOW_FLOORS.planet, SOLAR_BODIES.planet.radius));
  group.position.copy(SOLAR_BODIES.planet.position);
  return group;
}

/** Background stars on a unit sphere; re-centred on the camera every frame and scaled to half its far plane. */
function starField(): THREE.Points {
  const random = seededRandom(9);
  const count = 2500;
  const positions = new Float32Array(count * 3);
  const colors = new Float32Array(count * 3);
  for (let i = 0; i < count; i++) {
    const z = 2 * random() - 1;
    const phi = random() * Math.PI * 2;
    const r = Math.sqrt(1 - z * z);
    positions.set([r * Math.cos(phi), z, r * Math.sin(phi)], 3 * i);
    const b = 0.25 + 0.75 * random() ** 3;
    colors.set([b, b * (0.9 + 0.1 * random()), b * (0.85 + 0.2 * random())], 3 * i);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  const points = new THREE.Points(geometry, new THREE.PointsMaterial({ size: 1.6, sizeAttenuation: false, vertexColors: true, depthWrite: false }));
  points.name = 'star-field';
  points.frustumCulled = false;
  points.renderOrder = -1;
  points.onBeforeRender = (_renderer, _scene, camera) => {
    camera.getWorldPosition(points.position);
    const far = (camera as THREE.PerspectiveCamera).far ?? 1;
    points.scale.setScalar(far * 0.5);
    points.updateMatrixWorld();
  };
  return points;
}

/** Builds the two stars, the planet, the star field and the starlight. */
export function buildSolar(): SceneContent {
  const root = new THREE.Group();
  root.name = 'solar';
  const coronaMap = coronaTexture();
  const sun = star('sun', SOLAR_BODIES.sun.radius, SUN_SURFACE, 0xffe2b0, SOLAR_GLOW_FLOORS.sun, coronaMap);
  const second = star('second-star', SOLAR_BODIES.secondStar.radius, BLUE_STAR_SURFACE, 0xbcd4ff, SOLAR_GLOW_FLOORS.secondStar, coronaMap);
  second.position.copy(SOLAR_BODIES.secondStar.position);
  const light = new THREE.PointLight(0xfff3e0, 3.2, 0, 0);
  root.add(starField(), sun, second, planet(), light, new THREE.AmbientLight(0x404a60, 0.25));
  const far = SOLAR_BODIES.secondStar.position;
  const center = far.clone().multiplyScalar(0.5);
  const bounds = { center: center.toArray() as [number, number, number], radius: far.length() * 0.5 + SOLAR_BODIES.secondStar.radius * 10 };
  return sceneContent(root, bounds, 1e4, nearestBodySurface);
}

/** Distance (metres) from `eye` to the nearest body's surface, at least 1 m. */
export function nearestBodySurface(eye: THREE.Vector3): number {
  let best = Infinity;
  for (const body of Object.values(SOLAR_BODIES)) best = Math.min(best, eye.distanceTo(body.position) - body.radius);
  return Math.max(1, best);
}
