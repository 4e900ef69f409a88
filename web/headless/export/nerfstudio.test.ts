/**
 * nerfstudio camera_path.json: the schema ns-render reads (camera_paths.py get_path_from_json),
 * the OpenGL camera convention of camera_to_world (−z column = view direction, +y = up), and
 * the round trip export → Import camera path (baked cameras and keyframes) → the same path.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { loadCoreSync } from '../core/index';
import { sampleExportFrames, exportDocument, exportText } from './exportDocument';
import { cameraForward, cameraUp, posesOf } from './pose';
import { parseNerfstudioCameraPath, type NerfstudioCameraPath } from './nerfstudio';
import { editorLikeDocument } from './testing/documents';
import { createDocument, type CameraDocument } from '../model/document';
import { eyeOf } from '../model/keyframeCamera';
import { openRecording } from '../import/openRecording';
import { choosePoi } from '../import/poi';
import { fitRecording, packRecording } from '../import/fitRecording';
import { recordedFromSamples } from '../import/testing';
import { DEFAULT_FIT_TOLERANCE } from '../core/fit';
import type { Vec3 } from '../model/document';

const core = loadCoreSync(readFileSync(new URL('../core/pkg/optflowcam_core_bg.wasm', import.meta.url)));

const column = (m: readonly number[], c: number): Vec3 => [m[c]!, m[4 + c]!, m[8 + c]!];
const near = (a: Vec3, b: Vec3, eps = 1e-12) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < eps;

function exported(doc: CameraDocument, renderHeight?: number): NerfstudioCameraPath {
  const parsed = parseNerfstudioCameraPath(exportText(exportDocument(doc, core, 'nerfstudio', { renderHeight })));
  if (!parsed.ok) throw new Error(parsed.message);
  return parsed.path;
}

describe('nerfstudio camera_path.json', () => {
  test('a camera at +X looking at the origin, up +Y: camera_to_world has −z = −X (the view), y = +Y, x = −Z, the eye in column 4', () => {
    const doc: CameraDocument = {
      ...createDocument({ kind: 'none' }),
      keyframes: [
        { id: 'k1', time: 0, poi: [0, 0, 0], eyeOffset: [5, 0, 0], up: [0, 1, 0], fov: 40, origin: 'user' },
        { id: 'k2', time: 1, poi: [0, 0, 0], eyeOffset: [5, 0, 0], up: [0, 1, 0], fov: 40, origin: 'user' },
      ],
    };
    const path = exported(doc);
    for (const m of [path.camera_path[0]!.camera_to_world, path.keyframes[0]!.matrix]) {
      expect(near(column(m, 2), [1, 0, 0]), `z column ${column(m, 2)} (the camera looks down −z)`).toBe(true);
      expect(near(column(m, 1), [0, 1, 0]), `y column ${column(m, 1)}`).toBe(true);
      expect(near(column(m, 0), [0, 0, -1]), `x column ${column(m, 0)}`).toBe(true);
      expect(near(column(m, 3), [5, 0, 0]), `eye ${column(m, 3)}`).toBe(true);
      expect(m.slice(12)).toEqual([0, 0, 0, 1]);
    }
    expect(path.camera_path[0]!.fov).toBeCloseTo(40, 12);
  });

  test('the file has what ns-render reads, every frame\'s −z column is its view direction', () => {
    const doc = { ...editorLikeDocument(5), settings: { ...editorLikeDocument(5).settings, fps: 24, aspect: 2.35 } };
    const path = exported(doc, 720);
    const samples = sampleExportFrames(doc, core);
    const poses = posesOf(samples);
    expect(path.camera_type).toBe('perspective');
    expect(path.render_height).toBe(720);
    expect(path.render_width).toBe(1692); // 720 · 2.35 = 1692
    expect(path.fps).toBe(24);
    // ns-render plays len(camera_path) / seconds frames per second: exactly the export's fps.
    expect(path.camera_path.length / path.seconds).toBeCloseTo(24, 12);
    expect(path.camera_path).toHaveLength(poses.length);
    path.camera_path.forEach((f, i) => {
      const p = poses[i]!;
      const forward = cameraForward(p.quaternion);
      const back = column(f.camera_to_world, 2);
      expect(near([-back[0], -back[1], -back[2]], forward, 1e-12), `frame ${i}`).toBe(true);
      expect(near(column(f.camera_to_world, 1), cameraUp(p.quaternion), 1e-12)).toBe(true);
      expect(column(f.camera_to_world, 3)).toEqual(p.eye);
      expect(f.fov).toBeCloseTo((p.vfovRad * 180) / Math.PI, 12);
      expect(f.aspect).toBe(2.35);
    });
    // Our keyframes in nerfstudio's shape: transitions from the previous keyframe.
    expect(path.keyframes).toHaveLength(5);
    expect(path.keyframes[0]!.override_transition_enabled).toBe(false);
    path.keyframes.slice(1).forEach((k, i) => {
      expect(k.override_transition_enabled).toBe(true);
      expect(k.override_transition_sec).toBeCloseTo(doc.keyframes[i + 1]!.time - doc.keyframes[i]!.time, 12);
    });
  });

  test('export → Import camera path: the baked cameras fit back within the tolerance; the keyframes come back as they were', () => {
    const source = editorLikeDocument(4);
    // Keyframes on frames, so the baked cameras include them.
    const doc = { ...source, keyframes: source.keyframes.map((k) => ({ ...k, time: Math.round(k.time * 30) / 30 })) };
    const bytes = new TextEncoder().encode(exportText(exportDocument(doc, core, 'nerfstudio')));
    const opened = openRecording('camera_path.json', bytes);
    expect(opened.format).toBe('nerfstudio');
    expect(opened.choices).toEqual([expect.stringMatching(/^Baked camera path \(\d+ cameras\)$/), 'Keyframes (4)']);

    const rec = opened.record(0);
    const poi = choosePoi(rec);
    const { document: fitted } = fitRecording(core, rec, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 });
    expect(fitted.settings.fps).toBe(30);
    const times = Float64Array.from(rec.frames.map((f) => f.time));
    const fittedPath = recordedFromSamples(core.samplePath(fitted.keyframes, fitted.settings, times), fitted.settings.aspect);
    const original = recordedFromSamples(core.samplePath(doc.keyframes, doc.settings, times), doc.settings.aspect);
    const worst = core.cameraDeviations(fittedPath, original, fitted.settings).reduce((m, v) => Math.max(m, v), 0);
    expect(worst, 'fitted path vs the exported one').toBeLessThanOrEqual(DEFAULT_FIT_TOLERANCE * 1.001);
    expect(worst).toBeLessThanOrEqual(core.cameraDeviations(fittedPath, packRecording(rec, poi), fitted.settings).reduce((m, v) => Math.max(m, v), 0) + DEFAULT_FIT_TOLERANCE);

    const keys = opened.record(1);
    expect(keys.frames).toHaveLength(4);
    keys.frames.forEach((f, i) => {
      const k = doc.keyframes[i]!;
      expect(f.time).toBeCloseTo(k.time - doc.keyframes[0]!.time, 9);
      expect(near(f.eye, eyeOf(k), 1e-12)).toBe(true);
      const n = Math.hypot(...k.eyeOffset);
      expect(near(f.forward, [-k.eyeOffset[0] / n, -k.eyeOffset[1] / n, -k.eyeOffset[2] / n], 1e-12)).toBe(true);
      expect((f.vfov * 180) / Math.PI).toBeCloseTo(k.fov, 12);
    });
  });

  test('a file that is not a camera path says what is missing', () => {
    expect(parseNerfstudioCameraPath('{"camera_path": [], "render_height": 0, "render_width": 10}')).toEqual({ ok: false, message: '"render_height" must be a positive number' });
    const bad = parseNerfstudioCameraPath('{"camera_path": [{"camera_to_world": [1, 2], "fov": 50}], "render_height": 10, "render_width": 10}');
    expect(bad).toEqual({ ok: false, message: 'camera_path[0].camera_to_world must be 16 numbers (a 4×4 matrix row by row)' });
  });
});
