/**
 * glTF 2.0 camera animation writer (`.glb` and embedded `.gltf`), written directly rather
 * than through three.js' GLTFExporter, which cannot animate a camera's field of view.
 *
 * Output: one perspective camera (`cameras[0]`: yfov of the first sample, aspectRatio = the
 * document's aspect, small znear, no zfar = infinite projection) on one node, and one
 * animation whose LINEAR samplers take the samples as keyframes:
 *   - `translation` and `rotation` of the camera node;
 *   - the vertical FOV through `KHR_animation_pointer` on `/cameras/0/perspective/yfov`.
 *     The extension is listed in `extensionsUsed` only (not `extensionsRequired`), so
 *     clients without it still import the file and simply keep the first yfov.
 *
 * Axes: glTF is right-handed, Y up, and a glTF camera looks down its local −Z with +Y up —
 * exactly the three.js camera whose world quaternion the core samples, so the quaternion
 * is written unchanged (verified by the three.js round-trip test in gltf.test.ts).
 *
 * Quaternion sign continuity: q and −q are the same rotation, but LINEAR (slerp) playback
 * between q₀ and −q₁ takes the long way round, so each quaternion is flipped when its dot
 * product with the previous one is negative.
 *
 * Precision: glTF accessors are float32. When the path's coordinates are large compared with
 * its smallest frame-to-frame step (see float32Precision.ts) a warning is returned, and the
 * `originShift` option subtracts an origin (default: the last POI) from every eye: the
 * camera node then hangs under a parent node translated by the origin, and the exact f64
 * origin is recorded in both nodes' `extras.originShift`.
 */
import { float32Precision, type PrecisionReport } from './float32Precision';
import { packEmbeddedGltf, packGlb, type GltfJson } from './glb';
import { distance, dot4, posesOf, type Quat } from './pose';
import type { Vec3 } from '../model/document';

export const YFOV_POINTER = '/cameras/0/perspective/yfov';
export const ANIMATION_POINTER_EXTENSION = 'KHR_animation_pointer';

/** znear = this fraction of the smallest eye–POI distance, unless given. */
const ZNEAR_FRACTION_OF_POI_DISTANCE = 1e-3;

const FLOAT = 5126;

export interface GltfCameraOptions {
  /** Output width / height, written as the camera's aspectRatio. */
  aspect: number;
  /** Subtract an origin from all eyes: `true` = the last POI, or an explicit point (scene units). */
  originShift?: boolean | Vec3;
  /** Near plane in scene units; default 1e-3 × the smallest eye–POI distance. */
  znear?: number;
  /** Node / camera / animation name. */
  name?: string;
}

export interface GltfCameraExport {
  json: GltfJson;
  bin: Uint8Array;
  /** Human-readable precision warnings (empty when float32 is enough). */
  warnings: string[];
  /** The origin subtracted (f64), or null without origin shift. */
  origin: Vec3 | null;
  precision: PrecisionReport;
}

function continuousQuaternions(qs: Quat[]): Quat[] {
  const out: Quat[] = [];
  for (const q of qs) {
    const n = Math.hypot(...q);
    let u: Quat = [q[0] / n, q[1] / n, q[2] / n, q[3] / n];
    const prev = out[out.length - 1];
    if (prev && dot4(prev, u) < 0) u = [-u[0], -u[1], -u[2], -u[3]];
    out.push(u);
  }
  return out;
}

function resolveOrigin(option: GltfCameraOptions['originShift'], lastPoi: Vec3): Vec3 | null {
  if (option === true) return lastPoi;
  if (Array.isArray(option)) return [option[0], option[1], option[2]];
  return null;
}

/** Builds the glTF JSON and its binary buffer. Throws RangeError on unusable input. */
export function buildCameraGltf(samples: Float64Array, options: GltfCameraOptions): GltfCameraExport {
  const poses = posesOf(samples);
  const n = poses.length;
  if (n === 0) throw new RangeError('no samples to export');
  if (!(options.aspect > 0)) throw new RangeError(`aspect must be > 0, got ${options.aspect}`);
  const origin = resolveOrigin(options.originShift, poses[n - 1]!.poi);
  const shift = origin ?? [0, 0, 0];
  const name = options.name ?? 'OptFlowCam camera';

  const times = new Float32Array(poses.map((p) => p.time));
  for (let i = 1; i < n; i++) {
    if (!(times[i]! > times[i - 1]!)) {
      throw new RangeError(`sample times must strictly increase in float32; samples ${i - 1} and ${i} give ${times[i - 1]} and ${times[i]} s`);
    }
  }
  const translations = new Float32Array(poses.flatMap((p) => p.eye.map((c, k) => c - shift[k]!)));
  const rotations = new Float32Array(continuousQuaternions(poses.map((p) => p.quaternion)).flat());
  const yfovs = new Float32Array(poses.map((p) => p.vfovRad));

  const arrays = [times, translations, rotations, yfovs];
  const bin = new Uint8Array(arrays.reduce((s, a) => s + a.byteLength, 0));
  const bufferViews: object[] = [];
  let offset = 0;
  for (const a of arrays) {
    bin.set(new Uint8Array(a.buffer, a.byteOffset, a.byteLength), offset);
    bufferViews.push({ buffer: 0, byteOffset: offset, byteLength: a.byteLength });
    offset += a.byteLength;
  }
  const accessor = (view: number, type: string, extra: object = {}) => ({ bufferView: view, componentType: FLOAT, count: n, type, ...extra });
  const accessors = [
    accessor(0, 'SCALAR', { min: [times[0]], max: [times[n - 1]] }),
    accessor(1, 'VEC3'),
    accessor(2, 'VEC4'),
    accessor(3, 'SCALAR'),
  ];

  const minPoiDistance = Math.min(...poses.map((p) => distance(p.eye, p.poi)));
  const znear = options.znear ?? Math.max(minPoiDistance * ZNEAR_FRACTION_OF_POI_DISTANCE, Number.MIN_VALUE);
  const extras = origin ? { extras: { originShift: origin } } : {};
  const cameraNode = { name, camera: 0, translation: Array.from(translations.subarray(0, 3)), rotation: Array.from(rotations.subarray(0, 4)), ...extras };
  const nodes = origin
    ? [{ name: `${name} origin`, translation: origin, children: [1], ...extras }, cameraNode]
    : [cameraNode];
  const cameraNodeIndex = origin ? 1 : 0;

  const json: GltfJson = {
    asset: { version: '2.0', generator: 'OptFlowCam editor (web/export/gltf.ts)' },
    extensionsUsed: [ANIMATION_POINTER_EXTENSION],
    scene: 0,
    scenes: [{ name, nodes: [0] }],
    nodes,
    cameras: [{ name, type: 'perspective', perspective: { yfov: yfovs[0], aspectRatio: options.aspect, znear } }],
    animations: [{
      name,
      samplers: [
        { input: 0, output: 1, interpolation: 'LINEAR' },
        { input: 0, output: 2, interpolation: 'LINEAR' },
        { input: 0, output: 3, interpolation: 'LINEAR' },
      ],
      channels: [
        { sampler: 0, target: { node: cameraNodeIndex, path: 'translation' } },
        { sampler: 1, target: { node: cameraNodeIndex, path: 'rotation' } },
        { sampler: 2, target: { path: 'pointer', extensions: { [ANIMATION_POINTER_EXTENSION]: { pointer: YFOV_POINTER } } } },
      ],
    }],
    accessors,
    bufferViews,
    buffers: [{ byteLength: bin.byteLength }],
  };

  const precision = float32Precision(samples, shift);
  const warnings: string[] = [];
  if (precision.lossy) {
    const advice = origin ? 'even after the origin shift; shorten the path or export CSV/JSON (f64)' : 'use the originShift option';
    const p = poses[precision.worstSample]!;
    warnings.push(
      `float32 precision: at ${p.time.toFixed(3)} s the eye moves ${distance(p.eye, poses[precision.worstSample - 1]!.eye).toExponential(3)} ` +
      `per frame, a relative step error of ` +
      `${precision.relativeError.toExponential(2)} in float32 (limit 1e-3; path coordinates up to ${precision.magnitude.toExponential(3)}); ${advice}`,
    );
  }
  return { json, bin, warnings, origin, precision };
}

export function writeGlb(samples: Float64Array, options: GltfCameraOptions): { bytes: Uint8Array; warnings: string[] } {
  const e = buildCameraGltf(samples, options);
  return { bytes: packGlb(e.json, e.bin), warnings: e.warnings };
}

export function writeEmbeddedGltf(samples: Float64Array, options: GltfCameraOptions): { text: string; warnings: string[] } {
  const e = buildCameraGltf(samples, options);
  return { text: packEmbeddedGltf(e.json, e.bin), warnings: e.warnings };
}
