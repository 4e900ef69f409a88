import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import validator from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { writeGlb, YFOV_POINTER } from './gltf';
import { poseAt, sampleCount } from './pose';
import { lookAtSamples } from './testing/samples';
import { playOnce } from './testing/playClips';

const cube = new Uint8Array(readFileSync(new URL('../../../e2e/fixtures/orange-cube.glb', import.meta.url)));
const ASPECT = 16 / 9;

function load(bytes: Uint8Array): Promise<GLTF> {
  return new Promise((resolve, reject) => new GLTFLoader().parse(bytes.slice().buffer, '', resolve, reject));
}

function jsonOf(bytes: Uint8Array): { nodes: { mesh?: number; camera?: number }[]; cameras: unknown[]; animations: { channels: { target: { extensions?: { KHR_animation_pointer?: { pointer: string } } } }[] }[]; scenes: { nodes: number[] }[] } {
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length)));
}

async function expectValid(bytes: Uint8Array): Promise<void> {
  const report = await validator.validateBytes(bytes);
  expect(report.issues.numErrors, JSON.stringify(report.issues.messages.slice(0, 8), null, 1)).toBe(0);
}

/** Plays the file's camera animation at sample `i`'s time; world eye and quaternion. */
function playedPose(gltf: GLTF, cameraIndex: number, time: number): { eye: number[]; q: number[] } {
  const mixer = playOnce(gltf.scene, gltf.animations);
  mixer.setTime(time);
  gltf.scene.updateMatrixWorld(true);
  const camera = gltf.cameras[cameraIndex] as THREE.PerspectiveCamera;
  const p = camera.getWorldPosition(new THREE.Vector3());
  const q = camera.getWorldQuaternion(new THREE.Quaternion());
  return { eye: [p.x, p.y, p.z], q: [q.x, q.y, q.z, q.w] };
}

describe('Include scene: the camera merged into a scene .glb', () => {
  test.each([false, true])('validator-clean, meshes kept, three.js plays the camera (origin shift %s)', async (originShift) => {
    const samples = lookAtSamples({ offset: [1, 0.5, -2] });
    const bytes = writeGlb(samples, { aspect: ASPECT, originShift, scene: cube }).bytes;
    await expectValid(bytes);
    const gltf = await load(bytes);
    let meshes = 0;
    gltf.scene.traverse((o) => (meshes += (o as THREE.Mesh).isMesh ? 1 : 0));
    expect(meshes, 'the cube is in the file').toBeGreaterThan(0);
    expect(gltf.cameras).toHaveLength(1);
    // three.js 0.187 plays translation and rotation; the FOV channel points at the camera (Blender 4.2+ plays it).
    const pointers = jsonOf(bytes).animations.flatMap((a) => a.channels.map((c) => c.target.extensions?.KHR_animation_pointer?.pointer)).filter(Boolean);
    expect(pointers).toEqual([YFOV_POINTER]);
    for (const i of [0, 17, sampleCount(samples) - 1]) {
      const want = poseAt(samples, i);
      const got = playedPose(gltf, 0, want.time);
      const eyeError = Math.hypot(...got.eye.map((c, k) => c - want.eye[k]!));
      expect(eyeError, `eye at sample ${i}`).toBeLessThan(1e-5 * Math.max(1, Math.hypot(...want.eye)));
      expect(1 - Math.abs(got.q.reduce((s, c, k) => s + c * want.quaternion[k]!, 0)), `rotation at sample ${i}`).toBeLessThan(1e-6);
    }
  });

  test('a scene that has a camera already: indices and the FOV pointer follow', async () => {
    const first = writeGlb(lookAtSamples(), { aspect: ASPECT, scene: cube }).bytes;
    const second = writeGlb(lookAtSamples({ offset: [5, 0, 0] }), { aspect: ASPECT, scene: first }).bytes;
    await expectValid(second);
    const json = jsonOf(second);
    expect(json.cameras).toHaveLength(2);
    const pointers = json.animations.flatMap((a) => a.channels.map((c) => c.target.extensions?.KHR_animation_pointer?.pointer)).filter(Boolean);
    expect(pointers).toEqual([YFOV_POINTER, YFOV_POINTER.replace('/cameras/0/', '/cameras/1/')]);
    expect(json.nodes.filter((n) => n.mesh !== undefined).length).toBe(jsonOf(cube).nodes.filter((n) => n.mesh !== undefined).length);
    const gltf = await load(second);
    const want = poseAt(lookAtSamples({ offset: [5, 0, 0] }), 30);
    expect(playedPose(gltf, 1, want.time).eye[0]).toBeCloseTo(want.eye[0], 4);
  });

  test('a scene with external buffers is refused with a message', () => {
    const gltfText = new TextEncoder().encode(JSON.stringify({ asset: { version: '2.0' }, buffers: [{ byteLength: 4, uri: 'scene.bin' }] }));
    expect(() => writeGlb(lookAtSamples(), { aspect: ASPECT, scene: gltfText })).toThrow(/single buffer/);
  });
});
