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
import { ANIMATION_POINTER_EXTENSION, packEmbeddedGltf, packGlb, type GltfJson } from './glb';
import { distance, dot4, poseAt, posesOf, sampleCount, type Quat } from './pose';
import { mergeSceneWithCamera } from './sceneMerge';
import { sampleOffset, samplePoi } from '../core/layout';
import type { Vec3 } from '../model/document';

export const YFOV_POINTER = '/cameras/0/perspective/yfov';
export { ANIMATION_POINTER_EXTENSION };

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
  /** A scene `.glb` to include: the file then holds the scene and the camera (sceneMerge.ts). */
  scene?: Uint8Array;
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

/** The samples' quaternions, normalised, each flipped when it points away from the previous one. */
function continuousQuaternions(samples: Float64Array, n: number): Float32Array {
  const out = new Float32Array(4 * n);
  let previous = [0, 0, 0, 0];
  for (let i = 0; i < n; i++) {
    const o = sampleOffset(i, 'quaternion');
    const q = [samples[o]!, samples[o + 1]!, samples[o + 2]!, samples[o + 3]!];
    const norm = Math.hypot(q[0]!, q[1]!, q[2]!, q[3]!);
    const sign = i > 0 && q.reduce((dot, c, k) => dot + c * previous[k]!, 0) < 0 ? -1 : 1;
    previous = q.map((c) => (sign * c) / norm);
    out.set(previous, 4 * i);
  }
  return out;
}

/** Every sample's field `pick(i)` as float32. */
function float32Of(n: number, pick: (i: number) => number): Float32Array {
  const out = new Float32Array(n);
  for (let i = 0; i < n; i++) out[i] = pick(i);
  return out;
}

function resolveOrigin(option: GltfCameraOptions['originShift'], lastPoi: Vec3): Vec3 | null {
  if (option === true) return lastPoi;
  if (Array.isArray(option)) return [option[0], option[1], option[2]];
  return null;
}

/** Builds the glTF JSON and its binary buffer. Throws RangeError on unusable input. */
export function buildCameraGltf(samples: Float64Array, options: GltfCameraOptions): GltfCameraExport {
  const n = sampleCount(samples);
  if (n === 0) throw new RangeError('no samples to export');
  if (!(options.aspect > 0)) throw new RangeError(`aspect must be > 0, got ${options.aspect}`);
  const origin = resolveOrigin(options.originShift, samplePoi(samples, n - 1));
  const shift = origin ?? [0, 0, 0];
  const name = options.name ?? 'OptFlowCam camera';

  const times = float32Of(n, (i) => samples[sampleOffset(i, 'time')]!);
  for (let i = 1; i < n; i++) {
    if (!(times[i]! > times[i - 1]!)) {
      throw new RangeError(`sample times must strictly increase in float32; samples ${i - 1} and ${i} give ${times[i - 1]} and ${times[i]} s`);
    }
  }
  const translations = float32Of(3 * n, (j) => samples[sampleOffset(Math.floor(j / 3), 'eye') + (j % 3)]! - shift[j % 3]!);
  const rotations = continuousQuaternions(samples, n);
  const yfovs = float32Of(n, (i) => samples[sampleOffset(i, 'vfov')]!);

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

  // A loop, not Math.min(...): spreading 130k arguments overflows the call stack.
  let minPoiDistance = Infinity;
  for (let i = 0; i < n; i++) minPoiDistance = Math.min(minPoiDistance, poiDistance(samples, i));
  const znear = options.znear ?? Math.max(minPoiDistance * ZNEAR_FRACTION_OF_POI_DISTANCE, Number.MIN_VALUE);
  const extras = origin ? { extras: { originShift: origin } } : {};
  const cameraNode = { name, camera: 0, translation: Array.from(translations.subarray(0, 3)), rotation: Array.from(rotations.subarray(0, 4)), ...extras };
  const nodes = origin
    ? [{ name: `${name} origin`, translation: origin, children: [1], ...extras }, cameraNode]
    : [cameraNode];
  const cameraNodeIndex = origin ? 1 : 0;

  const json: GltfJson = {
    asset: { version: '2.0', generator: 'OptFlowCam editor (web/headless/export/gltf.ts)' },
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
  const warning = precisionWarning(samples, precision, origin !== null);
  return { json, bin, warnings: warning ? [warning] : [], origin, precision };
}

/** The eye–POI distance of sample `i`, scene units. */
function poiDistance(samples: Float64Array, i: number): number {
  const p = poseAt(samples, i);
  return distance(p.eye, p.poi);
}

/** The float32 precision warning for `report`, or null when float32 is precise enough. */
function precisionWarning(samples: Float64Array, report: PrecisionReport, shifted: boolean): string | null {
  if (!report.lossy) return null;
  const advice = shifted ? 'even after the origin shift; shorten the path or export CSV/JSON (f64)' : 'use the originShift option';
  const p = poseAt(samples, report.worstSample);
  const step = distance(p.eye, poseAt(samples, report.worstSample - 1).eye);
  return (
    `float32 precision: at ${p.time.toFixed(3)} s the eye moves ${step.toExponential(3)} per frame, a relative step error of ` +
    `${report.relativeError.toExponential(2)} in float32 (limit 1e-3; path coordinates up to ${report.magnitude.toExponential(3)}); ${advice}`
  );
}

/**
 * The glTF precision warnings of `samples` without and with the origin shift (the last
 * POI), without building the file: what the export dialog shows.
 */
export function gltfPrecisionWarnings(samples: Float64Array): { plain: string | null; shifted: string | null } {
  const n = sampleCount(samples);
  if (n === 0) return { plain: null, shifted: null };
  const plain = precisionWarning(samples, float32Precision(samples), false);
  const shifted = plain === null ? null : precisionWarning(samples, float32Precision(samples, samplePoi(samples, n - 1)), true);
  return { plain, shifted };
}

/** The camera glTF, merged into `options.scene` when one is given. */
function buildWithScene(samples: Float64Array, options: GltfCameraOptions): GltfCameraExport {
  const e = buildCameraGltf(samples, options);
  return options.scene ? { ...e, ...mergeSceneWithCamera(options.scene, e) } : e;
}

export function writeGlb(samples: Float64Array, options: GltfCameraOptions): { bytes: Uint8Array; warnings: string[] } {
  const e = buildWithScene(samples, options);
  return { bytes: packGlb(e.json, e.bin), warnings: e.warnings };
}

export function writeEmbeddedGltf(samples: Float64Array, options: GltfCameraOptions): { text: string; warnings: string[] } {
  const e = buildWithScene(samples, options);
  return { text: packEmbeddedGltf(e.json, e.bin), warnings: e.warnings };
}
