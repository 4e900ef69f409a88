/**
 * Test-only: capture cameras written by COLMAP's own writers (pycolmap 4.2.1, a venv that
 * .ci/run installs at /opt/optflowcam-pycolmap), through e2e/export-clients/colmap_capture.py.
 * `findPycolmap()` is null when no Python with pycolmap is found; tests then fail in CI
 * (CI=true) and are skipped with a message otherwise.
 */
import { spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Vec3 } from '../../model/document';
import type { RecordingFile } from '../openRecording';

const ROOT = fileURLToPath(new URL('../../../../', import.meta.url));
const SCRIPT = join(ROOT, 'e2e/export-clients/colmap_capture.py');

export const inCi = process.env.CI === 'true' || process.env.CI === '1';

/** A Python with pycolmap 4: OPTFLOWCAM_PYCOLMAP_PYTHON, /opt/optflowcam-pycolmap or the repository's .venv-pycolmap. */
export function findPycolmap(): string | null {
  const candidates = [process.env.OPTFLOWCAM_PYCOLMAP_PYTHON, '/opt/optflowcam-pycolmap/bin/python', join(ROOT, '.venv-pycolmap/bin/python')].filter((p): p is string => !!p);
  for (const python of candidates) {
    if (!existsSync(python)) continue;
    const probe = spawnSync(python, ['-c', 'import pycolmap, sys; sys.exit(0 if int(pycolmap.__version__.split(".")[0]) >= 4 else 3)'], { encoding: 'utf8', timeout: 60_000 });
    if (probe.status === 0) return python;
  }
  return null;
}

export interface CaptureSpec {
  camera: { model: string; width: number; height: number; params: number[] };
  images: { name: string; eye: Vec3; target: Vec3; up: Vec3 }[];
  rig?: boolean;
}

export interface WrittenCapture {
  dir: string;
  /** The text model's files (text/…), the binary model's (binary/…), transforms.json. */
  text: RecordingFile[];
  binary: RecordingFile[];
  transforms: RecordingFile;
  /** What colmap_capture.py checked with COLMAP's projection. */
  checks: { name: string; centre_ok: boolean; above_is_up: boolean; right_is_right: boolean }[];
  files: string[];
}

function folder(dir: string, name: string): RecordingFile[] {
  return readdirSync(join(dir, name)).map((f) => ({ path: `${name}/${f}`, bytes: new Uint8Array(readFileSync(join(dir, name, f))) }));
}

/** Writes `spec` with pycolmap (write_text, write_binary) and nerfstudio's transforms.json layout. Throws when the script fails. */
export function writeCapture(python: string, spec: CaptureSpec): WrittenCapture {
  const dir = mkdtempSync(join(tmpdir(), 'optflowcam-colmap-'));
  writeFileSync(join(dir, 'spec.json'), JSON.stringify(spec));
  const run = spawnSync(python, [SCRIPT, join(dir, 'spec.json'), dir], { encoding: 'utf8', timeout: 120_000 });
  const line = run.stdout.split('\n').find((l) => l.startsWith('COLMAP_CAPTURE_RESULT '));
  if (run.status !== 0 || !line) throw new Error(`colmap_capture.py failed (${run.status}): ${run.stderr}${run.stdout}`);
  const result = JSON.parse(line.slice('COLMAP_CAPTURE_RESULT '.length));
  return {
    dir, text: folder(dir, 'text'), binary: folder(dir, 'binary'),
    transforms: { path: 'transforms.json', bytes: new Uint8Array(readFileSync(join(dir, 'transforms.json'))) },
    checks: result.checks, files: result.files,
  };
}

/** `n` cameras on a circle of `radius` at `height` around the origin, looking at it; optional jitter (deterministic). */
export function orbitSpec(n: number, options: { radius?: number; height?: number; jitter?: { position: number; angleDeg: number }; seed?: number; turns?: number } = {}): CaptureSpec {
  const radius = options.radius ?? 4;
  const height = options.height ?? 1;
  const turns = options.turns ?? 1;
  let seed = options.seed ?? 12345;
  // A small LCG, so the jittered orbit is the same on every run.
  const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648) * 2 - 1;
  const images = Array.from({ length: n }, (_, i) => {
    const a = (2 * Math.PI * turns * i) / n;
    const j = options.jitter;
    const eye: Vec3 = [radius * Math.cos(a), height, radius * Math.sin(a)];
    const target: Vec3 = [0, 0, 0];
    if (j) {
      for (let k = 0; k < 3; k++) eye[k] = eye[k]! + j.position * random();
      // An aim off by about angleDeg: move the target sideways by distance·tan(angle).
      const d = Math.hypot(...eye) * Math.tan((j.angleDeg * Math.PI) / 180);
      for (let k = 0; k < 3; k++) target[k] = target[k]! + d * random();
    }
    return { name: `frame_${String(i + 1).padStart(5, '0')}.jpg`, eye, target, up: [0, 1, 0] as Vec3 };
  });
  return { camera: { model: 'PINHOLE', width: 1920, height: 1080, params: [1500, 1500, 960, 540] }, images };
}
