/**
 * Scenes and documents for the render-look tests (e2e/render-look.spec.ts), built in the
 * test so every object's place is known: unlit boxes in an embedded glTF (flat colours that
 * are easy to find in a picture), and camera documents that look at them.
 */
import type { Page } from '@playwright/test';

export type Rgb = [number, number, number];

export interface Box {
  /** Centre, scene units. */
  at: [number, number, number];
  /** Edge lengths x, y, z. */
  size: [number, number, number];
  /** Rotation about +Z, radians (for a slanted thin bar). */
  rollZ?: number;
  colour: Rgb;
}

/** A unit cube centred at the origin: 24 vertices (flat faces), 36 indices. */
function unitCube(): { positions: Float32Array; indices: Uint16Array } {
  const faces: [number, number, number][][] = [
    [[1, -1, -1], [1, 1, -1], [1, 1, 1], [1, -1, 1]],
    [[-1, -1, 1], [-1, 1, 1], [-1, 1, -1], [-1, -1, -1]],
    [[-1, 1, -1], [-1, 1, 1], [1, 1, 1], [1, 1, -1]],
    [[-1, -1, 1], [-1, -1, -1], [1, -1, -1], [1, -1, 1]],
    [[-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]],
    [[1, -1, -1], [-1, -1, -1], [-1, 1, -1], [1, 1, -1]],
  ];
  const positions = new Float32Array(faces.flat(2).map((c) => c / 2));
  const indices = new Uint16Array(faces.flatMap((_f, i) => [0, 1, 2, 0, 2, 3].map((j) => 4 * i + j)));
  return { positions, indices };
}

/** An embedded .gltf (one buffer as a data: URI) of unlit boxes. */
export function boxesGltf(boxes: readonly Box[]): string {
  const { positions, indices } = unitCube();
  const bytes = Buffer.concat([Buffer.from(positions.buffer), Buffer.from(indices.buffer)]);
  const srgbToLinear = (c: number) => (c / 255 <= 0.04045 ? c / 255 / 12.92 : ((c / 255 + 0.055) / 1.055) ** 2.4);
  return JSON.stringify({
    asset: { version: '2.0', generator: 'optflowcam e2e lookScene' },
    extensionsUsed: ['KHR_materials_unlit'],
    scene: 0,
    scenes: [{ nodes: boxes.map((_b, i) => i) }],
    nodes: boxes.map((b, i) => ({
      mesh: i,
      translation: b.at,
      scale: b.size,
      ...(b.rollZ ? { rotation: [0, 0, Math.sin(b.rollZ / 2), Math.cos(b.rollZ / 2)] } : {}),
    })),
    meshes: boxes.map((_b, i) => ({ primitives: [{ attributes: { POSITION: 0 }, indices: 1, material: i }] })),
    materials: boxes.map((b) => ({ pbrMetallicRoughness: { baseColorFactor: [...b.colour.map(srgbToLinear), 1], metallicFactor: 0, roughnessFactor: 1 }, extensions: { KHR_materials_unlit: {} } })),
    buffers: [{ byteLength: bytes.length, uri: `data:application/octet-stream;base64,${bytes.toString('base64')}` }],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: positions.byteLength, target: 34962 },
      { buffer: 0, byteOffset: positions.byteLength, byteLength: indices.byteLength, target: 34963 },
    ],
    accessors: [
      { bufferView: 0, componentType: 5126, count: positions.length / 3, type: 'VEC3', min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] },
      { bufferView: 1, componentType: 5123, count: indices.length, type: 'SCALAR' },
    ],
  });
}

export interface Key {
  time: number;
  eye: [number, number, number];
  poi: [number, number, number];
  fov?: number;
}

/** A version-2 camera document of `keys` for a scene file `scene.gltf`, at `fps` and `aspect`. */
export function lookDocument(keys: readonly Key[], fps = 30, aspect = 16 / 9): string {
  return JSON.stringify({
    format: 'optflowcam-document',
    version: 2,
    scene: { kind: 'file', name: 'scene.gltf', sha256: '0'.repeat(64) },
    settings: { method: 'optflowcam', parametrization: 'centripetal', rho: Math.SQRT2, fps, aspect, timing: { mode: 'keyframes', ease: 'none' } },
    keyframes: keys.map((k, i) => ({
      id: `k${i + 1}`, time: k.time, poi: k.poi, eyeOffset: k.eye.map((e, j) => e - k.poi[j]!), up: [0, 1, 0], fov: k.fov ?? 50, origin: 'user',
    })),
  });
}

const SCENE_BASE = '/__look-scene/';

/** Serves `gltf` to the page as the scene file and returns the page input's `scene`. */
export async function serveScene(page: Page, gltf: string): Promise<{ base: string; paths: string[] }> {
  await page.route(`**${SCENE_BASE}**`, (route) => route.fulfill({ body: gltf, contentType: 'model/gltf+json' }));
  return { base: SCENE_BASE, paths: ['scene.gltf'] };
}
