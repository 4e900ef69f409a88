/**
 * nerfstudio's `transforms.json` (as its dataparser, nerfstudio/data/dataparsers/
 * nerfstudio_dataparser.py, reads it; also the original NeRF "synthetic" files): per frame a
 * `file_path` and a camera-to-world `transform_matrix` (4×4 rows, OpenGL camera: x right, y up,
 * looking down −z), intrinsics `fl_x`, `fl_y`, `w`, `h` at the top level or per frame, or only
 * `camera_angle_x` (the horizontal FOV, radians). Frames are ordered by `file_path` as the
 * dataparser orders them (by name), image *i* at *i* / fps.
 *
 * The poses are in the file's coordinates ("saved" coordinates in nerfstudio's words). A model
 * trained by nerfstudio works in its dataparser's coordinates (oriented, centred, scaled; its
 * `dataparser_transforms.json`), and so do its exports and its camera_path.json.
 */
import { pinholeView } from './cameraIntrinsics';
import { captureRecording, fromOpenGlCameraToWorld, type CaptureCamera } from './captureRecording';
import { ImportError, type Recording } from './recording';

type Json = Record<string, unknown>;

const isObject = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

/** True when `value` (parsed JSON) looks like a transforms.json: `frames` with `transform_matrix`. */
export function isTransformsJson(value: unknown): boolean {
  return isObject(value) && Array.isArray(value.frames) && value.frames.some((f) => isObject(f) && 'transform_matrix' in f);
}

function matrixRows(m: unknown, what: string): number[][] {
  const ok = Array.isArray(m) && (m.length === 3 || m.length === 4) &&
    m.every((row) => Array.isArray(row) && row.length === 4 && row.every((v) => typeof v === 'number' && Number.isFinite(v)));
  if (!ok) throw new ImportError(`${what}: transform_matrix must be 4 rows of 4 numbers`);
  return m as number[][];
}

function num(o: Json, key: string): number | undefined {
  const v = o[key];
  return typeof v === 'number' && Number.isFinite(v) ? v : undefined;
}

/** Reads a parsed transforms.json. */
export function recordTransforms(meta: unknown, name: string, fps?: number): Recording {
  if (!isTransformsJson(meta)) throw new ImportError('a transforms.json needs "frames" with a "transform_matrix" each');
  const top = meta as Json;
  const frames = top.frames as unknown[];
  let assumedSquare = false;
  const cameras: CaptureCamera[] = frames.map((f, i) => {
    const what = `frame ${i + 1}`;
    if (!isObject(f)) throw new ImportError(`${what} is not an object`);
    const pick = (key: string) => num(f, key) ?? num(top, key);
    const w = pick('w');
    const h = pick('h');
    const fy = pick('fl_y') ?? pick('fl_x');
    let view: { vfov: number; aspect: number };
    if (fy !== undefined && w !== undefined && h !== undefined) {
      view = pinholeView(fy, w, h, what);
    } else {
      const hfov = pick('camera_angle_x');
      if (hfov === undefined) throw new ImportError(`${what}: no intrinsics (fl_y or fl_x with w and h, or camera_angle_x)`);
      if (!(hfov > 0 && hfov < Math.PI)) throw new ImportError(`${what}: camera_angle_x ${hfov} is outside (0, π)`);
      const aspect = w !== undefined && h !== undefined && w > 0 && h > 0 ? w / h : ((assumedSquare = true), 1);
      view = { vfov: 2 * Math.atan(Math.tan(hfov / 2) / aspect), aspect };
    }
    const file = typeof f.file_path === 'string' ? f.file_path : `frame ${String(i + 1).padStart(6, '0')}`;
    return { name: file, ...fromOpenGlCameraToWorld(matrixRows(f.transform_matrix, what)), ...view };
  });
  const model = typeof top.camera_model === 'string' ? top.camera_model : 'a pinhole';
  const notes = [
    `nerfstudio transforms.json: ${cameras.length} frames, ${model} camera; poses in the file's coordinates (not the dataparser's).`,
    ...(assumedSquare ? ['The file gives camera_angle_x without w and h: square images assumed.'] : []),
    ...(/FISHEYE/i.test(model) ? [`${model} is a fisheye model: the FOV is that of the pinhole with its focal length.`] : []),
  ];
  return captureRecording(cameras, { format: 'transforms', name, fps, notes });
}
