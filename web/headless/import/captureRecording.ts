/**
 * The cameras a capture was made from (a COLMAP model, nerfstudio's transforms.json) as a
 * recording: one frame per image, **ordered by image name** (numbers inside names compare as
 * numbers, so `img2` comes before `img10`, and zero-padded names sort as written), image *i*
 * at *i* / fps seconds (a capture has no times; `fps` defaults to 30).
 *
 * Axis conventions, each converted once here into the recording's (web/headless/import/recording.ts:
 * unit `forward` = view direction, unit `up`):
 * - COLMAP (OpenCV camera: x right, y **down**, looking down **+z**), pose world-to-camera
 *   `x_cam = R·x_world + t`: eye = −Rᵀt, forward = Rᵀ(0, 0, 1) (R's third row), up = −Rᵀ(0, 1, 0)
 *   (minus R's second row).
 * - nerfstudio / OpenGL (x right, y **up**, looking down **−z**), pose camera-to-world `[R | e]`:
 *   eye = e, forward = −(R's third column), up = R's second column.
 * World coordinates are the capture's own numbers (no axis swap): a splat or point cloud
 * trained from the same capture lies in the same world.
 */
import type { Vec3 } from '../model/document';
import { ImportError, type Recording, type RecordingFormat } from './recording';
import { orthonormalView, scale } from './vec';

/** Frames per second of a capture without times (`--fps`, the dialog's field). */
export const DEFAULT_CAPTURE_FPS = 30;

/**
 * Default fitting tolerance for a capture's cameras, metric units (web/headless/core/fit.ts):
 * about 19 px on a 1920-px-wide frame. A hand-held capture jitters by far more than the
 * recordings' default (0.48 px): an aim off by 0.3° at a 65° horizontal FOV moves the image
 * by 0.3/65 ≈ 4.6e-3 of its width, 1 cm at 4 m by about 2e-3. A path within 1e-2 of every
 * raw pose can be smooth (captureFit.ts fits the smoothed poses): capture.test.ts measures
 * 300 poses of an orbit jittered by ±1 cm and ±0.3° → 7 keyframes at 1e-2, where 5e-3 is
 * below the jitter itself (174 keyframes that follow it). The dialog shows the departure
 * and lets the user tighten it.
 */
export const CAPTURE_FIT_TOLERANCE = 1e-2;

/** One capture camera: where it was, where it looked, what it saw. */
export interface CaptureCamera {
  name: string;
  eye: Vec3;
  forward: Vec3;
  up: Vec3;
  /** Vertical FOV, radians. */
  vfov: number;
  /** Image width / height. */
  aspect: number;
}

/** A 3×3 rotation as rows. */
export type Rows3 = readonly [Vec3, Vec3, Vec3];

/** The rotation of the unit quaternion (w, x, y, z) (normalised first), as rows. */
export function rotationOfWxyz(q: readonly [number, number, number, number]): Rows3 {
  const n = Math.hypot(q[0], q[1], q[2], q[3]);
  if (!(n > 0 && Number.isFinite(n))) throw new ImportError(`the rotation quaternion (${q.join(', ')}) is zero or not finite`);
  const [w, x, y, z] = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
  return [
    [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
    [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
    [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
  ];
}

/** Eye, forward and up of an OpenCV world-to-camera pose (COLMAP `qvec`, `tvec`). */
export function fromOpenCvWorldToCamera(r: Rows3, t: Vec3): { eye: Vec3; forward: Vec3; up: Vec3 } {
  const [r0, r1, r2] = r;
  const eye: Vec3 = [
    -(r0[0] * t[0] + r1[0] * t[1] + r2[0] * t[2]),
    -(r0[1] * t[0] + r1[1] * t[1] + r2[1] * t[2]),
    -(r0[2] * t[0] + r1[2] * t[1] + r2[2] * t[2]),
  ];
  return { eye, forward: [...r2], up: scale(r1, -1) };
}

/** Eye, forward and up of an OpenGL camera-to-world matrix given as 3 or 4 rows of 4 (nerfstudio). */
export function fromOpenGlCameraToWorld(rows: readonly (readonly number[])[]): { eye: Vec3; forward: Vec3; up: Vec3 } {
  const col = (c: number): Vec3 => [rows[0]![c]!, rows[1]![c]!, rows[2]![c]!];
  return { eye: col(3), forward: scale(col(2), -1), up: col(1) };
}

const byName = new Intl.Collator('en', { numeric: true });

export interface CaptureRecordingOptions {
  format: RecordingFormat;
  /** What was captured, for messages (the model's folder, the file's name). */
  name: string;
  /** Frames per second (image i at i / fps). */
  fps?: number;
  /** Sentences about the source (which files, the FOV's origin), placed first among the notes. */
  notes: string[];
}

/** Orders `cameras` by name, times them at i / fps and checks every view. */
export function captureRecording(cameras: readonly CaptureCamera[], options: CaptureRecordingOptions): Recording {
  const fps = options.fps ?? DEFAULT_CAPTURE_FPS;
  if (!(fps > 0 && Number.isFinite(fps))) throw new ImportError(`the frame rate must be a positive number, got ${fps}`);
  if (cameras.length < 2) throw new ImportError(`the capture has ${cameras.length} camera${cameras.length === 1 ? '' : 's'}; a path needs at least 2`);
  const ordered = [...cameras].sort((a, b) => byName.compare(a.name, b.name));
  const frames = ordered.map((c, i) => {
    const view = orthonormalView(c.forward, c.up);
    if (!view || !c.eye.every(Number.isFinite)) throw new ImportError(`image "${c.name}": its pose is not a rotation with a position`);
    if (!(c.vfov > 0 && c.vfov < Math.PI)) throw new ImportError(`image "${c.name}": the field of view ${(c.vfov * 180) / Math.PI}° is outside (0°, 180°)`);
    return { time: i / fps, eye: c.eye, ...view, vfov: c.vfov, image: c.name };
  });
  const aspects = [...new Set(ordered.map((c) => Number(c.aspect.toFixed(4))))];
  const fovs = ordered.map((c) => (c.vfov * 180) / Math.PI);
  const lo = Math.min(...fovs);
  const hi = Math.max(...fovs);
  const notes = [
    ...options.notes,
    `${frames.length} images ordered by name (${ordered[0]!.name} … ${ordered[ordered.length - 1]!.name}); the capture has no times, so image i is at i / ${fps} s.`,
    hi - lo < 1e-6 ? `Vertical FOV ${lo.toFixed(2)}°.` : `Vertical FOV ${lo.toFixed(2)}°–${hi.toFixed(2)}° (per image, from its camera).`,
  ];
  if (aspects.length > 1) notes.push(`The images have ${aspects.length} aspect ratios; the document takes the first image's, ${aspects[0]}.`);
  return { format: options.format, name: options.name, frames, fps, aspect: ordered[0]!.aspect, fovFromFile: true, notes };
}
