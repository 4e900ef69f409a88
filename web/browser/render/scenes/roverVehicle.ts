/**
 * A Perseverance-like rover built from primitives, metres, Y up, front = +Z,
 * wheels standing on y = 0. About 3 m long, 2.7 m wide, 2.2 m to the mast top.
 * ROVER_PARTS names the points the default keyframes look at.
 */
import * as THREE from 'three';

/** Points of interest on the rover (world = rover frame here), metres. */
export const ROVER_PARTS = {
  mastHead: new THREE.Vector3(-0.62, 2.12, 0.95),
  armTurret: new THREE.Vector3(0.1, 0.62, 2.08),
  frontLeftWheel: new THREE.Vector3(-1.2, 0.26, 1.0),
  highGainAntenna: new THREE.Vector3(0.75, 1.42, -0.55),
  bodyCenter: new THREE.Vector3(0, 0.95, 0),
} as const;

const WHEEL_RADIUS = 0.26;
const WHEEL_X = 1.2;
const WHEEL_Z = [1.0, 0, -1.0] as const;

interface RoverMaterials { body: THREE.Material; metal: THREE.Material; dark: THREE.Material; tire: THREE.Material; gold: THREE.Material; glass: THREE.Material }

function materials(): RoverMaterials {
  return {
    body: new THREE.MeshStandardMaterial({ color: 0xe8e6e0, roughness: 0.45, metalness: 0.15 }),
    metal: new THREE.MeshStandardMaterial({ color: 0xa9aeb3, roughness: 0.4, metalness: 0.35 }),
    dark: new THREE.MeshStandardMaterial({ color: 0x3a3e44, roughness: 0.55, metalness: 0.2 }),
    tire: new THREE.MeshStandardMaterial({ color: 0xa3a7ac, roughness: 0.5, metalness: 0.25 }),
    gold: new THREE.MeshStandardMaterial({ color: 0xd1a84e, roughness: 0.35, metalness: 0.45 }),
    glass: new THREE.MeshStandardMaterial({ color: 0x0b1a2a, roughness: 0.05, metalness: 0.2 }),
  };
}

function mesh(geometry: THREE.BufferGeometry, material: THREE.Material, position: [number, number, number], rotation: [number, number, number] = [0, 0, 0]): THREE.Mesh {
  const m = new THREE.Mesh(geometry, material);
  m.position.set(...position);
  m.rotation.set(...rotation);
  return m;
}

/** A strut (cylinder) from a to b, radius r. */
function strut(a: THREE.Vector3, b: THREE.Vector3, r: number, material: THREE.Material): THREE.Mesh {
  const length = a.distanceTo(b);
  const m = new THREE.Mesh(new THREE.CylinderGeometry(r, r, length, 12), material);
  m.position.copy(a).add(b).multiplyScalar(0.5);
  m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
  return m;
}

function wheel(m: RoverMaterials, x: number, z: number): THREE.Group {
  const group = new THREE.Group();
  group.position.set(x, WHEEL_RADIUS, z);
  const tire = new THREE.CylinderGeometry(WHEEL_RADIUS, WHEEL_RADIUS, 0.4, 40);
  group.add(mesh(tire, m.tire, [0, 0, 0], [0, 0, Math.PI / 2]));
  const hub = new THREE.CylinderGeometry(0.12, 0.12, 0.44, 24);
  group.add(mesh(hub, m.dark, [0, 0, 0], [0, 0, Math.PI / 2]));
  const cleat = new THREE.BoxGeometry(0.4, 0.02, 0.035);
  for (let i = 0; i < 24; i++) {
    const a = (i / 24) * Math.PI * 2;
    group.add(mesh(cleat, m.dark, [0, Math.cos(a) * WHEEL_RADIUS, Math.sin(a) * WHEEL_RADIUS], [a, 0, 0]));
  }
  return group;
}

function suspension(m: RoverMaterials, side: -1 | 1): THREE.Group {
  const group = new THREE.Group();
  const x = side * (WHEEL_X - 0.28);
  const pivot = new THREE.Vector3(x, 0.78, 0.35);
  const bogie = new THREE.Vector3(x, 0.62, -0.5);
  const axle = (z: number) => new THREE.Vector3(x, WHEEL_RADIUS + 0.05, z);
  group.add(
    strut(pivot, axle(WHEEL_Z[0]), 0.045, m.metal),
    strut(pivot, bogie, 0.045, m.metal),
    strut(bogie, axle(WHEEL_Z[1]), 0.04, m.metal),
    strut(bogie, axle(WHEEL_Z[2]), 0.04, m.metal),
    mesh(new THREE.SphereGeometry(0.07, 16, 12), m.dark, [pivot.x, pivot.y, pivot.z]),
    mesh(new THREE.SphereGeometry(0.06, 16, 12), m.dark, [bogie.x, bogie.y, bogie.z]),
  );
  for (const z of WHEEL_Z) group.add(strut(axle(z), new THREE.Vector3(side * (WHEEL_X - 0.05), WHEEL_RADIUS, z), 0.035, m.dark));
  return group;
}

function mast(m: RoverMaterials): THREE.Group {
  const group = new THREE.Group();
  const base = new THREE.Vector3(-0.62, 1.2, 0.95);
  group.add(strut(base, new THREE.Vector3(-0.62, 1.98, 0.95), 0.05, m.body));
  const head = new THREE.Group();
  head.position.copy(ROVER_PARTS.mastHead);
  head.add(mesh(new THREE.BoxGeometry(0.42, 0.2, 0.2), m.body, [0, 0, 0]));
  head.add(mesh(new THREE.BoxGeometry(0.16, 0.12, 0.14), m.dark, [0, 0.15, -0.02]));
  const lens = new THREE.CylinderGeometry(0.035, 0.035, 0.05, 20);
  for (const lx of [-0.14, -0.07, 0.07, 0.14]) head.add(mesh(lens, m.glass, [lx, 0, 0.11], [Math.PI / 2, 0, 0]));
  head.add(mesh(new THREE.CylinderGeometry(0.05, 0.05, 0.05, 20), m.glass, [0, 0.15, 0.06], [Math.PI / 2, 0, 0]));
  group.add(head);
  return group;
}

function arm(m: RoverMaterials): THREE.Group {
  const group = new THREE.Group();
  const shoulder = new THREE.Vector3(0.35, 0.82, 1.55);
  const elbow = new THREE.Vector3(0.75, 0.95, 1.9);
  const wrist = new THREE.Vector3(0.25, 0.78, 2.05);
  group.add(
    mesh(new THREE.BoxGeometry(0.18, 0.18, 0.18), m.dark, [shoulder.x, shoulder.y, shoulder.z]),
    strut(shoulder, elbow, 0.045, m.body),
    strut(elbow, wrist, 0.04, m.body),
    mesh(new THREE.SphereGeometry(0.06, 16, 12), m.dark, [elbow.x, elbow.y, elbow.z]),
  );
  const turret = new THREE.Group();
  turret.position.copy(ROVER_PARTS.armTurret);
  turret.add(mesh(new THREE.CylinderGeometry(0.13, 0.13, 0.14, 24), m.gold, [0, 0, 0]));
  turret.add(mesh(new THREE.CylinderGeometry(0.025, 0.012, 0.22, 12), m.metal, [0, -0.17, 0]));
  turret.add(mesh(new THREE.BoxGeometry(0.08, 0.1, 0.08), m.dark, [0.13, -0.04, 0.05]));
  turret.add(mesh(new THREE.BoxGeometry(0.07, 0.07, 0.07), m.body, [-0.12, -0.05, 0.06]));
  group.add(turret);
  return group;
}

function antennas(m: RoverMaterials): THREE.Group {
  const group = new THREE.Group();
  const post = new THREE.Vector3(0.75, 1.2, -0.55);
  group.add(strut(post, ROVER_PARTS.highGainAntenna, 0.03, m.metal));
  const dish = mesh(new THREE.CylinderGeometry(0.3, 0.3, 0.04, 6), m.body, [0, 0, 0], [0.9, 0, 0.3]);
  dish.position.copy(ROVER_PARTS.highGainAntenna).add(new THREE.Vector3(0, 0.05, 0));
  group.add(dish);
  const uhfBase = new THREE.Vector3(0.2, 1.2, -0.85);
  group.add(strut(uhfBase, new THREE.Vector3(0.2, 1.42, -0.85), 0.05, m.gold));
  group.add(strut(new THREE.Vector3(-0.8, 1.2, -0.2), new THREE.Vector3(-0.8, 1.75, -0.2), 0.008, m.dark));
  return group;
}

function bodyAndRtg(m: RoverMaterials): THREE.Group {
  const group = new THREE.Group();
  group.add(mesh(new THREE.BoxGeometry(1.7, 0.42, 2.3), m.body, [0, 0.98, 0.05]));
  group.add(mesh(new THREE.BoxGeometry(1.76, 0.05, 2.36), m.metal, [0, 1.21, 0.05]));
  group.add(mesh(new THREE.BoxGeometry(1.2, 0.06, 0.9), m.dark, [0.1, 1.26, 0.2]));
  group.add(mesh(new THREE.BoxGeometry(0.5, 0.16, 0.35), m.gold, [-0.1, 1.3, -0.5]));
  const rtg = new THREE.Group();
  rtg.position.set(0, 1.1, -1.25);
  rtg.rotation.x = -0.6;
  rtg.add(mesh(new THREE.CylinderGeometry(0.2, 0.2, 0.7, 24), m.dark, [0, 0, 0]));
  const fin = new THREE.BoxGeometry(0.02, 0.66, 0.16);
  for (let i = 0; i < 8; i++) {
    const a = (i / 8) * Math.PI * 2;
    const f = mesh(fin, m.dark, [Math.cos(a) * 0.26, 0, Math.sin(a) * 0.26], [0, -a, 0]);
    rtg.add(f);
  }
  group.add(rtg);
  return group;
}

/** Builds the rover in its own frame (front = +Z, wheels on y = 0). */
export function buildRoverVehicle(): THREE.Group {
  const m = materials();
  const rover = new THREE.Group();
  rover.name = 'rover';
  rover.add(bodyAndRtg(m), suspension(m, -1), suspension(m, 1), mast(m), arm(m), antennas(m));
  for (const side of [-1, 1]) for (const z of WHEEL_Z) rover.add(wheel(m, side * WHEEL_X, z));
  return rover;
}
