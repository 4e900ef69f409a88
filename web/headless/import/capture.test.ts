/**
 * Capture cameras in, through COLMAP's own writers (pycolmap 4.2.1: write_text, write_binary)
 * and nerfstudio's transforms.json layout (colmap_capture.py): a known orbit comes back as
 * keyframes whose path stays within the tolerance of every pose; the axis conventions are
 * checked on a camera whose image COLMAP itself projects (at +X looking at the origin, up +Y);
 * a jittered hand-held orbit of 300 poses becomes tens of keyframes.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { loadCoreSync } from '../core/index';
import { parseDocument } from '../model/document';
import { CAPTURE_FIT_TOLERANCE } from './captureRecording';
import { packRecording } from './fitRecording';
import { fitCapture } from './captureFit';
import { openRecordingFiles, recordingFilesToRead, type RecordingFile } from './openRecording';
import { choosePoi } from './poi';
import type { Recording } from './recording';
import { recordedFromSamples } from './testing';
import { findPycolmap, inCi, orbitSpec, writeCapture, type CaptureSpec } from './testing/pycolmap';
import type { Vec3 } from '../model/document';

const core = loadCoreSync(readFileSync(new URL('../core/pkg/optflowcam_core_bg.wasm', import.meta.url)));
const python = findPycolmap();
if (!python && !inCi) console.warn('capture.test.ts skipped: no Python with pycolmap 4 (python3 -m venv /opt/optflowcam-pycolmap && /opt/optflowcam-pycolmap/bin/pip install pycolmap==4.2.1); set OPTFLOWCAM_PYCOLMAP_PYTHON, or CI=true to make this a failure');

const max = (a: Float64Array) => a.reduce((m, v) => Math.max(m, v), 0);
const near = (a: Vec3, b: Vec3, eps = 1e-9) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < eps;

/** Fits `rec` (POI where the view rays converge, no scene) and measures the fitted path at every image against the raw pose. */
function fitAndMeasure(rec: Recording, tolerance: number) {
  const poi = choosePoi(rec);
  const { document, fit, smoothing } = fitCapture(core, rec, poi, { tolerance, scene: { kind: 'none' }, aspect: 16 / 9 });
  expect(parseDocument(document).ok, 'the import is a valid document').toBe(true);
  const times = Float64Array.from(rec.frames.map((f) => f.time));
  const path = recordedFromSamples(core.samplePath(document.keyframes, document.settings, times), document.settings.aspect);
  const departure = max(core.cameraDeviations(path, packRecording(rec, poi), document.settings));
  expect(fit.worst, 'the fit reports its departure from the raw poses').toBeCloseTo(departure, 12);
  return { document, fit, departure, smoothing };
}

function shuffled<T>(items: readonly T[]): T[] {
  // Image ids out of name order: a fixed permutation (every 7th, wrapping).
  return items.map((_, i) => items[(i * 7) % items.length]!);
}

describe.runIf(python || inCi)('capture cameras written by pycolmap', () => {
  test('pycolmap 4 is available', () => {
    expect(python, 'CI=true but no Python with pycolmap 4; .ci/run installs it into /opt/optflowcam-pycolmap').not.toBeNull();
  });

  test('a camera at +X looking at the origin (checked by COLMAP\'s projection) imports at +X looking down −X, up +Y', () => {
    const spec: CaptureSpec = {
      camera: { model: 'SIMPLE_RADIAL', width: 800, height: 600, params: [600, 400, 300, 0.01] },
      images: [
        { name: 'a.png', eye: [5, 0, 0], target: [0, 0, 0], up: [0, 1, 0] },
        { name: 'b.png', eye: [0, 0, 5], target: [0, 0, 0], up: [0, 1, 0] },
      ],
    };
    const capture = writeCapture(python!, spec);
    expect(capture.checks.every((c) => c.centre_ok && c.above_is_up && c.right_is_right), JSON.stringify(capture.checks)).toBe(true);
    for (const files of [capture.text, capture.binary, [capture.transforms]]) {
      const rec = openRecordingFiles(files).record(0);
      const f = rec.frames[0]!;
      expect(near(f.eye, [5, 0, 0]), `eye ${f.eye}`).toBe(true);
      expect(near(f.forward, [-1, 0, 0]), `forward ${f.forward}`).toBe(true);
      expect(near(f.up, [0, 1, 0]), `up ${f.up}`).toBe(true);
      // SIMPLE_RADIAL f = 600 on a 600-px-high image: 2·atan(300/600).
      expect(f.vfov).toBeCloseTo(2 * Math.atan(0.5), 12);
      expect(rec.aspect).toBeCloseTo(800 / 600, 12);
    }
  });

  test('text, binary and transforms.json of a 120-image orbit fit within the tolerance of every pose', () => {
    const orbit = orbitSpec(120);
    const capture = writeCapture(python!, { ...orbit, images: shuffled(orbit.images) });
    expect(capture.files).toEqual(['cameras.txt', 'frames.txt', 'images.txt', 'points3D.txt', 'rigs.txt']);
    for (const [label, files] of [['text', capture.text], ['binary', capture.binary], ['transforms.json', [capture.transforms]]] as const) {
      const source = openRecordingFiles(files);
      expect(source.capture).toBe(true);
      const rec = source.record(0, { fps: 24 });
      expect(rec.frames).toHaveLength(120);
      // Ordered by image name, image i at i / fps.
      orbit.images.forEach((im, i) => expect(near(rec.frames[i]!.eye, im.eye, 1e-9), `${label} frame ${i} is ${im.name}`).toBe(true));
      expect(rec.frames[24]!.time).toBe(1);
      expect(rec.fps).toBe(24);
      const { fit, departure, document } = fitAndMeasure(rec, CAPTURE_FIT_TOLERANCE);
      console.log(`${label}: 120 orbit poses → ${fit.keys.length} keyframes, departure ${departure.toExponential(2)} (tolerance ${CAPTURE_FIT_TOLERANCE})`);
      expect(departure, `${label}: fitted path vs every pose`).toBeLessThanOrEqual(CAPTURE_FIT_TOLERANCE * (1 + 1e-3));
      expect(fit.keys.length, `${label}: a clean orbit needs few keyframes`).toBeLessThanOrEqual(12);
      expect(document.settings.aspect).toBeCloseTo(16 / 9, 12);
      expect(document.keyframes[0]!.fov).toBeCloseTo((2 * Math.atan(540 / 1500) * 180) / Math.PI, 9);
    }
  });

  test('a model folder with points3D and photos reads only the model files; a rig offers each camera', () => {
    const capture = writeCapture(python!, { ...orbitSpec(12), rig: true });
    const paths = ['sparse/0/points3D.bin', 'sparse/0/images.bin', 'sparse/0/cameras.bin', 'sparse/0/rigs.bin', 'sparse/0/frames.bin', 'images/frame_00001.jpg'];
    expect(recordingFilesToRead(paths).sort()).toEqual(['sparse/0/cameras.bin', 'sparse/0/images.bin', 'sparse/0/rigs.bin']);
    for (const files of [capture.text, capture.binary]) {
      const source = openRecordingFiles(files);
      expect(source.choices).toEqual(['Rig 1, camera 1 (12 images)', 'Rig 1, camera 2 (12 images)', 'All 24 images']);
      const left = source.record(0);
      const right = source.record(1);
      expect(left.frames).toHaveLength(12);
      // The second camera sits 0.1 to the right of the first (its sensor_from_rig).
      const orbit = orbitSpec(12).images[0]!;
      expect(near(left.frames[0]!.eye, orbit.eye)).toBe(true);
      const r = right.frames[0]!;
      const l = left.frames[0]!;
      const rightOfView = [l.forward[1] * l.up[2] - l.forward[2] * l.up[1], l.forward[2] * l.up[0] - l.forward[0] * l.up[2], l.forward[0] * l.up[1] - l.forward[1] * l.up[0]] as Vec3;
      expect(near(r.eye, [l.eye[0] + 0.1 * rightOfView[0], l.eye[1] + 0.1 * rightOfView[1], l.eye[2] + 0.1 * rightOfView[2]], 1e-9)).toBe(true);
    }
  });

  test('a hand-held orbit of 300 jittered poses fits to tens of keyframes within the capture tolerance', () => {
    // Hand-held jitter: ±1 cm of a 4 m orbit and ±0.3° of aim, per image.
    const capture = writeCapture(python!, orbitSpec(300, { jitter: { position: 0.01, angleDeg: 0.3 } }));
    const rec = openRecordingFiles(capture.binary).record(0);
    for (const tolerance of [1e-3, 5e-3, CAPTURE_FIT_TOLERANCE, 2e-2]) {
      const m = fitAndMeasure(rec, tolerance);
      console.log(`jittered orbit at tolerance ${tolerance}: 300 poses → ${m.fit.keys.length} keyframes (smoothing σ ${m.smoothing} frames), departure ${m.departure.toExponential(2)}`);
    }
    const { fit, departure } = fitAndMeasure(rec, CAPTURE_FIT_TOLERANCE);
    expect(departure).toBeLessThanOrEqual(CAPTURE_FIT_TOLERANCE * (1 + 1e-3));
    // Tens, not hundreds. The motion under the jitter is the clean orbit, which needs 5
    // keyframes at 5e-3 (the test above); smoothing within the tolerance should recover about
    // that, so 20 (4× the clean orbit, one keyframe per 15 images) bounds it with room for the
    // jitter's own low frequencies. Without smoothing the same fit needs 300 → 174+ keyframes.
    expect(fit.keys.length).toBeLessThanOrEqual(20);
    expect(fit.keys.length).toBeGreaterThanOrEqual(4);
  });
});

describe('capture files that are not a model', () => {
  const utf8 = (s: string) => new TextEncoder().encode(s);
  test('images without cameras, a truncated images.bin and a broken transforms.json say what is wrong', () => {
    const cases: [RecordingFile[], RegExp][] = [
      [[{ path: 'm/images.txt', bytes: utf8('1 1 0 0 0 0 0 0 1 a.png\n\n') }], /needs its cameras\.txt beside images\.txt/],
      [[{ path: 'm/images.bin', bytes: new Uint8Array([5, 0, 0, 0, 0, 0, 0, 0, 1, 2]) }, { path: 'm/cameras.bin', bytes: new Uint8Array(8) }], /images\.bin is truncated or not a COLMAP file: it declares 5 images/],
      [[{ path: 'm/cameras.txt', bytes: utf8('1 NOPE 1 1 1\n') }, { path: 'm/images.txt', bytes: utf8('') }], /unknown camera model "NOPE"/],
      [[{ path: 'transforms.json', bytes: utf8('{"fl_x": 500, "w": 640, "h": 480, "frames": [{"transform_matrix": [[1,0,0]]}]}') }], /transform_matrix must be 4 rows of 4 numbers/],
      [[{ path: 'notes.txt', bytes: utf8('hello') }], /is not a COLMAP model file/],
    ];
    for (const [files, pattern] of cases) expect(() => openRecordingFiles(files), files.map((f) => f.path).join()).toThrow(pattern);
  });
});
