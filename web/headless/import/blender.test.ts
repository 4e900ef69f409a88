/**
 * Blender as a real client: a camera animated in Blender (location, rotation, lens) and
 * exported with Blender's own glTF exporter imports with its FOV animation
 * (KHR_animation_pointer; Blender 4.2+ writes it, 3.4 does not). Blender 5 is the `bpy`
 * PyPI package: the test runs e2e/export-clients/blender_camera_export.py with the Python
 * of OPTFLOWCAM_BPY_PYTHON, /opt/optflowcam-bpy or the repository's .venv-bpy (.ci/run
 * installs it). Without it the test fails in CI (CI=true) and is skipped with a message
 * otherwise.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, test } from 'vitest';
import { loadCoreSync, DEFAULT_FIT_TOLERANCE } from '../core/index';
import { parseDocument } from '../model/document';
import { exportDocument, exportText } from '../export/exportDocument';
import { parseBakedCsv } from '../export/baked';
import { fitRecording } from './fitRecording';
import { openRecording } from './openRecording';
import { choosePoi } from './poi';
import { cross, dot, length, sub } from './vec';
import type { Vec3 } from '../model/document';

const ROOT = fileURLToPath(new URL('../../../', import.meta.url));
const SCRIPT = join(ROOT, 'e2e/export-clients/blender_camera_export.py');
const TIMEOUT_MS = 180_000;

function findBpy(): string | null {
  const candidates = [process.env.OPTFLOWCAM_BPY_PYTHON, '/opt/optflowcam-bpy/bin/python', join(ROOT, '.venv-bpy/bin/python')].filter((p): p is string => !!p);
  for (const python of candidates) {
    if (!existsSync(python)) continue;
    const probe = spawnSync(python, ['-c', 'import bpy, sys; sys.exit(0 if bpy.app.version >= (4, 2, 0) else 3)'], { encoding: 'utf8', timeout: 120_000 });
    if (probe.status === 0) return python;
  }
  return null;
}

const python = findBpy();
const inCi = process.env.CI === 'true' || process.env.CI === '1';
if (!python && !inCi) console.warn('blender.test.ts (import) skipped: no Python with the bpy package (Blender 4.2+); set OPTFLOWCAM_BPY_PYTHON, or CI=true to make this a failure');

interface Expected {
  blender: string;
  fps: number;
  frames: { frame: number; time: number; eye: Vec3; forward: Vec3; up: Vec3; yfov: number }[];
}

const angle = (a: Vec3, b: Vec3) => Math.atan2(length(cross(a, b)), dot(a, b));

describe.runIf(python || inCi)('a camera animated in Blender', () => {
  test('the bpy package (Blender 4.2+) is available', () => {
    expect(python, 'CI=true but no Python with bpy ≥ 4.2; .ci/run installs it (python3 -m venv /opt/optflowcam-bpy && pip install bpy)').not.toBeNull();
  });

  test('imports with its motion and its lens animation, and fits', () => {
    const dir = mkdtempSync(join(tmpdir(), 'optflowcam-bpy-'));
    try {
      const glb = join(dir, 'shot.glb');
      const expectedPath = join(dir, 'expected.json');
      const run = spawnSync(python!, [SCRIPT, '--', glb, expectedPath], { encoding: 'utf8', timeout: TIMEOUT_MS });
      const line = run.stdout.split('\n').find((l) => l.startsWith('BLENDER_EXPORT_RESULT '));
      expect(line, `${run.stdout.slice(-2000)}\n${run.stderr.slice(-2000)}`).toBeDefined();
      expect(JSON.parse(line!.slice('BLENDER_EXPORT_RESULT '.length)).ok, line).toBe(true);
      const expected = JSON.parse(readFileSync(expectedPath, 'utf8')) as Expected;

      const source = openRecording('shot.glb', new Uint8Array(readFileSync(glb)));
      expect(source.choices[0]).toMatch(/^Camera "Shot", animations .* together/);
      const rec = source.record(0);
      expect(rec.fps).toBe(expected.fps);
      let worstEye = 0;
      let worstAngle = 0;
      let worstFov = 0;
      const fovs = new Set<string>();
      for (const want of expected.frames) {
        const got = rec.frames.find((f) => Math.abs(f.time - want.time) < 1e-6);
        expect(got, `a recorded frame at ${want.time} s`).toBeDefined();
        worstEye = Math.max(worstEye, length(sub(got!.eye, want.eye)) / length(want.eye));
        worstAngle = Math.max(worstAngle, angle(got!.forward, want.forward), angle(got!.up, want.up));
        worstFov = Math.max(worstFov, Math.abs(got!.vfov - want.yfov));
        fovs.add(got!.vfov.toFixed(4));
      }
      console.log(`Blender ${expected.blender}: ${rec.frames.length} frames; worst eye ${worstEye.toExponential(2)} (relative), view/up ${worstAngle.toExponential(2)} rad, yfov ${worstFov.toExponential(2)} rad; ${fovs.size} distinct FOVs`);
      expect(worstEye).toBeLessThan(1e-6);
      expect(worstAngle).toBeLessThan(1e-5);
      expect(worstFov, 'the lens animation arrives as the yfov').toBeLessThan(1e-6);
      expect(fovs.size, 'the FOV changes over the shot').toBeGreaterThan(30);

      const poi = choosePoi(rec);
      const { document, fit } = fitRecording(core(), rec, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 });
      expect(parseDocument(document).ok).toBe(true);
      expect(fit.worst).toBeLessThanOrEqual(DEFAULT_FIT_TOLERANCE);
      console.log(`Blender shot: ${fit.keys.length} keyframes, worst deviation ${fit.worst.toExponential(2)}`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, TIMEOUT_MS);

  test('a five-key flight with roll (frames 1–121): every frame on the grid, imported, fitted and exported again in full', () => {
    const dir = mkdtempSync(join(tmpdir(), 'optflowcam-bpy-'));
    try {
      const glb = join(dir, 'flight.glb');
      const run = spawnSync(python!, [SCRIPT, '--', glb, join(dir, 'expected.json'), 'five'], { encoding: 'utf8', timeout: TIMEOUT_MS });
      const line = run.stdout.split('\n').find((l) => l.startsWith('BLENDER_EXPORT_RESULT '));
      expect(line, `${run.stdout.slice(-2000)}\n${run.stderr.slice(-2000)}`).toBeDefined();
      expect(JSON.parse(line!.slice('BLENDER_EXPORT_RESULT '.length)).ok, line).toBe(true);
      const rec = openRecording('flight.glb', new Uint8Array(readFileSync(glb))).record(0);
      expect(rec.frames).toHaveLength(121);
      rec.frames.forEach((f, i) => expect(f.time, `frame ${i + 1}`).toBe((i + 1) / 30));
      const poi = choosePoi(rec);
      const { document, fit } = fitRecording(core(), rec, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 });
      expect(parseDocument(document).ok).toBe(true);
      expect(fit.worst).toBeLessThanOrEqual(DEFAULT_FIT_TOLERANCE);
      const csv = parseBakedCsv(exportText(exportDocument(document, core(), 'csv')));
      if (!csv.ok) throw new Error(csv.message);
      expect(csv.frames, 'the re-export keeps the last frame').toHaveLength(121);
      console.log(`Blender five-key flight: ${fit.keys.length} keyframes (${(fit.keys.length / 5).toFixed(1)} per original key), worst deviation ${fit.worst.toExponential(2)}`);
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  }, TIMEOUT_MS);
});

function core() {
  return loadCoreSync(readFileSync(join(ROOT, 'web/headless/core/pkg/optflowcam_core_bg.wasm')));
}
