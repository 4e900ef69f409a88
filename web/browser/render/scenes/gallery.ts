/**
 * The "gallery" sample (paper Fig. 7): an enclosed room, metres, Y up, floor
 * at y = 0. The room spans x ∈ [−8, 8] (west to east), z ∈ [−5, 5] (north to
 * south; north is −Z), height 4.5. Three paintings hang on each of the west,
 * north and east walls (GALLERY_HANGING).
 */
import * as THREE from 'three';
import { GALLERY_PAINTINGS, type Painting } from './galleryPaintings';
import { fractalNoise, mix, paintedTexture } from './procedural';
import { sceneContent, type SceneContent } from './sceneContent';

const HALF_X = 8;
const HALF_Z = 5;
const HEIGHT = 4.5;
const WALL = 0.2;

export type Wall = 'west' | 'north' | 'east';

/** One hung painting: its wall, centre on the wall surface (metres) and canvas size (metres). */
export interface Hanging { wall: Wall; center: [number, number, number]; width: number; height: number }

/** Where the paintings hang; index i shows GALLERY_PAINTINGS[i]. */
export const GALLERY_HANGING: readonly Hanging[] = [
  { wall: 'west', center: [-HALF_X, 2, 2.9], width: 1.6, height: 1.2 },
  { wall: 'west', center: [-HALF_X, 2.1, 0], width: 2.2, height: 1.5 },
  { wall: 'west', center: [-HALF_X, 2, -2.9], width: 1.3, height: 1.3 },
  { wall: 'north', center: [-4.8, 2, -HALF_Z], width: 1.6, height: 2.0 },
  { wall: 'north', center: [0, 2.1, -HALF_Z], width: 2.6, height: 1.7 },
  { wall: 'north', center: [4.8, 2, -HALF_Z], width: 1.6, height: 1.6 },
  { wall: 'east', center: [HALF_X, 2.1, -2.9], width: 1.8, height: 1.3 },
  { wall: 'east', center: [HALF_X, 2, 0], width: 1.5, height: 1.9 },
  { wall: 'east', center: [HALF_X, 2, 2.9], width: 1.4, height: 1.4 },
];

/** Yaw that turns a +Z-facing canvas to face into the room from `wall`. */
const WALL_YAW: Record<Wall, number> = { west: Math.PI / 2, north: 0, east: -Math.PI / 2 };

function box(material: THREE.Material, size: [number, number, number], position: [number, number, number]): THREE.Mesh {
  const mesh = new THREE.Mesh(new THREE.BoxGeometry(...size), material);
  mesh.position.set(...position);
  return mesh;
}

function room(): THREE.Group {
  const group = new THREE.Group();
  group.name = 'room';
  const planks = paintedTexture(512, (u, v) => {
    const plank = Math.floor(u * 8);
    const edge = Math.abs(u * 8 - plank - 0.5) > 0.48 ? 0.6 : 1;
    const n = fractalNoise(u * 8 * 1.5 + plank * 13, v * 40, 4, 5 + plank);
    return mix([0.42, 0.3, 0.2], [0.6, 0.45, 0.31], n).map((c) => c * edge) as [number, number, number];
  });
  planks.repeat.set(4, 3);
  const floor = new THREE.MeshStandardMaterial({ map: planks, roughness: 0.55 });
  const plaster = new THREE.MeshStandardMaterial({ color: 0xeeeae2, roughness: 0.9 });
  const ceiling = new THREE.MeshStandardMaterial({ color: 0xf6f4f0, roughness: 0.95 });
  const skirting = new THREE.MeshStandardMaterial({ color: 0x3a3430, roughness: 0.6 });
  const w = 2 * HALF_X;
  const d = 2 * HALF_Z;
  group.add(
    box(floor, [w, WALL, d], [0, -WALL / 2, 0]),
    box(ceiling, [w, WALL, d], [0, HEIGHT + WALL / 2, 0]),
    box(plaster, [WALL, HEIGHT, d], [-HALF_X - WALL / 2, HEIGHT / 2, 0]),
    box(plaster, [WALL, HEIGHT, d], [HALF_X + WALL / 2, HEIGHT / 2, 0]),
    box(plaster, [w, HEIGHT, WALL], [0, HEIGHT / 2, -HALF_Z - WALL / 2]),
    box(plaster, [w, HEIGHT, WALL], [0, HEIGHT / 2, HALF_Z + WALL / 2]),
    box(skirting, [0.04, 0.14, d], [-HALF_X + 0.02, 0.07, 0]),
    box(skirting, [0.04, 0.14, d], [HALF_X - 0.02, 0.07, 0]),
    box(skirting, [w, 0.14, 0.04], [0, 0.07, -HALF_Z + 0.02]),
    box(skirting, [w, 0.14, 0.04], [0, 0.07, HALF_Z - 0.02]),
  );
  const bench = new THREE.MeshStandardMaterial({ color: 0x2b2b2e, roughness: 0.4 });
  const seat = new THREE.MeshStandardMaterial({ color: 0x8a6a4a, roughness: 0.6 });
  group.add(box(seat, [2.4, 0.08, 0.6], [0, 0.46, 0.8]), box(bench, [0.08, 0.42, 0.5], [-1.05, 0.21, 0.8]), box(bench, [0.08, 0.42, 0.5], [1.05, 0.21, 0.8]));
  return group;
}

function framedPainting(hanging: Hanging, painting: Painting, index: number): THREE.Group {
  const group = new THREE.Group();
  group.name = `painting-${hanging.wall}-${index % 3 + 1}`;
  const canvas = new THREE.MeshStandardMaterial({ map: paintedTexture(512, painting), roughness: 0.85 });
  const frame = new THREE.MeshStandardMaterial({ color: 0x2a1f18, roughness: 0.45, metalness: 0.1 });
  const border = 0.08;
  const depth = 0.06;
  const { width, height } = hanging;
  const picture = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), canvas);
  picture.scale.set(width, height, 1);
  picture.position.z = depth * 0.6;
  group.add(picture);
  group.add(
    box(frame, [width + 2 * border, border, depth], [0, (height + border) / 2, depth / 2]),
    box(frame, [width + 2 * border, border, depth], [0, -(height + border) / 2, depth / 2]),
    box(frame, [border, height, depth], [(width + border) / 2, 0, depth / 2]),
    box(frame, [border, height, depth], [-(width + border) / 2, 0, depth / 2]),
  );
  group.position.set(...hanging.center);
  group.rotation.y = WALL_YAW[hanging.wall];
  return group;
}

function lights(): THREE.Group {
  const group = new THREE.Group();
  group.name = 'lights';
  group.add(new THREE.HemisphereLight(0xfffaf0, 0x6b5a48, 1.4));
  for (const x of [-4.5, 0, 4.5]) {
    const lamp = new THREE.PointLight(0xfff0dd, 9, 0, 1.2);
    lamp.position.set(x, HEIGHT - 0.4, -0.5);
    group.add(lamp);
  }
  return group;
}

/** Builds the gallery room, its nine framed paintings and its lights. */
export function buildGallery(): SceneContent {
  const root = new THREE.Group();
  root.name = 'gallery';
  root.add(room(), lights());
  GALLERY_HANGING.forEach((hanging, i) => {
    const painting = GALLERY_PAINTINGS[i % GALLERY_PAINTINGS.length];
    if (painting) root.add(framedPainting(hanging, painting, i));
  });
  const radius = Math.hypot(HALF_X + WALL, HALF_Z + WALL, HEIGHT / 2 + WALL);
  return sceneContent(root, { center: [0, HEIGHT / 2, 0], radius }, 0.01);
}
