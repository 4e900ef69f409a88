/**
 * The TypeScript facade over the wasm core. It owns the module: nothing outside
 * web/headless/core imports `./pkg`. One-shot calls take the keyframes each time; a
 * CorePath (`core.path`) holds a path in the core for repeated queries and
 * in-place edits. Flat `Float64Array`s in and out.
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
import { cameraDeviations, checkFitLayout, fitKeyframes, type FitOptions, type KeyframeFit } from './fit';
import { CorePath } from './path';
import { ALPHA, METHOD_CODE, packKeys, unpackFix, unpackGaps, type Gap, type GapFix } from './records';

export { GAP_STRIDE, KEY, KEY_STRIDE, MSR_STRIDE, SAMPLE, SAMPLE_STRIDE } from './layout';
export { CoreError } from './coreError';
export { CorePath, type ArcLengthTable, type PathChange } from './path';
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
  /** Reference-vector access on paper cameras (m xyz, s, R row-major per camera). */
  splineMsr(knots: Float64Array, cameras: Float64Array, times: Float64Array, rho: number): Float64Array;
  geodesicMsr(c0: Float64Array, c1: Float64Array, ts: Float64Array, rho: number): { distance: number; cameras: Float64Array };
  /** Fewest keyframes at recorded cameras (RECORDED_STRIDE) whose spline stays within the tolerance (web/headless/core/fit.ts). */
  fitKeyframes(recorded: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>, options: FitOptions): KeyframeFit;
  /** Deviation (metric units, as the fit measures it) of each camera of `a` from the same camera of `b`. */
  cameraDeviations(a: Float64Array, b: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>): Float64Array;
}

function makeCore(): Core {
  const layout = Array.from(wasm.layout());
  const expected = [KEY_STRIDE, SAMPLE_STRIDE, GAP_STRIDE, MSR_STRIDE];
  if (layout.join() !== expected.join()) {
    throw new CoreError(`the wasm core's layout ${layout.join()} does not match this editor's ${expected.join()}; rebuild it (npm run prepare-core)`);
  }
  const fitLayout = checkFitLayout();
  if (fitLayout) throw new CoreError(`${fitLayout}; rebuild it (npm run prepare-core)`);
  return {
    validationLimits: () => {
      const [maxKeyframes, maxTime, fovMin, fovMax, maxAbsCoordinate, samePointRelative, minVectorLength, upParallelSine] = Array.from(wasm.validation_limits());
      return { maxKeyframes: maxKeyframes!, maxTime: maxTime!, fovMin: fovMin!, fovMax: fovMax!, maxAbsCoordinate: maxAbsCoordinate!, samePointRelative: samePointRelative!, minVectorLength: minVectorLength!, upParallelSine: upParallelSine! };
    },
    path: (keys, s) => new CorePath(keys, s),
    samplePath: (keys, s, times) =>
      call('Sampling the path', () => wasm.sample_path(packKeys(keys), METHOD_CODE[s.method], s.rho, s.aspect, times)),
    sampleUniform: (keys, s, count) =>
      call('Sampling the path', () => wasm.sample_uniform(packKeys(keys), METHOD_CODE[s.method], s.rho, s.aspect, count)),
    redistributeTimes: (keys, s, p) =>
      call('Redistributing times', () => Array.from(wasm.redistribute_times(packKeys(keys), s.rho, s.aspect, ALPHA[p]))),
    findGaps: (keys, s) => call('Finding gaps', () => unpackGaps(wasm.find_gaps(packKeys(keys), s.rho, s.aspect))),
    fixGaps: (keys, s) => call('Fixing gaps', () => unpackFix(wasm.fix_gaps(packKeys(keys), s.rho, s.aspect))),
    imageFlowSpeed: (samples) => call('Measuring speed', () => wasm.image_flow_speed(samples)),
    splineMsr: (knots, cameras, times, rho) => call('Spline', () => wasm.spline_msr(knots, cameras, times, rho)),
    geodesicMsr: (c0, c1, ts, rho) =>
      call('Geodesic', () => {
        const a = wasm.geodesic_msr(c0, c1, ts, rho);
        return { distance: a[0]!, cameras: a.subarray(1) };
      }),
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
