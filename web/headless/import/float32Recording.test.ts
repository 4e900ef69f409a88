/**
 * What float32 glTF does to a recording, and what the importer makes of it (issue 19,
 * items 12–13): key times written as float32 (Blender and three.js write frame f at f / fps)
 * land exactly on the frame grid again, so a 121-frame recording re-exports as 121 frames;
 * and float32 positions far from the origin set a noise floor the fit states and does not
 * chase. The files are three.js' GLTFExporter's (float32 accessors, as every glTF).
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import * as THREE from 'three';
import { loadCoreSync, DEFAULT_FIT_TOLERANCE } from '../core/index';
import { exportDocument, exportText } from '../export/exportDocument';
import { parseBakedCsv } from '../export/baked';
import { fitRecording, precisionFloor, PRECISION_MARGIN } from './fitRecording';
import { snapToFrameGrid } from './gltfCamera';
import { openRecording } from './openRecording';
import { choosePoi } from './poi';
import { threeGlb } from './testing';

const core = loadCoreSync(readFileSync(new URL('../core/pkg/optflowcam_core_bg.wasm', import.meta.url)));

const FPS = 30;

/** A camera keyed at every frame `first`…`last` (times f / FPS as float32), orbiting `centre` at `radius`. */
async function keyedEveryFrame(first: number, last: number, centre: THREE.Vector3, radius: number): Promise<Uint8Array> {
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 16 / 9, 0.1, 1e12);
  camera.name = 'shot';
  scene.add(camera);
  const times: number[] = [];
  const positions: number[] = [];
  const quaternions: number[] = [];
  const look = new THREE.Matrix4();
  for (let f = first; f <= last; f++) {
    const t = f / FPS;
    const eye = centre.clone().add(new THREE.Vector3(radius * Math.cos(0.4 * t), 0.3 * radius, radius * Math.sin(0.4 * t)));
    look.lookAt(eye, centre, new THREE.Vector3(0, 1, 0));
    times.push(t);
    positions.push(eye.x, eye.y, eye.z);
    quaternions.push(...new THREE.Quaternion().setFromRotationMatrix(look).toArray());
  }
  const clip = new THREE.AnimationClip('fly', -1, [
    new THREE.VectorKeyframeTrack('shot.position', times, positions),
    new THREE.QuaternionKeyframeTrack('shot.quaternion', times, quaternions),
  ]);
  return threeGlb(scene, [clip]);
}

describe('float32 key times', () => {
  test('snap to the frame grid within float32 precision, and only then', () => {
    for (const f of [1, 7, 121, 1000, 30000]) expect(snapToFrameGrid(Math.fround(f / FPS), FPS)).toBe(f / FPS);
    expect(snapToFrameGrid(0, FPS)).toBe(0);
    expect(snapToFrameGrid(1 / 60, FPS)).toBe(1 / 60); // half a frame: not on the grid
    expect(snapToFrameGrid(4 + 1e-4, FPS)).toBe(4 + 1e-4);
  });

  test('a recording of frames 1–121 keeps all 121 frames through import, fit and export', async () => {
    const glb = await keyedEveryFrame(1, 121, new THREE.Vector3(0, 0.5, 0), 4);
    const rec = openRecording('shot.glb', glb).record(0);
    expect(rec.fps).toBe(FPS);
    expect(rec.frames).toHaveLength(121);
    rec.frames.forEach((f, i) => expect(f.time, `frame ${i + 1}`).toBe((i + 1) / FPS));
    const poi = choosePoi(rec);
    const { document } = fitRecording(core, rec, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 });
    const keys = document.keyframes;
    expect([keys[0]!.time, keys[keys.length - 1]!.time]).toEqual([1 / FPS, 121 / FPS]);
    const csv = parseBakedCsv(exportText(exportDocument(document, core, 'csv')));
    if (!csv.ok) throw new Error(csv.message);
    expect(csv.frames).toHaveLength(121);
  });
});

describe('the noise floor of float32 positions', () => {
  test('an exact-enough file keeps the tolerance', async () => {
    const rec = openRecording('shot.glb', await keyedEveryFrame(0, 60, new THREE.Vector3(0, 0, 0), 4)).record(0);
    const poi = choosePoi(rec);
    expect(precisionFloor(rec, poi, 16 / 9)).toBeLessThan(DEFAULT_FIT_TOLERANCE / 100);
    expect(fitRecording(core, rec, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 }).precision).toBeNull();
  });

  test('a close orbit far from the origin is fitted to its floor, and says so', async () => {
    // 1e6 from the origin, 2 away from what it looks at: float32 steps of 0.06 — 3 % of the view.
    const rec = openRecording('shot.glb', await keyedEveryFrame(0, 90, new THREE.Vector3(1e6, 0, 0), 2)).record(0);
    const poi = choosePoi(rec);
    const floor = precisionFloor(rec, poi, 16 / 9);
    expect(floor).toBeGreaterThan(DEFAULT_FIT_TOLERANCE);
    const fitted = fitRecording(core, rec, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 });
    expect(fitted.precision!.tolerance).toBe(PRECISION_MARGIN * floor);
    expect(fitted.precision!.message).toMatch(/^The file's float32 positions limit the fit to \d\.\d\de-?\d+ /);
    expect(fitted.fit.worst).toBeLessThanOrEqual(fitted.precision!.tolerance);
    const chasing = fitRecording(core, { ...rec, frames: rec.frames.map(({ eyePrecision: _p, ...f }) => f) }, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 });
    console.log(`float32 orbit at 1e6: noise floor ${floor.toExponential(2)}; ${fitted.fit.keys.length} keyframes at ${fitted.precision!.tolerance.toExponential(2)}, ${chasing.fit.keys.length} when chasing ${DEFAULT_FIT_TOLERANCE} (worst ${chasing.fit.worst.toExponential(2)})`);
    expect(fitted.fit.keys.length).toBeLessThan(chasing.fit.keys.length);
  });
});
