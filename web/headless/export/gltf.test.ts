import { describe, expect, test } from 'vitest';
import validator from 'gltf-validator';
import * as THREE from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { buildCameraGltf, writeEmbeddedGltf, writeGlb, YFOV_POINTER, type GltfCameraOptions } from './gltf';
import { dot4, poseAt, sampleCount, SAMPLE_STRIDE, type Quat } from './pose';
import type { Vec3 } from '../model/document';
import { at } from './testing/access';
import { lookAtSamples } from './testing/samples';

const ASPECT = 16 / 9;
const AU = 1.495978707e11;

/** The helix path with every third quaternion negated (same rotation, opposite sign). */
function signFlippedSamples(options: Parameters<typeof lookAtSamples>[0] = {}): Float64Array {
  const s = lookAtSamples(options);
  for (let i = 0; i < sampleCount(s); i += 3) {
    for (let k = 7; k < 11; k++) {
      const o = i * SAMPLE_STRIDE + k;
      s[o] = -at(s, o, 'sample value');
    }
  }
  return s;
}

type Output = { kind: 'glb'; bytes: Uint8Array } | { kind: 'gltf'; text: string };

function exportAs(kind: 'glb' | 'gltf', samples: Float64Array, options: GltfCameraOptions): Output {
  return kind === 'glb'
    ? { kind, bytes: writeGlb(samples, options).bytes }
    : { kind, text: writeEmbeddedGltf(samples, options).text };
}

function bytesOf(o: Output): Uint8Array {
  return o.kind === 'glb' ? o.bytes : new TextEncoder().encode(o.text);
}

async function expectValid(o: Output): Promise<void> {
  const report = await validator.validateBytes(bytesOf(o));
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  expect(errors, JSON.stringify(report.issues.messages, null, 1)).toEqual([]);
  expect(report.issues.numWarnings, JSON.stringify(report.issues.messages, null, 1)).toBe(0);
}

/**
 * three's FileLoader (used for the .gltf data-URI buffer, via fetch) emits ProgressEvent,
 * which Node 20 lacks; a minimal stand-in is enough for loading.
 */
if (typeof globalThis.ProgressEvent === 'undefined') {
  class NodeProgressEvent extends Event {
    readonly lengthComputable: boolean; readonly loaded: number; readonly total: number;
    constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
      super(type);
      this.lengthComputable = init.lengthComputable ?? false; this.loaded = init.loaded ?? 0; this.total = init.total ?? 0;
    }
  }
  (globalThis as { ProgressEvent?: unknown }).ProgressEvent = NodeProgressEvent;
}

function load(o: Output): Promise<GLTF> {
  const data = o.kind === 'glb' ? o.bytes.slice().buffer : o.text;
  return new Promise((resolve, reject) => new GLTFLoader().parse(data, '', resolve, reject));
}

function relativeError(actual: number[], expected: number[]): number {
  const scale = Math.max(1, Math.hypot(...expected));
  return Math.hypot(...actual.map((a, i) => a - at(expected, i))) / scale;
}

/** 1 − |q₁·q₂| is 0 for the same rotation regardless of sign. */
function rotationMismatch(a: Quat, b: Quat): number {
  return 1 - Math.abs(dot4(a, b));
}

interface Pose { position: Vec3; quaternion: Quat }

function posesAt(gltf: GLTF, times: number[], local: boolean): Pose[] {
  const mixer = new THREE.AnimationMixer(gltf.scene);
  // LoopOnce + clamp: at exactly the last key time a looping action would wrap to the start.
  const action = mixer.clipAction(at(gltf.animations, 0, 'animation'));
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const camera = at(gltf.cameras, 0, 'camera');
  return times.map((t) => {
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    const p = local ? camera.position.clone() : camera.getWorldPosition(new THREE.Vector3());
    const q = local ? camera.quaternion.clone() : camera.getWorldQuaternion(new THREE.Quaternion());
    return { position: [p.x, p.y, p.z], quaternion: [q.x, q.y, q.z, q.w] };
  });
}

describe.each(['glb', 'gltf'] as const)('%s export', (kind) => {
  test('passes gltf-validator with and without origin shift', async () => {
    const samples = signFlippedSamples();
    await expectValid(exportAs(kind, samples, { aspect: ASPECT }));
    await expectValid(exportAs(kind, samples, { aspect: ASPECT, originShift: true }));
    await expectValid(exportAs(kind, signFlippedSamples({ offset: [AU, 0, 0] }), { aspect: ASPECT, originShift: true }));
  });

  test('three.js GLTFLoader + AnimationMixer reproduce the sampled camera', async () => {
    const samples = signFlippedSamples();
    const gltf = await load(exportAs(kind, samples, { aspect: ASPECT }));
    expect(gltf.cameras).toHaveLength(1);
    const camera = gltf.cameras[0] as THREE.PerspectiveCamera;
    expect(camera.aspect).toBeCloseTo(ASPECT, 6);
    expect(THREE.MathUtils.degToRad(camera.fov)).toBeCloseTo(poseAt(samples, 0).vfovRad, 6);
    const picks = [0, 1, 7, 30, 31, 59, 60];
    const got = posesAt(gltf, picks.map((i) => poseAt(samples, i).time), false);
    picks.forEach((i, k) => {
      const want = poseAt(samples, i);
      const pose = at(got, k, 'pose');
      expect(relativeError(pose.position, want.eye), `eye at sample ${i}: ${pose.position} vs ${want.eye}`).toBeLessThan(1e-5);
      expect(rotationMismatch(pose.quaternion, want.quaternion), `rotation at sample ${i}`).toBeLessThan(1e-5);
    });
  });

  test('origin shift: world pose unchanged, local eyes relative to the last POI, origin in extras', async () => {
    const samples = signFlippedSamples({ offset: [3, -2, 1] });
    const lastPoi = poseAt(samples, sampleCount(samples) - 1).poi;
    const gltf = await load(exportAs(kind, samples, { aspect: ASPECT, originShift: true }));
    const picks = [0, 13, 60];
    const times = picks.map((i) => poseAt(samples, i).time);
    const world = posesAt(gltf, times, false);
    const local = posesAt(gltf, times, true);
    picks.forEach((i, k) => {
      const eye = poseAt(samples, i).eye;
      expect(relativeError(at(world, k, 'pose').position, eye), `world eye ${i}`).toBeLessThan(1e-5);
      const rel = eye.map((c, j) => c - at(lastPoi, j));
      expect(relativeError(at(local, k, 'pose').position, rel), `local eye ${i}`).toBeLessThan(1e-5);
    });
    expect(at(gltf.cameras, 0, 'camera').userData.originShift).toEqual(lastPoi);
  });
});

describe('glTF content', () => {
  test('yfov is animated through KHR_animation_pointer, used but not required', () => {
    const samples = lookAtSamples();
    const { json, bin } = buildCameraGltf(samples, { aspect: ASPECT });
    expect(json.extensionsUsed).toEqual(['KHR_animation_pointer']);
    expect(json.extensionsRequired).toBeUndefined();
    const animation = at(json.animations as { channels: { sampler: number; target: Record<string, unknown> }[]; samplers: { output: number }[] }[], 0, 'animation');
    const pointer = animation.channels.find((c) => c.target.path === 'pointer');
    expect(pointer?.target.extensions).toEqual({ KHR_animation_pointer: { pointer: YFOV_POINTER } });
    const accessor = at(json.accessors as { bufferView: number }[], at(animation.samplers, pointer!.sampler, 'sampler').output, 'accessor');
    const view = at(json.bufferViews as { byteOffset: number; byteLength: number }[], accessor.bufferView, 'bufferView');
    const yfov = new Float32Array(bin.slice(view.byteOffset, view.byteOffset + view.byteLength).buffer);
    for (const i of [0, 17, 60]) expect(yfov[i]).toBeCloseTo(poseAt(samples, i).vfovRad, 6);
  });

  test('written quaternions are sign-continuous although the input flips sign', () => {
    const samples = signFlippedSamples();
    const raw = Array.from({ length: sampleCount(samples) }, (_, i) => poseAt(samples, i).quaternion);
    expect(raw.some((q, i) => i > 0 && dot4(at(raw, i - 1), q) < 0), 'test input must contain sign flips').toBe(true);
    const { json, bin } = buildCameraGltf(samples, { aspect: ASPECT });
    const view = at(json.bufferViews as { byteOffset: number; byteLength: number }[], 2, 'bufferView');
    const q = new Float32Array(bin.slice(view.byteOffset, view.byteOffset + view.byteLength).buffer);
    const writtenAt = (j: number): Quat => [at(q, 4 * j), at(q, 4 * j + 1), at(q, 4 * j + 2), at(q, 4 * j + 3)];
    for (let i = 1; i < raw.length; i++) {
      const d = dot4(writtenAt(i - 1), writtenAt(i));
      expect(d, `dot(q${i - 1}, q${i})`).toBeGreaterThan(0);
    }
  });

  test('float32 precision warning at 1 AU, none after the origin shift', () => {
    const samples = lookAtSamples({ offset: [AU, 0.5 * AU, 0] });
    const plain = buildCameraGltf(samples, { aspect: ASPECT });
    expect(plain.precision.lossy).toBe(true);
    expect(plain.warnings[0]).toMatch(/originShift/);
    const shifted = buildCameraGltf(samples, { aspect: ASPECT, originShift: true });
    expect(shifted.warnings).toEqual([]);
    expect(shifted.precision.relativeError).toBeLessThan(1e-5);
    expect(shifted.origin).toEqual(poseAt(samples, sampleCount(samples) - 1).poi);
    expect(buildCameraGltf(lookAtSamples(), { aspect: ASPECT }).warnings).toEqual([]);
  });

  test('explicit origin and clear errors', () => {
    const samples = lookAtSamples();
    expect(buildCameraGltf(samples, { aspect: ASPECT, originShift: [1, 2, 3] }).origin).toEqual([1, 2, 3]);
    expect(() => buildCameraGltf(new Float64Array(0), { aspect: ASPECT })).toThrow(/no samples/);
    expect(() => buildCameraGltf(samples, { aspect: 0 })).toThrow(/aspect/);
    expect(() => buildCameraGltf(new Float64Array(14), { aspect: 1 })).toThrow(/stride/);
  });
});
