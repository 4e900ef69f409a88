/**
 * The "deep-zoom" sample (paper Fig. 8, a stand-in for the Mandelbulb): a
 * self-similar "bubble" object. Level 0 is a unit sphere at the origin
 * covered in bumps; on its surface, at direction DEEP_ZOOM_DIRECTIONS[0],
 * sits level 1, a copy 1000× smaller, and so on down to level
 * DEEP_ZOOM_LEVELS − 1 (size 1e−15). Around each attachment point bumps of
 * sizes 0.3 … 0.003 (in the level's own units) give detail at every factor
 * between levels. Abstract units, Y up.
 *
 * Precision: every mesh's vertices are O(1); each level is a child Object3D
 * with scale 1/1000 and an O(1) position in its parent's frame, so the f64
 * object matrices carry the scale (three.js multiplies them on the CPU).
 */
import * as THREE from 'three';
import { sceneContent, type SceneContent } from './sceneContent';

/** Number of nested levels; level k has world size 1000^−k. */
export const DEEP_ZOOM_LEVELS = 6;
/** Size ratio between a level and the next. */
export const DEEP_ZOOM_LEVEL_SCALE = 1e-3;

/** Where (unit direction, level-local) level k+1 is attached on level k's sphere. */
export const DEEP_ZOOM_DIRECTIONS: readonly THREE.Vector3[] = [
  new THREE.Vector3(0.45, 0.55, 0.7),
  new THREE.Vector3(-0.3, 0.75, 0.6),
  new THREE.Vector3(0.6, 0.45, 0.66),
  new THREE.Vector3(-0.1, 0.5, 0.86),
  new THREE.Vector3(0.35, 0.8, 0.48),
  new THREE.Vector3(0, 1, 0),
].map((d) => d.normalize());

/** Attachment direction of level k (0 ≤ k < DEEP_ZOOM_LEVELS). */
export function deepZoomDirection(level: number): THREE.Vector3 {
  const d = DEEP_ZOOM_DIRECTIONS[level];
  if (!d) throw new Error(`deep-zoom: no level ${level} (levels 0–${DEEP_ZOOM_LEVELS - 1})`);
  return d;
}

/** Bump sizes (level-local units) ringed around the attachment point, largest first. */
const RING_SIZES = [0.3, 0.1, 0.03, 0.01, 0.003] as const;
const RING_COUNT = 7;
const SCATTER_COUNT = 60;
const SCATTER_SIZE = 0.12;

/** Any unit vector perpendicular to `d`. */
function perpendicular(d: THREE.Vector3): THREE.Vector3 {
  const helper = Math.abs(d.y) < 0.9 ? new THREE.Vector3(0, 1, 0) : new THREE.Vector3(1, 0, 0);
  return new THREE.Vector3().crossVectors(d, helper).normalize();
}

/** Instance matrices (level-local) of the bumps of one level. */
function bumpMatrices(direction: THREE.Vector3): THREE.Matrix4[] {
  const matrices: THREE.Matrix4[] = [];
  const place = (dir: THREE.Vector3, size: number) => {
    const centre = dir.clone().normalize().multiplyScalar(1 - 0.25 * size);
    matrices.push(new THREE.Matrix4().compose(centre, new THREE.Quaternion(), new THREE.Vector3(size, size, size)));
  };
  const u = perpendicular(direction);
  const v = new THREE.Vector3().crossVectors(direction, u);
  RING_SIZES.forEach((size, ring) => {
    const angle = 2.6 * size;
    for (let i = 0; i < RING_COUNT; i++) {
      const phi = (i / RING_COUNT) * Math.PI * 2 + ring * 0.9;
      const tangent = u.clone().multiplyScalar(Math.cos(phi)).addScaledVector(v, Math.sin(phi));
      place(direction.clone().multiplyScalar(Math.cos(angle)).addScaledVector(tangent, Math.sin(angle)), size);
    }
  });
  const golden = Math.PI * (3 - Math.sqrt(5));
  for (let i = 0; i < SCATTER_COUNT; i++) {
    const y = 1 - (2 * (i + 0.5)) / SCATTER_COUNT;
    const r = Math.sqrt(1 - y * y);
    const dir = new THREE.Vector3(Math.cos(golden * i) * r, y, Math.sin(golden * i) * r);
    if (dir.angleTo(direction) > 0.9) place(dir, SCATTER_SIZE * (0.6 + 0.4 * Math.abs(Math.sin(i * 1.7))));
  }
  return matrices;
}

function levelNode(level: number, sphere: THREE.BufferGeometry): THREE.Group {
  const node = new THREE.Group();
  node.name = `deep-zoom-level-${level}`;
  const hue = (0.58 + level * 0.13) % 1;
  const body = new THREE.MeshStandardMaterial({ color: new THREE.Color().setHSL(hue, 0.45, 0.5), roughness: 0.45 });
  const bump = new THREE.MeshStandardMaterial({ color: new THREE.Color().setHSL(hue, 0.35, 0.72), roughness: 0.35 });
  node.add(new THREE.Mesh(sphere, body));
  const matrices = bumpMatrices(deepZoomDirection(level));
  const bumps = new THREE.InstancedMesh(sphere, bump, matrices.length);
  matrices.forEach((m, i) => bumps.setMatrixAt(i, m));
  bumps.computeBoundingSphere();
  node.add(bumps);
  return node;
}

/** World position of level k's centre and its world radius, composed in f64. */
export function deepZoomLevelFrame(level: number): { center: THREE.Vector3; radius: number } {
  const center = new THREE.Vector3();
  let radius = 1;
  for (let k = 0; k < level; k++) {
    center.addScaledVector(deepZoomDirection(k), radius);
    radius *= DEEP_ZOOM_LEVEL_SCALE;
  }
  return { center, radius };
}

/** Builds the nested levels and a calm key/fill/hemisphere light rig (directional only: scale-free). */
export function buildDeepZoom(): SceneContent {
  const root = new THREE.Group();
  root.name = 'deep-zoom';
  const sphere = new THREE.SphereGeometry(1, 64, 48);
  let parent: THREE.Object3D = root;
  for (let level = 0; level < DEEP_ZOOM_LEVELS; level++) {
    const node = levelNode(level, sphere);
    if (level > 0) {
      node.position.copy(deepZoomDirection(level - 1));
      node.scale.setScalar(DEEP_ZOOM_LEVEL_SCALE);
    }
    parent.add(node);
    parent = node;
  }
  const key = new THREE.DirectionalLight(0xfff4e6, 2.2);
  key.position.set(2, 3, 4);
  const fill = new THREE.DirectionalLight(0xd6e4ff, 0.7);
  fill.position.set(-3, -1, 2);
  root.add(new THREE.HemisphereLight(0xeef3ff, 0x3a3440, 0.8), key, fill);
  const smallest = deepZoomLevelFrame(DEEP_ZOOM_LEVELS - 1).radius;
  return sceneContent(root, { center: [0, 0, 0], radius: 1.35 }, smallest);
}
