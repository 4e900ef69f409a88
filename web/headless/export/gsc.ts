/**
 * Gaia Sky camera path (`.gsc`) writer and reader.
 *
 * Format, as Gaia Sky's own `CameraPath` reads and writes it (see docs/formats.md for the
 * sources): a text file, one row per frame, values separated by commas (white space is also
 * accepted on read); lines starting with `#` are comments, except `#fps <n>`, which sets the
 * playback frame rate. Each row: `time_ms` (a Java `long`, milliseconds, integer), position
 * xyz, unit direction xyz, unit up xyz. Gaia Sky plays one row per frame.
 *
 * Units: positions are Gaia Sky *internal units*; by default 1 iu = 1e9 m, so the default
 * `unitScale` (scene units → iu) is 1e-9 for a scene in metres.
 *
 * Axes: Gaia Sky's internal frame is right-handed and Y-up like ours (X' = RA 90°, Y' =
 * north celestial pole, Z' = vernal equinox). Our scenes carry no celestial anchor, so the
 * mapping is the identity: our +Y ↦ north celestial pole, our +Z ↦ vernal equinox
 * direction, our +X ↦ RA 90°. Direction and up are unit vectors and are not scaled.
 */
import { cameraForward, cameraUp, poseAt, sampleParts } from './pose';
import type { Vec3 } from '../model/document';

/** Metres → Gaia Sky internal units (1 iu = 1e9 m, Gaia Sky's default). */
export const METRES_TO_GAIA_IU = 1e-9;
/**
 * Allowed `unitScale` range. Scaled positions stay finite (coordinates are at most a few
 * 1e30, so the product stays below 1e61) and meaningful (no underflow to zero).
 */
export const UNIT_SCALE_MIN = 1e-30;
export const UNIT_SCALE_MAX = 1e30;

export interface GscOptions {
  /** Scene units → Gaia Sky internal units. Default {@link METRES_TO_GAIA_IU}. */
  unitScale?: number;
  /** Added to every position after scaling, in internal units (e.g. to place the path near a body). */
  originIu?: Vec3;
  /** Time of the first row, ms since 1970 (Gaia Sky records `Date.getTime()`); default 0. */
  startEpochMs?: number;
  /** Written as the `#fps` line so Gaia Sky plays at the rate the path was baked at. */
  fps: number;
}

export const GSC_HEADER = '#time_ms,pos_x,pos_y,pos_z,dir_x,dir_y,dir_z,up_x,up_y,up_z';

export interface GscRow {
  timeMs: number;
  position: Vec3;
  direction: Vec3;
  up: Vec3;
}

/** One row per sample (the caller samples at frame times), in parts (see `sampleParts` in pose.ts). */
export function* gscParts(samples: Float64Array, options: GscOptions): Generator<string> {
  const scale = options.unitScale ?? METRES_TO_GAIA_IU;
  const origin = options.originIu ?? [0, 0, 0];
  const start = options.startEpochMs ?? 0;
  if (!(scale >= UNIT_SCALE_MIN && scale <= UNIT_SCALE_MAX)) throw new RangeError(`unitScale must be a positive number from ${UNIT_SCALE_MIN} to ${UNIT_SCALE_MAX}, got ${scale}`);
  if (!(options.fps > 0)) throw new RangeError(`fps must be > 0, got ${options.fps}`);
  const row = (i: number) => {
    const p = poseAt(samples, i);
    const pos = p.eye.map((c, k) => c * scale + origin[k]!);
    return `${[Math.round(start + p.time * 1000), ...pos, ...cameraForward(p.quaternion), ...cameraUp(p.quaternion)].join(',')}\n`;
  };
  yield `#fps ${options.fps}\n${GSC_HEADER}\n`;
  yield* sampleParts(samples, row);
}

/** {@link gscParts} as one string. */
export function writeGsc(samples: Float64Array, options: GscOptions): string {
  return [...gscParts(samples, options)].join('');
}

/** Reads a `.gsc` file as Gaia Sky does (comma or white-space separated; `#` comments). Never throws. */
export function parseGsc(text: string): { ok: true; fps?: number; rows: GscRow[] } | { ok: false; message: string } {
  const rows: GscRow[] = [];
  let fps: number | undefined;
  const lines = text.split(/\r?\n/);
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n]!.trim();
    if (line === '') continue;
    if (line.startsWith('#')) {
      if (line.startsWith('#fps')) fps = Number(line.split(/[\s,]+/)[1]);
      continue;
    }
    const tokens = line.split(/[\s,]+/);
    if (tokens.length < 10) return { ok: false, message: `line ${n + 1}: expected 10 values, got ${tokens.length}` };
    const values = tokens.slice(0, 10).map(Number);
    const v = (k: number): number => values[k]!;
    if (!Number.isInteger(v(0))) return { ok: false, message: `line ${n + 1}: time_ms "${tokens[0]!}" is not an integer` };
    const bad = values.findIndex((x) => !Number.isFinite(x));
    if (bad >= 0) return { ok: false, message: `line ${n + 1}, value ${bad + 1}: "${tokens[bad]}" is not a number` };
    rows.push({ timeMs: v(0), position: [v(1), v(2), v(3)], direction: [v(4), v(5), v(6)], up: [v(7), v(8), v(9)] });
  }
  return { ok: true, fps, rows };
}
