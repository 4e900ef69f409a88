/**
 * The "fig4-gap" sample (paper Fig. 4): a plain floor with four coloured
 * pillars at the compass points so that large camera rotations stay
 * readable, and a sphere in the north-east. Abstract units, Y up, floor at y = 0.
 * Its default keyframes (public/scenes/fig4-gap.json) make the OptFlowCam
 * Catmull-Rom spline jump ("gap"), which Fix gaps repairs.
 */
import * as THREE from 'three';
import { enableShadows, studioLights } from './lighting';
import { mix, paintedTexture } from './procedural';
import { sceneContent, type SceneContent } from './sceneContent';

/** Pillar colours and positions (base centre), units. North is −Z. */
export const FIG4_PILLARS = [
  { name: 'north', color: 0xc8553d, position: [0, 0, -6] },
  { name: 'east', color: 0x2f7fb6, position: [6, 0, 0] },
  { name: 'south', color: 0xe2b33c, position: [0, 0, 6] },
  { name: 'west', color: 0x4c9a5b, position: [-6, 0, 0] },
] as const;

/** Builds the floor, four pillars, the sphere and the lights. */
export function buildFig4Gap(): SceneContent {
  const root = new THREE.Group();
  root.name = 'fig4-gap';
  const grid = paintedTexture(256, (u, v) => {
    const line = Math.min(Math.abs(u * 8 - Math.round(u * 8)), Math.abs(v * 8 - Math.round(v * 8))) < 0.02;
    return line ? [0.55, 0.56, 0.58] : mix([0.8, 0.8, 0.8], [0.76, 0.77, 0.79], (Math.floor(u * 8) + Math.floor(v * 8)) % 2);
  });
  grid.repeat.set(3, 3);
  const floor = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshStandardMaterial({ map: grid, roughness: 0.8 }));
  floor.scale.set(24, 0.2, 24);
  floor.position.y = -0.1;
  floor.receiveShadow = true;
  floor.name = 'floor';
  const objects = new THREE.Group();
  const pillar = new THREE.CylinderGeometry(0.6, 0.7, 3, 40);
  const cap = new THREE.SphereGeometry(0.6, 32, 16, 0, Math.PI * 2, 0, Math.PI / 2);
  for (const p of FIG4_PILLARS) {
    const material = new THREE.MeshStandardMaterial({ color: p.color, roughness: 0.5 });
    const body = new THREE.Mesh(pillar, material);
    body.position.set(p.position[0], 1.5, p.position[2]);
    const top = new THREE.Mesh(cap, material);
    top.position.set(p.position[0], 3, p.position[2]);
    body.name = `pillar-${p.name}`;
    objects.add(body, top);
  }
  const ball = new THREE.Mesh(new THREE.SphereGeometry(1, 48, 32), new THREE.MeshStandardMaterial({ color: 0xdedbd2, roughness: 0.3, metalness: 0.1 }));
  ball.scale.setScalar(0.8);
  ball.position.set(4.5, 0.8, -4.5);
  ball.name = 'north-east-sphere';
  objects.add(ball);
  enableShadows(objects);
  root.add(floor, objects, studioLights({ keyOffset: new THREE.Vector3(7, 14, 5), target: new THREE.Vector3(0, 0, 0), shadowExtent: 12 }));
  return sceneContent(root, { center: [0, 1, 0], radius: 17 }, 0.05);
}
