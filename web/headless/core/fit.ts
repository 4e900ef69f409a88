/**
 * Keyframe fitting through the wasm core (core-rs/src/fit/, API FitHandle in core-wasm/src/fit.rs): part of
 * the facade, called through `Core.fitKeyframes` / `Core.cameraDeviations`.
 *
 * Recorded cameras in, `RECORDED_STRIDE` numbers each: time (s), POI xyz, eye offset xyz
 * (eye − POI, so a camera close to its POI far from the origin keeps its precision), up xyz,
 * vertical FOV (rad). Worked example: camera `i`'s eye offset is
 * `recorded.subarray(11*i + 4, 11*i + 7)`.
 * Fit out: `FIT_HEADER` numbers (keyframe count K, worst deviation, worst sample, gaps left),
 * then the K recorded-camera indices of the keyframes, then their K depths (a keyframe's POI
 * is `depth` times as far from the eye as the recorded one, on the same view ray), then one
 * deviation per camera.
 */
import * as wasm from './pkg/optflowcam_core.js';
import type { Settings, Vec3 } from '../model/document';

export const RECORDED_STRIDE = 11;
export const FIT_HEADER = 4;

/** Offsets inside one recorded camera. */
export const RECORDED = Object.freeze({ time: 0, poi: 1, offset: 4, up: 7, vfov: 10 });

/**
 * Default fitting tolerance, metric units (core-rs/src/fit/mod.rs `DEFAULT_TOLERANCE`): on a
 * 1920-pixel-wide frame a pan of 0.48 px, a zoom moving the edge 0.48 px, a turn moving the
 * centre about 1 px.
 */
export const DEFAULT_FIT_TOLERANCE = 2.5e-4;

export interface FitOptions {
  /** Largest allowed deviation, metric units (> 0). */
  tolerance: number;
  /** At most this many keyframes (≥ 2). */
  maxKeys: number;
}

export interface KeyframeFit {
  /** Indices of the recorded cameras that become keyframes, increasing; first and last included. */
  keys: number[];
  /**
   * Per keyframe: its POI's distance from the eye as a multiple of the recorded one (same view
   * ray, same image); the fit slides POIs where that needs fewer keyframes.
   */
  depths: number[];
  /** Largest deviation over all recorded cameras, metric units. */
  worst: number;
  /** The recorded camera with that deviation. */
  worstIndex: number;
  /** Gaps (Fig. 4) left in the fitted path (0 unless maxKeys stopped the repair). */
  gaps: number;
  /** Deviation at every recorded camera, metric units. */
  deviations: Float64Array;
}

/** One recorded camera for {@link packRecorded}. */
export interface RecordedCameraView {
  time: number;
  poi: Vec3;
  /** eye − poi. */
  offset: Vec3;
  up: Vec3;
  /** Vertical FOV, radians. */
  vfov: number;
}

/** Cameras in the `RECORDED_STRIDE` layout. */
export function packRecorded(cameras: readonly RecordedCameraView[]): Float64Array {
  const out = new Float64Array(cameras.length * RECORDED_STRIDE);
  cameras.forEach((c, i) => out.set([c.time, ...c.poi, ...c.offset, ...c.up, c.vfov], i * RECORDED_STRIDE));
  return out;
}

/** Runs `query` on a fit handle of `recorded` (validated once) and frees it: build → query → free. */
function withRecording<T>(recorded: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>, query: (handle: wasm.FitHandle) => T): T {
  const handle = new wasm.FitHandle(recorded, settings.rho, settings.aspect);
  try {
    return query(handle);
  } finally {
    handle.free();
  }
}

/** Fits keyframes (wasm call; throws the core's Failure, naming the recorded camera, on bad input). */
export function fitKeyframes(recorded: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>, options: FitOptions): KeyframeFit {
  const out = withRecording(recorded, settings, (handle) => handle.fit(options.tolerance, options.maxKeys));
  const count = out[0]!;
  return {
    keys: Array.from(out.subarray(FIT_HEADER, FIT_HEADER + count)),
    depths: Array.from(out.subarray(FIT_HEADER + count, FIT_HEADER + 2 * count)),
    worst: out[1]!,
    worstIndex: out[2]!,
    gaps: out[3]!,
    deviations: out.slice(FIT_HEADER + 2 * count),
  };
}

/** Deviation of each camera of `a` from the same camera of `b` (both RECORDED_STRIDE), metric units. */
export function cameraDeviations(a: Float64Array, b: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>): Float64Array {
  return withRecording(a, settings, (handle) => handle.deviations_from(b));
}
