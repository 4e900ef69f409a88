/**
 * The "tabletop" sample (paper Fig. 5): a teapot, a monkey-like head and a
 * bunny-like figure on a round table top. Units: abstract scene units, the
 * teapot is about 3 units wide. Y up, the table top is the plane y = 0.
 */
import * as THREE from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import { enableShadows, studioLights } from './lighting';
import { fractalNoise, mix, paintedTexture } from './procedural';
import { sceneContent, type SceneContent } from './sceneContent';

/** Where each object stands on the table (its base centre), scene units. */
export const TABLETOP_LAYOUT = {
  teapot: new THREE.Vector3(0, 0, 0),
  head: new THREE.Vector3(-4, 0, 0.8),
  bunny: new THREE.Vector3(4, 0, 0.6),
} as const;

const TABLE_RADIUS = 9;

function tableTop(): THREE.Mesh {
  const grain = paintedTexture(512, (u, v) => {
    const n = fractalNoise(u * 10, v * 36, 4, 11);
    return mix([0.58, 0.44, 0.32], [0.66, 0.51, 0.37], n);
  });
  const material = new THREE.MeshStandardMaterial({ map: grain, roughness: 0.62, metalness: 0 });
  const top = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 1, 96), material);
  top.scale.set(TABLE_RADIUS, 0.25, TABLE_RADIUS);
  top.position.y = -0.125;
  top.name = 'table';
  return top;
}

function teapot(): THREE.Mesh {
  const geometry = new TeapotGeometry(0.85, 16);
  geometry.computeBoundingBox();
  const box = geometry.boundingBox as THREE.Box3;
  geometry.translate(0, -box.min.y, 0);
  const material = new THREE.MeshPhysicalMaterial({ color: 0x2f6f9f, roughness: 0.25, clearcoat: 0.8, clearcoatRoughness: 0.15 });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.position.copy(TABLETOP_LAYOUT.teapot);
  mesh.rotation.y = -0.5;
  mesh.name = 'teapot';
  return mesh;
}

function part(
  geometry: THREE.BufferGeometry,
  material: THREE.Material,
  position: [number, number, number],
  scale: [number, number, number] = [1, 1, 1],
): THREE.Mesh {
  const mesh = new THREE.Mesh(geometry, material);
  mesh.position.set(...position);
  mesh.scale.set(...scale);
  return mesh;
}

/** A Suzanne-like monkey head on a short plinth, built from spheres. About 2.2 units tall. */
function head(): THREE.Group {
  const sphere = new THREE.SphereGeometry(1, 48, 32);
  const fur = new THREE.MeshStandardMaterial({ color: 0xb07a45, roughness: 0.55 });
  const face = new THREE.MeshStandardMaterial({ color: 0xe3c29b, roughness: 0.6 });
  const dark = new THREE.MeshStandardMaterial({ color: 0x1c1712, roughness: 0.2 });
  const stone = new THREE.MeshStandardMaterial({ color: 0x8c8c88, roughness: 0.8 });
  const group = new THREE.Group();
  group.name = 'head';
  group.add(part(new THREE.CylinderGeometry(1, 1.1, 1, 48), stone, [0, 0.2, 0], [0.7, 0.4, 0.7]));
  const skull = new THREE.Group();
  skull.position.y = 1.45;
  skull.add(
    part(sphere, fur, [0, 0, 0], [0.95, 0.88, 0.85]),
    part(sphere, face, [0, -0.05, 0.42], [0.72, 0.62, 0.5]),
    part(sphere, face, [0, -0.32, 0.62], [0.5, 0.3, 0.32]),
    part(sphere, fur, [-0.95, 0.12, -0.05], [0.32, 0.38, 0.14]),
    part(sphere, fur, [0.95, 0.12, -0.05], [0.32, 0.38, 0.14]),
    part(sphere, face, [-0.99, 0.12, 0.0], [0.22, 0.27, 0.1]),
    part(sphere, face, [0.99, 0.12, 0.0], [0.22, 0.27, 0.1]),
    part(sphere, dark, [-0.27, 0.12, 0.83], [0.12, 0.14, 0.08]),
    part(sphere, dark, [0.27, 0.12, 0.83], [0.12, 0.14, 0.08]),
    part(sphere, fur, [0, 0.33, 0.55], [0.55, 0.09, 0.2]),
    part(sphere, dark, [0, -0.42, 0.85], [0.18, 0.035, 0.05]),
  );
  skull.rotation.y = 0.45;
  group.add(skull);
  group.position.copy(TABLETOP_LAYOUT.head);
  return group;
}

/** A sitting bunny-like figure built from spheres and capsules. About 2.3 units tall. */
function bunny(): THREE.Group {
  const sphere = new THREE.SphereGeometry(1, 48, 32);
  const clay = new THREE.MeshStandardMaterial({ color: 0xe9e4da, roughness: 0.7 });
  const pink = new THREE.MeshStandardMaterial({ color: 0xe6a9a9, roughness: 0.7 });
  const dark = new THREE.MeshStandardMaterial({ color: 0x1c1712, roughness: 0.2 });
  const ear = new THREE.CapsuleGeometry(1, 3, 8, 24);
  const group = new THREE.Group();
  group.name = 'bunny';
  group.add(
    part(sphere, clay, [0, 0.72, 0], [0.8, 0.75, 0.95]),
    part(sphere, clay, [0, 1.05, 0.35], [0.58, 0.6, 0.6]),
    part(sphere, clay, [0, 1.62, 0.68], [0.44, 0.4, 0.46]),
    part(sphere, clay, [-0.42, 0.2, 0.55], [0.22, 0.16, 0.38]),
    part(sphere, clay, [0.42, 0.2, 0.55], [0.22, 0.16, 0.38]),
    part(sphere, clay, [0, 0.5, -0.95], [0.2, 0.2, 0.2]),
    part(sphere, dark, [-0.2, 1.72, 1.04], [0.06, 0.07, 0.05]),
    part(sphere, dark, [0.2, 1.72, 1.04], [0.06, 0.07, 0.05]),
    part(sphere, pink, [0, 1.56, 1.12], [0.07, 0.05, 0.05]),
  );
  for (const side of [-1, 1]) {
    const earGroup = new THREE.Group();
    earGroup.position.set(0.17 * side, 1.95, 0.55);
    earGroup.rotation.set(-0.35, 0, -0.22 * side);
    earGroup.add(part(ear, clay, [0, 0.5, 0], [0.11, 0.2, 0.06]));
    earGroup.add(part(ear, pink, [0, 0.5, 0.035], [0.07, 0.17, 0.04]));
    group.add(earGroup);
  }
  group.rotation.y = -0.6;
  group.position.copy(TABLETOP_LAYOUT.bunny);
  return group;
}

/** Builds the tabletop scene with its lights. */
export function buildTabletop(): SceneContent {
  const root = new THREE.Group();
  root.name = 'tabletop';
  const objects = new THREE.Group();
  objects.add(teapot(), head(), bunny());
  enableShadows(objects);
  const table = tableTop();
  table.receiveShadow = true;
  root.add(table, objects);
  root.add(studioLights({ keyOffset: new THREE.Vector3(6, 12, 8), target: new THREE.Vector3(0, 0, 0), shadowExtent: 9 }));
  return sceneContent(root, { center: [0, 0.8, 0], radius: TABLE_RADIUS + 0.5 }, 0.02);
}
