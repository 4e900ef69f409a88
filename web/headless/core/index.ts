/**
 * The TypeScript facade over the wasm core. It owns the module: nothing outside
 * web/headless/core imports `./pkg`. The core has one shape for calls: a handle built
 * from the data, queried, freed. A CorePath (`core.path`) holds a path for repeated
 * queries and in-place edits; the one-shot calls (`samplePath`, `findGaps`, …) build a
 * path handle, query it once and free it; fitting does the same with a fit handle.
 * Flat `Float64Array`s in and out.
 *
 * Conventions: times in seconds, FOV in the document is vertical degrees
 * (radians across the boundary), world right-handed Y-up, the camera looks
 * from eye to POI. See ARCHITECTURE.md.
 */
import init, * as wasm from './pkg/optflowcam_core.js';
import type { Keyframe, Parametrization, Settings } from '../model/document';
import { errorMessage } from '../model/errors';
import { call, CoreError } from './coreError';
import { GAP_STRIDE, KEY_STRIDE, MSR_STRIDE, SAMPLE_STRIDE } from './layout';
import { cameraDeviations, FIT_HEADER, fitKeyframes, RECORDED_STRIDE, type FitOptions, type KeyframeFit } from './fit';
import { closingOf, CorePath } from './path';
import { orbitKeyframes, type OrbitKeyframes, type OrbitSpec } from './orbit';
import { ALPHA, METHOD_CODE, packKeys, unpackFix, unpackGaps, type Gap, type GapFix } from './records';

export { GAP_STRIDE, KEY, KEY_STRIDE, MSR_STRIDE, SAMPLE, SAMPLE_STRIDE } from './layout';
export { CoreError } from './coreError';
export { CorePath, type ArcLengthTable, type PathChange } from './path';
export { ORBIT_TOLERANCE, type OrbitKeyframes, type OrbitSpec } from './orbit';
export { packKey, packKeys, type Gap, type GapFix, type GapLevel, type InsertedKey } from './records';
export { DEFAULT_FIT_TOLERANCE, packRecorded, RECORDED, RECORDED_STRIDE, type FitOptions, type KeyframeFit, type RecordedCameraView } from './fit';

/** The keyframe rules the core applies (core-rs/src/input.rs); the same as web/headless/model's. */
export interface ValidationLimits {
  maxKeyframes: number;
  /** Seconds. */
  maxTime: number;
  /** Vertical FOV, degrees, inclusive. */
  fovMin: number;
  fovMax: number;
  maxAbsCoordinate: number;
  samePointRelative: number;
  minVectorLength: number;
  upParallelSine: number;
}

export interface Core {
  /** The validation limits the core applies, for checking they match the document's. */
  validationLimits(): ValidationLimits;
  /**
   * A path held by the core for repeated queries and in-place edits (see
   * CorePath); `free()` it when replaced. Throws CoreError on bad keyframes.
   */
  path(keys: readonly Keyframe[], settings: Settings): CorePath;
  /** Samples at the given times (seconds). Throws CoreError on bad keyframes. */
  samplePath(keys: readonly Keyframe[], settings: Settings, times: Float64Array): Float64Array;
  /** `count` samples equally spaced from the first to the last keyframe time, both included. */
  sampleUniform(keys: readonly Keyframe[], settings: Settings, count: number): Float64Array;
  /** New keyframe times from the geodesic distance (uniform/centripetal/chordal); first and last kept. */
  redistributeTimes(keys: readonly Keyframe[], settings: Settings, p: Parametrization): number[];
  findGaps(keys: readonly Keyframe[], settings: Settings): Gap[];
  fixGaps(keys: readonly Keyframe[], settings: Settings): GapFix;
  /** Image-flow speed (paper metric, Eq. 22) per sample of a samplePath result, metric units per second. */
  imageFlowSpeed(samples: Float64Array): Float64Array;
  /** Fewest keyframes at recorded cameras (RECORDED_STRIDE) whose spline stays within the tolerance (web/headless/core/fit.ts). */
  fitKeyframes(recorded: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>, options: FitOptions): KeyframeFit;
  /** Deviation (metric units, as the fit measures it) of each camera of `a` from the same camera of `b`. */
  cameraDeviations(a: Float64Array, b: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>): Float64Array;
  /** Orbit or spiral keyframes, the fewest within the tolerance of the ideal curve (web/headless/core/orbit.ts). */
  orbitKeyframes(spec: OrbitSpec): OrbitKeyframes;
}


/** The strides the facade reads, in the order of the core's `layout()`: the one layout check. */
export const LAYOUT = Object.freeze([KEY_STRIDE, SAMPLE_STRIDE, GAP_STRIDE, MSR_STRIDE, RECORDED_STRIDE, FIT_HEADER]);

/** Why `layout` (the module's `layout()`) is not this facade's, or null when it is. */
export function layoutMismatch(layout: readonly number[]): string | null {
  return layout.join() === LAYOUT.join() ? null : `the wasm core's layout ${layout.join()} does not match this editor's ${LAYOUT.join()}; rebuild it (npm run prepare-core)`;
}

/** Runs `query` on a path handle of `keys` built for it alone, then frees it: build → query → free. */
function once<T>(what: string, keys: readonly Keyframe[], method: number, s: Pick<Settings, 'rho' | 'aspect' | 'loop'>, query: (handle: wasm.PathHandle) => T): T {
  return call(what, () => {
    const handle = new wasm.PathHandle(packKeys(keys), method, s.rho, s.aspect, closingOf(keys, s));
    try {
      return query(handle);
    } finally {
      handle.free();
    }
  });
}

function makeCore(): Core {
  const mismatch = layoutMismatch(Array.from(wasm.layout()));
  if (mismatch) throw new CoreError(mismatch);
  // Gaps and their repair, and the distance-based times, are the OptFlowCam spline's, whatever the document's method.
  const spline = METHOD_CODE.optflowcam;
  return {
    validationLimits: () => {
      const [maxKeyframes, maxTime, fovMin, fovMax, maxAbsCoordinate, samePointRelative, minVectorLength, upParallelSine] = Array.from(wasm.validation_limits());
      return { maxKeyframes: maxKeyframes!, maxTime: maxTime!, fovMin: fovMin!, fovMax: fovMax!, maxAbsCoordinate: maxAbsCoordinate!, samePointRelative: samePointRelative!, minVectorLength: minVectorLength!, upParallelSine: upParallelSine! };
    },
    path: (keys, s) => new CorePath(keys, s),
    samplePath: (keys, s, times) => once('Sampling the path', keys, METHOD_CODE[s.method], s, (h) => h.sample_at(times)),
    sampleUniform: (keys, s, count) => once('Sampling the path', keys, METHOD_CODE[s.method], s, (h) => h.sample_uniform(count, 0, count - 1)),
    redistributeTimes: (keys, s, p) => once('Redistributing times', keys, spline, s, (h) => Array.from(h.redistribute_times(ALPHA[p]))),
    findGaps: (keys, s) => once('Finding gaps', keys, spline, s, (h) => unpackGaps(h.gaps())),
    fixGaps: (keys, s) => once('Fixing gaps', keys, spline, s, (h) => unpackFix(h.fix_gaps())),
    orbitKeyframes: (spec) => call('Making the orbit', () => orbitKeyframes(spec)),
    imageFlowSpeed: (samples) => call('Measuring speed', () => wasm.image_flow_speed(samples)),
    fitKeyframes: (recorded, s, options) => call('Fitting keyframes', () => fitKeyframes(recorded, s, options)),
    cameraDeviations: (a, b, s) => call('Comparing cameras', () => cameraDeviations(a, b, s)),
  };
}

/**
 * The smallest module with a SIMD instruction, `(func (result v128) i32.const 0
 * i8x16.splat i8x16.popcnt)`: the core is built with WebAssembly SIMD
 * (scripts/build-core.mjs), which a browser must support to compile it.
 */
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);

/** What to tell the user when the core failed to load: the missing SIMD support by name, else the error. */
export function coreLoadFailure(error: unknown, validate: (bytes: Uint8Array<ArrayBuffer>) => boolean = (b) => WebAssembly.validate(b)): string {
  if (!validate(SIMD_PROBE)) {
    return 'This browser cannot run the WebAssembly core: it lacks WebAssembly SIMD (supported by Chrome and Edge 91+, Firefox 89+, Safari 16.4+). Update the browser or open the editor in another one.';
  }
  return `The WebAssembly core could not be loaded: ${errorMessage(error)}`;
}

let loaded: Promise<Core> | undefined;

/** Loads the core in the browser (fetches the .wasm next to the bindings). */
export function loadCore(): Promise<Core> {
  loaded ??= init().then(makeCore, (e: unknown) => {
    loaded = undefined;
    throw new CoreError(coreLoadFailure(e));
  });
  return loaded;
}

/** Loads the core synchronously from the .wasm bytes (Node, vitest, the CLI). */
export function loadCoreSync(wasmBytes: BufferSource): Core {
  wasm.initSync({ module: wasmBytes });
  return makeCore();
}
