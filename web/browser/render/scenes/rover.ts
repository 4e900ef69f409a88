/**
 * The "rover" sample (paper Fig. 6): a rover (roverVehicle.ts) on a patch
 * of reddish terrain with scattered rocks. Metres, Y up, the rover at the
 * origin facing +Z. ROVER_ROCK is the large rock the default path passes.
 */
import * as THREE from 'three';
import { studioLights, enableShadows } from './lighting';
import { fractalNoise, seededRandom } from './procedural';
import { buildRoverVehicle } from './roverVehicle';
import { sceneContent, type SceneContent } from './sceneContent';

const TERRAIN_SIZE = 60;
const TERRAIN_SEGMENTS = 180;

/** Centre and radius (metres) of the large rock near the rover. */
export const ROVER_ROCK = { center: new THREE.Vector3(-3.6, 0.3, 3.4), radius: 0.9 } as const;

/** Terrain height (metres) at (x, z); flat under the rover, rolling dunes away from it. */
export function terrainHeight(x: number, z: number): number {
  const r = Math.hypot(x, z);
  const flatten = Math.min(1, Math.max(0, (r - 3) / 6));
  const dunes = 1.6 * (fractalNoise(x * 0.05 + 10, z * 0.05 + 10, 5, 3) - 0.5);
  const ripples = 0.05 * Math.sin(x * 1.3 + fractalNoise(x * 0.2, z * 0.2, 2, 9) * 6);
  return flatten * (dunes + ripples);
}

function terrain(): THREE.Mesh {
  const geometry = new THREE.PlaneGeometry(TERRAIN_SIZE, TERRAIN_SIZE, TERRAIN_SEGMENTS, TERRAIN_SEGMENTS);
  geometry.rotateX(-Math.PI / 2);
  const position = geometry.getAttribute('position') as THREE.BufferAttribute;
  const colors = new Float32Array(position.count * 3);
  const base = new THREE.Color(0xb8693f);
  const light = new THREE.Color(0xd9a070);
  const c = new THREE.Color();
  for (let i = 0; i < position.count; i++) {
    const x = position.getX(i);
    const z = position.getZ(i);
    position.setY(i, terrainHeight(x, z));
    c.copy(base).lerp(light, fractalNoise(x * 0.4, z * 0.4, 4, 21));
    c.toArray(colors, 3 * i);
  }
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  geometry.computeVertexNormals();
  const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ vertexColors: true, roughness: 0.95 }));
  mesh.name = 'terrain';
  mesh.receiveShadow = true;
  return mesh;
}

function rockGeometry(seed: number): THREE.BufferGeometry {
  const geometry = new THREE.IcosahedronGeometry(1, 2);
  const position = geometry.getAttribute('position') as THREE.BufferAttribute;
  const v = new THREE.Vector3();
  for (let i = 0; i < position.count; i++) {
    v.fromBufferAttribute(position, i);
    const bump = 0.75 + 0.5 * fractalNoise(v.x * 1.7 + seed, v.z * 1.7 + v.y * 1.3, 3, seed);
    v.multiplyScalar(bump);
    v.y *= 0.7;
    position.setXYZ(i, v.x, v.y, v.z);
  }
  geometry.computeVertexNormals();
  return geometry;
}

function rocks(): THREE.Group {
  const group = new THREE.Group();
  group.name = 'rocks';
  const material = new THREE.MeshStandardMaterial({ color: 0x7b4a33, roughness: 0.9, flatShading: true });
  const shapes = [0, 1, 2, 3, 4].map((s) => rockGeometry(s * 17 + 3));
  const random = seededRandom(2024);
  const big = new THREE.Mesh(shapes[0], material);
  big.position.copy(ROVER_ROCK.center);
  big.scale.setScalar(ROVER_ROCK.radius);
  group.add(big);
  for (let i = 0; i < 70; i++) {
    const angle = random() * Math.PI * 2;
    const r = 3.2 + random() ** 0.7 * 24;
    const x = Math.cos(angle) * r;
    const z = Math.sin(angle) * r;
    const size = 0.08 + random() ** 3 * 0.7;
    const rock = new THREE.Mesh(shapes[i % shapes.length], material);
    rock.position.set(x, terrainHeight(x, z) + size * 0.2, z);
    rock.scale.set(size * (0.8 + random() * 0.4), size, size * (0.8 + random() * 0.4));
    rock.rotation.y = random() * Math.PI * 2;
    group.add(rock);
  }
  return group;
}

/** Builds rover, terrain, rocks, a pale-orange sky light and a low sun. */
export function buildRover(): SceneContent {
  const root = new THREE.Group();
  root.name = 'rover-scene';
  const rover = buildRoverVehicle();
  const rockField = rocks();
  enableShadows(rover);
  enableShadows(rockField);
  root.add(terrain(), rockField, rover);
  root.add(studioLights({ keyOffset: new THREE.Vector3(-8, 10, 6), target: new THREE.Vector3(0, 0, 0), shadowExtent: 7, sky: 0xf3d6b8, ground: 0x6b3a22 }));
  return sceneContent(root, { center: [0, 0, 0], radius: (TERRAIN_SIZE / 2) * Math.SQRT2 }, 0.008);
}
