/**
 * A Gaia Sky camera path (`.gsc`, read by web/headless/export/gsc.ts's `parseGsc`, as Gaia Sky reads
 * it) as a recording. Gaia Sky plays one row per frame, so with a `#fps` line row `i` is at
 * `i / fps` seconds; without one the rows' `time_ms` give the times (from 0) and their median
 * spacing the rate. Positions are internal units: scene units = iu / `unitScale` (default
 * 1 iu = 10⁹ m, the exporter's `METRES_TO_GAIA_IU`). The file has no field of view.
 */
import { METRES_TO_GAIA_IU, parseGsc } from '../export/gsc';
import { ImportError, rateOf, type RecordedFrame, type Recording } from './recording';
import { orthonormalView, scale } from './vec';

export interface GscImportOptions {
  /** Scene units → Gaia Sky internal units, as in the exporter; default 1e-9 (metres). */
  unitScale?: number;
  /** The field of view to assume, vertical degrees. */
  fovDeg: number;
}

export function recordGsc(text: string, name: string, options: GscImportOptions): Recording {
  const parsed = parseGsc(text);
  if (!parsed.ok) throw new ImportError(parsed.message);
  const rows = parsed.rows;
  if (rows.length < 2) throw new ImportError(`the camera path has ${rows.length} row${rows.length === 1 ? '' : 's'}; a path needs at least 2`);
  const unitScale = options.unitScale ?? METRES_TO_GAIA_IU;
  if (!(unitScale > 0 && Number.isFinite(unitScale))) throw new ImportError(`the unit scale must be a positive number, got ${unitScale}`);
  const notes: string[] = [];
  const fromFile = parsed.fps !== undefined && parsed.fps > 0 && Number.isFinite(parsed.fps) ? parsed.fps : undefined;
  const times = fromFile !== undefined
    ? rows.map((_, i) => i / fromFile)
    : rows.map((r) => (r.timeMs - rows[0]!.timeMs) / 1000);
  const fps = fromFile ?? rateOf(times);
  if (fps === null) throw new ImportError('the rows all have the same time_ms and the file has no #fps line');
  notes.push(fromFile !== undefined
    ? `Gaia Sky plays one row per frame: ${rows.length} rows at ${fromFile} fps (from the #fps line).`
    : `No #fps line: times from time_ms, ${fps.toFixed(2)} rows per second.`);
  notes.push(`Positions in Gaia Sky internal units, 1 iu = ${1 / unitScale} scene units.`);
  notes.push(`The file has no field of view; assumed ${options.fovDeg}° vertical.`);
  const vfov = (options.fovDeg * Math.PI) / 180;
  const frames: RecordedFrame[] = rows.map((r, i) => {
    const view = orthonormalView(r.direction, r.up);
    if (!view) throw new ImportError(`row ${i + 1}: the direction is zero or parallel to up`);
    return { time: times[i]!, eye: scale(r.position, 1 / unitScale), ...view, vfov };
  });
  for (let i = 1; i < frames.length; i++) {
    if (!(frames[i]!.time > frames[i - 1]!.time)) throw new ImportError(`row ${i + 1}: time_ms does not increase`);
  }
  return { format: 'gsc', name, frames, fps, fovFromFile: false, notes };
}
