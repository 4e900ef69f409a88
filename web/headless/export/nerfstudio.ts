/**
 * nerfstudio's `camera_path.json`, written as its viewer writes it (nerfstudio/viewer/
 * render_panel.py, "Generate Command") and read as `ns-render camera-path` reads it
 * (nerfstudio/cameras/camera_paths.py `get_path_from_json`, scripts/render.py):
 *
 * ```jsonc
 * { "camera_type": "perspective", "render_width": 1920, "render_height": 1080,
 *   "fps": 30, "seconds": 4.0,              // ns-render plays len(camera_path) / seconds frames per second
 *   "is_cycle": false, "smoothness_value": 0, "default_fov": 50, "default_transition_sec": 2,
 *   "keyframes": [ { "matrix": [16], "fov": 50, "aspect": 1.777,
 *                    "override_transition_enabled": true, "override_transition_sec": 2 } ],
 *   "camera_path": [ { "camera_to_world": [16], "fov": 50, "aspect": 1.777 } ] }
 * ```
 *
 * Conventions: `camera_to_world` and `matrix` are 4×4 camera-to-world matrices flattened row
 * by row (numpy's `flatten()`), for nerfstudio's OpenGL camera: columns x = screen right,
 * y = up, z = **backwards** (the camera looks down −z), the fourth column the eye. That is
 * exactly the rotation of the three.js camera quaternion of our samples. `fov` is the
 * **vertical** FOV in degrees (ns-render: `focal = 0.5·render_height / tan(fov/2)`), `aspect`
 * width / height. A keyframe's `override_transition_sec` is the time from the previous
 * keyframe to it (the first keyframe's is disabled). ns-render renders `camera_path` (our path,
 * one camera per exported frame); the keyframes are for nerfstudio's viewer ("Load Path"),
 * which interpolates them its own way. Coordinates are the world's numbers: to render on a
 * nerfstudio model they must be in its dataparser's coordinates, as its exported splat is.
 */
import type { Vec3 } from '../model/document';
import { errorMessage } from '../model/errors';
import { degrees, poseAt, sampleCount, sampleParts, type Quat } from './pose';

/** Default output height when a caller names none (render_width follows from the aspect). */
export const DEFAULT_RENDER_HEIGHT = 1080;

export interface NerfstudioFrame {
  camera_to_world: number[];
  fov: number;
  aspect: number;
}

export interface NerfstudioKeyframe {
  matrix: number[];
  fov: number;
  aspect: number;
  override_transition_enabled: boolean;
  override_transition_sec: number | null;
}

export interface NerfstudioCameraPath {
  camera_type: string;
  render_width: number;
  render_height: number;
  fps: number;
  seconds: number;
  is_cycle: boolean;
  smoothness_value: number;
  default_fov: number;
  default_transition_sec: number;
  keyframes: NerfstudioKeyframe[];
  camera_path: NerfstudioFrame[];
}

/** One of our keyframes for nerfstudio's `keyframes`: the camera at a playback time. */
export interface NerfstudioKeyInput {
  /** Playback time, seconds. */
  time: number;
  eye: Vec3;
  /** Unit view direction. */
  forward: Vec3;
  /** Up (any length, not parallel to forward). */
  up: Vec3;
  /** Vertical FOV, degrees. */
  fovDeg: number;
}

export interface NerfstudioOptions {
  fps: number;
  aspect: number;
  renderHeight?: number;
  keys: readonly NerfstudioKeyInput[];
}

/** The row-major 4×4 of rotation columns (x, y, z) and position `e`. */
function flatMatrix(x: Vec3, y: Vec3, z: Vec3, e: Vec3): number[] {
  return [x[0], y[0], z[0], e[0], x[1], y[1], z[1], e[1], x[2], y[2], z[2], e[2], 0, 0, 0, 1];
}

/** Camera-to-world (OpenGL camera) of a three.js camera quaternion (x, y, z, w) at `eye`, flattened row by row. */
export function cameraToWorld(q: Quat, eye: Vec3): number[] {
  const [x, y, z, w] = q;
  const col0: Vec3 = [1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)];
  const col1: Vec3 = [2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)];
  const col2: Vec3 = [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)];
  return flatMatrix(col0, col1, col2, eye);
}

function keyMatrix(k: NerfstudioKeyInput): number[] {
  const [fx, fy, fz] = k.forward;
  const d = k.up[0] * fx + k.up[1] * fy + k.up[2] * fz;
  const u: Vec3 = [k.up[0] - d * fx, k.up[1] - d * fy, k.up[2] - d * fz];
  const n = Math.hypot(...u);
  const up: Vec3 = [u[0] / n, u[1] / n, u[2] / n];
  const right: Vec3 = [fy * up[2] - fz * up[1], fz * up[0] - fx * up[2], fx * up[1] - fy * up[0]];
  return flatMatrix(right, up, [-fx, -fy, -fz], k.eye);
}

function checkOptions(o: NerfstudioOptions): { width: number; height: number } {
  if (!(o.fps > 0 && Number.isFinite(o.fps))) throw new RangeError(`fps must be > 0, got ${o.fps}`);
  if (!(o.aspect > 0 && Number.isFinite(o.aspect))) throw new RangeError(`aspect must be > 0, got ${o.aspect}`);
  const height = o.renderHeight ?? DEFAULT_RENDER_HEIGHT;
  if (!(Number.isInteger(height) && height >= 2 && height <= 16384)) throw new RangeError(`the render height must be a whole number of pixels from 2 to 16384, got ${height}`);
  // An even width, as video encoders want.
  return { width: Math.max(2, 2 * Math.round((height * o.aspect) / 2)), height };
}

/** The document's head (everything but `camera_path`), for the samples and options given. */
function head(samples: Float64Array, o: NerfstudioOptions): Omit<NerfstudioCameraPath, 'camera_path'> {
  const { width, height } = checkOptions(o);
  const n = sampleCount(samples);
  const transitions = o.keys.slice(1).map((k, i) => k.time - o.keys[i]!.time);
  const defaultTransition = transitions.length > 0 ? transitions.reduce((a, b) => a + b, 0) / transitions.length : 1;
  // The first keyframe has no transition (it would be the loop's): disabled, with the default
  // as its value (nerfstudio writes null there; a number keeps every value of the file finite).
  const keyframes = o.keys.map((k, i) => ({
    matrix: keyMatrix(k), fov: k.fovDeg, aspect: o.aspect,
    override_transition_enabled: i > 0, override_transition_sec: i > 0 ? transitions[i - 1]! : defaultTransition,
  }));
  return {
    camera_type: 'perspective', render_width: width, render_height: height, fps: o.fps, seconds: n / o.fps,
    is_cycle: false, smoothness_value: 0, default_fov: o.keys[0]?.fovDeg ?? (n > 0 ? degrees(poseAt(samples, 0).vfovRad) : 50),
    default_transition_sec: defaultTransition,
    keyframes,
  };
}

/** The file in parts of a thousand frames; their concatenation is `JSON.stringify(path, null, 1) + '\n'`. */
export function* nerfstudioParts(samples: Float64Array, options: NerfstudioOptions): Generator<string> {
  const top = JSON.stringify({ ...head(samples, options), camera_path: [] }, null, 1);
  const n = sampleCount(samples);
  if (n === 0) return yield `${top}\n`;
  const frame = (i: number) => {
    const p = poseAt(samples, i);
    const entry: NerfstudioFrame = { camera_to_world: cameraToWorld(p.quaternion, p.eye), fov: degrees(p.vfovRad), aspect: options.aspect };
    return `${i === 0 ? '' : ','}\n  ${JSON.stringify(entry, null, 1).replace(/\n/g, '\n  ')}`;
  };
  yield `${top.slice(0, -'[]\n}'.length)}[`;
  yield* sampleParts(samples, frame);
  yield '\n ]\n}\n';
}

export type NerfstudioParseResult = { ok: true; path: NerfstudioCameraPath } | { ok: false; message: string };

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const finite = (v: unknown): v is number => typeof v === 'number' && Number.isFinite(v);

/** True when `value` (parsed JSON) looks like a camera_path.json: a `camera_path` list and render size. */
export function isNerfstudioCameraPath(value: unknown): boolean {
  return isObject(value) && Array.isArray(value.camera_path) && 'render_height' in value;
}

function matrix16(v: unknown, what: string): number[] {
  if (!(Array.isArray(v) && v.length === 16 && v.every(finite))) throw new Error(`${what} must be 16 numbers (a 4×4 matrix row by row)`);
  return v;
}

function parsePath(o: unknown): NerfstudioCameraPath {
  if (!isNerfstudioCameraPath(o)) throw new Error('a nerfstudio camera path needs "camera_path" and "render_height"');
  const p = o as Record<string, unknown>;
  const positive = (key: string, fallback?: number) => {
    const v = p[key] ?? fallback;
    if (!(finite(v) && v > 0)) throw new Error(`"${key}" must be a positive number`);
    return v;
  };
  const height = positive('render_height');
  const width = positive('render_width');
  const frames = (p.camera_path as unknown[]).map((f, i) => {
    const what = `camera_path[${i}]`;
    if (!isObject(f)) throw new Error(`${what} is not an object`);
    if (!finite(f.fov)) throw new Error(`${what}.fov must be a number (vertical degrees)`);
    return { camera_to_world: matrix16(f.camera_to_world, `${what}.camera_to_world`), fov: f.fov, aspect: finite(f.aspect) ? f.aspect : width / height };
  });
  const defaultTransition = finite(p.default_transition_sec) && p.default_transition_sec > 0 ? p.default_transition_sec : 2;
  const keyframes = (Array.isArray(p.keyframes) ? p.keyframes : []).map((k: unknown, i: number) => {
    const what = `keyframes[${i}]`;
    if (!isObject(k)) throw new Error(`${what} is not an object`);
    const fov = finite(k.fov) ? k.fov : finite(p.default_fov) ? p.default_fov : NaN;
    if (!finite(fov)) throw new Error(`${what}.fov must be a number (vertical degrees)`);
    const sec = k.override_transition_sec;
    return {
      matrix: matrix16(k.matrix, `${what}.matrix`), fov, aspect: finite(k.aspect) ? k.aspect : width / height,
      override_transition_enabled: k.override_transition_enabled === true, override_transition_sec: finite(sec) ? sec : null,
    };
  });
  const fps = positive('fps', 30);
  return {
    camera_type: typeof p.camera_type === 'string' ? p.camera_type : 'perspective', render_width: width, render_height: height,
    fps, seconds: positive('seconds', frames.length / fps), is_cycle: p.is_cycle === true,
    smoothness_value: finite(p.smoothness_value) ? p.smoothness_value : 0, default_fov: finite(p.default_fov) ? p.default_fov : frames[0]?.fov ?? 50,
    default_transition_sec: defaultTransition, keyframes, camera_path: frames,
  };
}

/** Parses and checks a camera_path.json text. Never throws. */
export function parseNerfstudioCameraPath(text: string): NerfstudioParseResult {
  try {
    return { ok: true, path: parsePath(JSON.parse(text)) };
  } catch (e) {
    return { ok: false, message: errorMessage(e) };
  }
}

/** Keyframe times of a parsed path, seconds from 0: the running sum of their transitions (nerfstudio's viewer). */
export function keyframeTimes(path: NerfstudioCameraPath): number[] {
  let t = 0;
  return path.keyframes.map((k, i) => {
    if (i > 0) t += k.override_transition_enabled && k.override_transition_sec !== null && k.override_transition_sec > 0 ? k.override_transition_sec : path.default_transition_sec;
    return t;
  });
}
