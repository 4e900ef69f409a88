/**
 * Baked cameras: one fully resolved camera per frame, as JSON or CSV, for tools that want
 * poses rather than keyframes (compositing, scripting, other renderers).
 *
 * Conventions: world right-handed, Y up, scene units (metres for the solar scene); time in
 * seconds; `frame = round(time·fps)`; `up` is the camera's local +Y in world space (derived
 * from the quaternion, so it is exactly orthogonal to the view direction); `quaternion` is
 * the three.js / glTF camera rotation `(x, y, z, w)` (camera looks down local −Z);
 * `vfovDeg` is the vertical field of view in degrees.
 *
 * Numbers are written with JavaScript's shortest round-trip formatting (the one JSON uses),
 * '.' as the decimal separator, so every f64 survives a write → parse round trip exactly.
 *
 * Size: the writers produce the file in parts of a thousand frames
 * (`bakedCsvParts`, `bakedJsonParts`; see `sampleParts` in pose.ts), so a long path is never one giant string (a string
 * over ~512 MB cannot exist) and the command line streams it to disk; `writeBakedCsv` /
 * `writeBakedJson` join the parts for small paths and tests.
 */
import { cameraUp, degrees, frameOf, poseAt, sampleCount, sampleParts, type Quat } from './pose';
import type { Vec3 } from '../model/document';
import { errorMessage } from '../model/errors';

export const BAKED_FORMAT = 'optflowcam-baked-camera';
export const BAKED_VERSION = 1;

export interface BakedFrame {
  frame: number;
  /** Seconds. */
  time: number;
  eye: Vec3;
  poi: Vec3;
  /** Camera local +Y in world space (unit). */
  up: Vec3;
  /** three.js / glTF camera rotation, `(x, y, z, w)`. */
  quaternion: Quat;
  /** Vertical field of view, degrees. */
  vfovDeg: number;
}

/** The JSON document written by {@link writeBakedJson}. */
export interface BakedCameraPath {
  format: typeof BAKED_FORMAT;
  version: typeof BAKED_VERSION;
  fps: number;
  conventions: string;
  frames: BakedFrame[];
}

export type BakedParseResult = { ok: true; path: BakedCameraPath } | { ok: false; message: string };

const CONVENTIONS =
  'right-handed, Y up, scene units; time in seconds; frame = round(time*fps); ' +
  'quaternion (x,y,z,w) of a camera looking down local -Z with local +Y up; up = local +Y in world; vfovDeg vertical, degrees';

/** Sample `i` as a baked frame. `fps` only numbers the frame. */
function bakeSample(samples: Float64Array, i: number, fps: number): BakedFrame {
  const p = poseAt(samples, i);
  return { frame: frameOf(p.time, fps), time: p.time, eye: p.eye, poi: p.poi, up: cameraUp(p.quaternion), quaternion: p.quaternion, vfovDeg: degrees(p.vfovRad) };
}

function checkFps(fps: number): void {
  if (!(fps > 0)) throw new RangeError(`fps must be > 0, got ${fps}`);
}

/** One baked frame per sample. `fps` only numbers the frames. */
export function bakeSamples(samples: Float64Array, fps: number): BakedFrame[] {
  checkFps(fps);
  return Array.from({ length: sampleCount(samples) }, (_, i) => bakeSample(samples, i, fps));
}

export function bakedPath(samples: Float64Array, fps: number): BakedCameraPath {
  return { format: BAKED_FORMAT, version: BAKED_VERSION, fps, conventions: CONVENTIONS, frames: bakeSamples(samples, fps) };
}

/**
 * The baked JSON document in parts; their concatenation is exactly
 * `JSON.stringify(bakedPath(samples, fps), null, 1) + '\n'`.
 */
export function* bakedJsonParts(samples: Float64Array, fps: number): Generator<string> {
  checkFps(fps);
  const head = JSON.stringify({ format: BAKED_FORMAT, version: BAKED_VERSION, fps, conventions: CONVENTIONS, frames: [] }, null, 1);
  const n = sampleCount(samples);
  if (n === 0) {
    yield `${head}\n`;
    return;
  }
  // Each frame as JSON.stringify writes it at depth 2 of the document (indent 1 per level).
  const frame = (i: number) => `${i === 0 ? '' : ','}\n  ${JSON.stringify(bakeSample(samples, i, fps), null, 1).replace(/\n/g, '\n  ')}`;
  yield `${head.slice(0, -'[]\n}'.length)}[`;
  yield* sampleParts(samples, frame);
  yield '\n ]\n}\n';
}

export function writeBakedJson(samples: Float64Array, fps: number): string {
  return [...bakedJsonParts(samples, fps)].join('');
}

/** CSV columns, in order. */
export const CSV_COLUMNS = [
  'frame', 'time', 'eye_x', 'eye_y', 'eye_z', 'poi_x', 'poi_y', 'poi_z',
  'up_x', 'up_y', 'up_z', 'qx', 'qy', 'qz', 'qw', 'vfov_deg',
] as const;

function frameRow(f: BakedFrame): number[] {
  return [f.frame, f.time, ...f.eye, ...f.poi, ...f.up, ...f.quaternion, f.vfovDeg];
}

/** Header row plus one row per frame, in parts; `\n` line ends; numbers via `String(n)`. */
export function* bakedCsvParts(samples: Float64Array, fps: number): Generator<string> {
  checkFps(fps);
  yield `${CSV_COLUMNS.join(',')}\n`;
  yield* sampleParts(samples, (i) => `${frameRow(bakeSample(samples, i, fps)).join(',')}\n`);
}

/** {@link bakedCsvParts} as one string. */
export function writeBakedCsv(samples: Float64Array, fps: number): string {
  return [...bakedCsvParts(samples, fps)].join('');
}

function frameFromRow(row: number[]): BakedFrame {
  const v = (k: number): number => row[k]!;
  return {
    frame: v(0), time: v(1),
    eye: [v(2), v(3), v(4)], poi: [v(5), v(6), v(7)], up: [v(8), v(9), v(10)],
    quaternion: [v(11), v(12), v(13), v(14)], vfovDeg: v(15),
  };
}

/** Parses {@link writeBakedCsv} output. Never throws. */
export function parseBakedCsv(text: string): { ok: true; frames: BakedFrame[] } | { ok: false; message: string } {
  const lines = text.split(/\r?\n/).filter((l) => l.trim() !== '');
  if (lines.length === 0) return { ok: false, message: 'CSV is empty' };
  if (lines[0]!.trim() !== CSV_COLUMNS.join(',')) {
    return { ok: false, message: `CSV header must be "${CSV_COLUMNS.join(',')}"` };
  }
  const frames: BakedFrame[] = [];
  for (let r = 1; r < lines.length; r++) {
    const cells = lines[r]!.split(',');
    if (cells.length !== CSV_COLUMNS.length) {
      return { ok: false, message: `CSV row ${r}: expected ${CSV_COLUMNS.length} values, got ${cells.length}` };
    }
    const values = cells.map(Number);
    const bad = values.findIndex((x, i) => !Number.isFinite(x) || cells[i]!.trim() === '');
    if (bad >= 0) return { ok: false, message: `CSV row ${r}, column ${CSV_COLUMNS[bad]}: "${cells[bad]}" is not a number` };
    frames.push(frameFromRow(values));
  }
  return { ok: true, frames };
}

const isNum = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);
const isVec = (x: unknown, n: number): boolean => Array.isArray(x) && x.length === n && x.every(isNum);

function frameIssue(f: unknown): string | undefined {
  if (typeof f !== 'object' || f === null) return 'is not an object';
  const o = f as Record<string, unknown>;
  for (const k of ['frame', 'time', 'vfovDeg']) if (!isNum(o[k])) return `.${k} must be a finite number`;
  for (const k of ['eye', 'poi', 'up']) if (!isVec(o[k], 3)) return `.${k} must be 3 finite numbers`;
  if (!isVec(o.quaternion, 4)) return '.quaternion must be 4 finite numbers';
  return undefined;
}

/** Parses {@link writeBakedJson} output. Never throws. */
export function parseBakedJson(text: string): BakedParseResult {
  let data: unknown;
  try {
    data = JSON.parse(text);
  } catch (e) {
    return { ok: false, message: `not JSON: ${errorMessage(e)}` };
  }
  const o = data as Record<string, unknown>;
  if (typeof o !== 'object' || o === null || o.format !== BAKED_FORMAT) return { ok: false, message: `format must be "${BAKED_FORMAT}"` };
  if (o.version !== BAKED_VERSION) return { ok: false, message: `version must be ${BAKED_VERSION}` };
  if (!isNum(o.fps) || o.fps <= 0) return { ok: false, message: 'fps must be a positive number' };
  if (!Array.isArray(o.frames)) return { ok: false, message: 'frames must be an array' };
  for (let i = 0; i < o.frames.length; i++) {
    const issue = frameIssue(o.frames[i]);
    if (issue) return { ok: false, message: `frames[${i}]${issue.startsWith('.') ? '' : ' '}${issue}` };
  }
  return { ok: true, path: data as BakedCameraPath };
}
