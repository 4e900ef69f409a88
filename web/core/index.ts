/**
 * The TypeScript facade over the wasm core. It owns the module: nothing else
 * imports `./pkg`. Every path is one call with flat `Float64Array`s.
 *
 * Conventions: times in seconds, FOV in the document is vertical degrees
 * (radians across the boundary), world right-handed Y-up, the camera looks
 * from eye to POI. See ARCHITECTURE.md.
 */
import init, * as wasm from './pkg/optflowcam_core.js';
import type { CameraView, Keyframe, Method, Parametrization, Settings, Vec3 } from '../model/document';
import { errorMessage } from '../model/errors';
import { GAP_STRIDE, KEY, KEY_STRIDE, MSR_STRIDE, SAMPLE_STRIDE } from './layout';

export { GAP_STRIDE, KEY, KEY_STRIDE, MSR_STRIDE, SAMPLE, SAMPLE_STRIDE } from './layout';

/**
 * A failure reported by the core (bad input, or a path that leaves the range
 * of numbers); the module stays usable. `message` numbers keyframes from 1;
 * `keyframes` are the ones it names (0-based, time order), so an editor can
 * say the same with its own labels: `error.labelled((i) => label)`.
 */
export class CoreError extends Error {
  override name = 'CoreError';

  constructor(
    message: string,
    /** The keyframes the message names, 0-based indices in time order. */
    readonly keyframes: readonly number[] = [],
    /** The core's sentence with `{0}`, `{1}`, … where those keyframes go, after the `what` prefix. */
    private readonly template: string = message,
    private readonly prefix = '',
  ) {
    super(message);
  }

  /** The message with keyframe `keyframes[j]` written as `label(keyframes[j])`. */
  labelled(label: (index: number) => string): string {
    return this.prefix + fillTemplate(this.template, this.keyframes, label);
  }
}

function fillTemplate(template: string, keys: readonly number[], label: (index: number) => string): string {
  return template.replace(/\{(\d+)\}/g, (whole, j: string) => {
    const key = keys[Number(j)];
    return key === undefined ? whole : label(key);
  });
}

export type GapLevel = 'B0' | 'B1' | 'C';
const GAP_LEVELS: readonly GapLevel[] = ['B0', 'B1', 'C'];

/** A genuine discontinuity of the OptFlowCam spline (Sec. 4.5, Fig. 4). */
export interface Gap {
  /** Seconds. */
  time: number;
  /** Between keyframes `segment` and `segment + 1` (0-based, time order). */
  segment: number;
  /** The pyramid level whose shortest rotation flips. */
  level: GapLevel;
  /** Jump of the eye, scene units. */
  eyeJump: number;
  /** Jump of the view orientation, degrees. */
  rotationJumpDeg: number;
}

/** A keyframe inserted by gap repair: a look-at view (FOV vertical, degrees) at a time. */
export interface InsertedKey extends CameraView {
  time: number;
  /** `eye − poi` as the core computed it (−f·s·a, full precision at any zoom); `eye` is `poi + eyeOffset`. */
  eyeOffset: Vec3;
  /** Why it was inserted, in words. */
  reason: string;
  /** The gap it repairs. */
  gap: Gap;
}

export interface GapFix {
  inserted: InsertedKey[];
  /** Gaps still present (empty on success). */
  remaining: Gap[];
  iterations: number;
}

/** The keyframe rules the core applies (core-rs/src/input.rs); the same as web/model's. */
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
}

const METHOD_CODE: Record<Method, number> = { optflowcam: 0, linear: 1, transformation: 2, 'euclidean-catmull-rom': 3 };
const ALPHA: Record<Parametrization, number> = { uniform: 0, centripetal: 0.5, chordal: 1 };
const DEG = Math.PI / 180;

/** The eye's offset from the POI, `eye − poi`: the one line that changes when documents store the offset. */
function eyeOffsetOf(k: Keyframe): Vec3 {
  return [k.eye[0] - k.poi[0], k.eye[1] - k.poi[1], k.eye[2] - k.poi[2]];
}

/** Keyframes as the flat `KEY_STRIDE` array (time, POI, eye offset, up, FOV in radians). */
export function packKeys(keys: readonly Keyframe[]): Float64Array {
  const out = new Float64Array(keys.length * KEY_STRIDE);
  keys.forEach((k, i) => {
    out.set([k.time, ...k.poi, ...eyeOffsetOf(k), ...k.up, k.fov * DEG], i * KEY_STRIDE);
  });
  return out;
}

function unpackGap(a: Float64Array, o: number): Gap {
  return {
    time: a[o]!,
    segment: a[o + 1]!,
    level: GAP_LEVELS[a[o + 2]!] ?? 'C',
    eyeJump: a[o + 3]!,
    rotationJumpDeg: a[o + 4]! / DEG,
  };
}

function vec(a: Float64Array, o: number): Vec3 {
  return [a[o]!, a[o + 1]!, a[o + 2]!];
}

/** Runs a core call; the core's Failure (or any thrown error) becomes a CoreError. */
function call<T>(what: string, f: () => T): T {
  try {
    return f();
  } catch (e) {
    throw toCoreError(what, e);
  }
}

function toCoreError(what: string, e: unknown): CoreError {
  const prefix = `${what}: `;
  if (e instanceof wasm.Failure) {
    const [template, keyframes] = [e.template, Array.from(e.keys)];
    e.free();
    return new CoreError(prefix + fillTemplate(template, keyframes, (i) => String(i + 1)), keyframes, template, prefix);
  }
  return new CoreError(prefix + errorMessage(e));
}

function makeCore(): Core {
  const layout = Array.from(wasm.layout());
  const expected = [KEY_STRIDE, SAMPLE_STRIDE, GAP_STRIDE, MSR_STRIDE];
  if (layout.join() !== expected.join()) {
    throw new CoreError(`the wasm core's layout ${layout.join()} does not match this editor's ${expected.join()}; rebuild it (npm run prepare-core)`);
  }
  return {
    validationLimits: () => {
      const [maxKeyframes, maxTime, fovMin, fovMax, maxAbsCoordinate, samePointRelative, minVectorLength, upParallelSine] = Array.from(wasm.validation_limits());
      return { maxKeyframes: maxKeyframes!, maxTime: maxTime!, fovMin: fovMin!, fovMax: fovMax!, maxAbsCoordinate: maxAbsCoordinate!, samePointRelative: samePointRelative!, minVectorLength: minVectorLength!, upParallelSine: upParallelSine! };
    },
    samplePath: (keys, s, times) =>
      call('Sampling the path', () => wasm.sample_path(packKeys(keys), METHOD_CODE[s.method], s.rho, s.aspect, times)),
    sampleUniform: (keys, s, count) =>
      call('Sampling the path', () => wasm.sample_uniform(packKeys(keys), METHOD_CODE[s.method], s.rho, s.aspect, count)),
    redistributeTimes: (keys, s, p) =>
      call('Redistributing times', () => Array.from(wasm.redistribute_times(packKeys(keys), s.rho, s.aspect, ALPHA[p]))),
    findGaps: (keys, s) =>
      call('Finding gaps', () => {
        const a = wasm.find_gaps(packKeys(keys), s.rho, s.aspect);
        return Array.from({ length: a.length / GAP_STRIDE }, (_, i) => unpackGap(a, i * GAP_STRIDE));
      }),
    fixGaps: (keys, s) =>
      call('Fixing gaps', () => {
        const a = wasm.fix_gaps(packKeys(keys), s.rho, s.aspect);
        const [iterations, nInserted, nRemaining] = [a[0]!, a[1]!, a[2]!];
        const record = KEY_STRIDE + GAP_STRIDE;
        const inserted: InsertedKey[] = [];
        for (let i = 0; i < nInserted; i++) {
          const o = 3 + i * record;
          const gap = unpackGap(a, o + KEY_STRIDE);
          const side = a[o]! < gap.time ? 'just before' : 'just after';
          const poi = vec(a, o + KEY.poi);
          const eyeOffset = vec(a, o + KEY.eyeOffset);
          inserted.push({
            time: a[o + KEY.time]!,
            eye: [poi[0] + eyeOffset[0], poi[1] + eyeOffset[1], poi[2] + eyeOffset[2]],
            eyeOffset,
            poi,
            up: vec(a, o + KEY.up),
            fov: a[o + KEY.vfov]! / DEG,
            gap,
            reason: `${side} the gap at ${gap.time.toFixed(3)} s (pyramid level ${gap.level}: its rotation passes 180°; ` +
              `eye jumps ${gap.eyeJump.toPrecision(3)}, view turns ${gap.rotationJumpDeg.toFixed(1)}°)`,
          });
        }
        const base = 3 + nInserted * record;
        const remaining = Array.from({ length: nRemaining }, (_, i) => unpackGap(a, base + i * GAP_STRIDE));
        return { inserted, remaining, iterations };
      }),
    imageFlowSpeed: (samples) => call('Measuring speed', () => wasm.image_flow_speed(samples)),
    splineMsr: (knots, cameras, times, rho) => call('Spline', () => wasm.spline_msr(knots, cameras, times, rho)),
    geodesicMsr: (c0, c1, ts, rho) =>
      call('Geodesic', () => {
        const a = wasm.geodesic_msr(c0, c1, ts, rho);
        return { distance: a[0]!, cameras: a.subarray(1) };
      }),
  };
}

let loaded: Promise<Core> | undefined;

/** Loads the core in the browser (fetches the .wasm next to the bindings). */
export function loadCore(): Promise<Core> {
  loaded ??= init().then(makeCore, (e: unknown) => {
    loaded = undefined;
    throw new CoreError(`The WebAssembly core could not be loaded: ${errorMessage(e)}`);
  });
  return loaded;
}

/** Loads the core synchronously from the .wasm bytes (Node, vitest, the CLI). */
export function loadCoreSync(wasmBytes: BufferSource): Core {
  wasm.initSync({ module: wasmBytes });
  return makeCore();
}
