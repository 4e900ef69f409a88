/**
 * Fitting a capture's cameras: hand-held poses jitter from photo to photo, and a path that
 * passes through jittered poses wiggles with them (each wiggle costs keyframes). So the fit
 * also tries the poses **smoothed** — a local quadratic regression over a Gaussian window of
 * σ frames (LOESS: a quadratic keeps an orbit's curvature, where a plain average would cut
 * the corner) of the eye, view, up and FOV — fits those within what is left of the tolerance,
 * and measures the fitted path against the **raw** poses with the same deviation as the
 * fit (web/headless/core/fit.ts). Of the candidates whose path stays within the tolerance of
 * every raw pose (the raw fit always does), the one with the fewest keyframes wins. The fit
 * returned carries the deviations from the raw poses: what the dialog calls the departure.
 */
import type { KeyframeFit } from '../core/fit';
import type { Keyframe, Settings } from '../model/document';
import { fitRecording, packRecording, recordedFromSamples, type FitRecordingOptions, type FittedRecording, type KeyframeFitter } from './fitRecording';
import type { PoiChoice } from './poi';
import type { RecordedFrame, Recording } from './recording';
import { add, length, orthonormalView, scale } from './vec';

/** What fitting a capture needs from the core facade (web/headless/core `Core`). */
export interface CaptureFitter extends KeyframeFitter {
  samplePath(keys: readonly Keyframe[], settings: Settings, times: Float64Array): Float64Array;
  cameraDeviations(a: Float64Array, b: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>): Float64Array;
}

/** Smoothing widths tried, σ in frames (0: the raw poses); the window spans ±3σ. */
export const SMOOTHING_SIGMAS: readonly number[] = [0, 2, 4, 8, 16];
/** A smoothed candidate is fitted only when the smoothing alone departs from the raw poses by at most this share of the tolerance. */
export const SMOOTHING_SHARE = 0.8;

export interface FittedCapture extends FittedRecording {
  /** σ of the smoothing used, frames (0: none). */
  smoothing: number;
}

const max = (a: Float64Array) => a.reduce((m, v) => Math.max(m, v), 0);

/** The value at frame `i` of a weighted local quadratic through `values` (weights `w` over frames lo..hi). */
function localQuadratic(values: (j: number) => number, i: number, lo: number, hi: number, w: (j: number) => number): number {
  // Normal equations of c0 + c1·x + c2·x², x = j − i.
  const s = [0, 0, 0, 0, 0];
  const b = [0, 0, 0];
  for (let j = lo; j <= hi; j++) {
    const x = j - i;
    const wj = w(j);
    let p = wj;
    for (let k = 0; k < 5; k++) (s[k]! += p), (p *= x);
    const v = values(j);
    b[0]! += wj * v;
    b[1]! += wj * x * v;
    b[2]! += wj * x * x * v;
  }
  const [s0, s1, s2, s3, s4] = s as [number, number, number, number, number];
  const det = s0 * (s2 * s4 - s3 * s3) - s1 * (s1 * s4 - s3 * s2) + s2 * (s1 * s3 - s2 * s2);
  // Too few frames for a quadratic (the very ends with a tiny window): the weighted mean.
  if (!(Math.abs(det) > 1e-12 * s0 * s2 * s4)) return b[0]! / s0;
  return (b[0]! * (s2 * s4 - s3 * s3) - s1 * (b[1]! * s4 - s3 * b[2]!) + s2 * (b[1]! * s3 - s2 * b[2]!)) / det;
}

/** `rec` with every frame replaced by the local quadratic of its neighbours within ±3σ (σ in frames). */
export function smoothRecording(rec: Recording, sigma: number): Recording {
  const n = rec.frames.length;
  const half = Math.ceil(3 * sigma);
  const frames = rec.frames.map((f, i): RecordedFrame => {
    const lo = Math.max(0, i - half);
    const hi = Math.min(n - 1, i + half);
    const w = (j: number) => Math.exp(-0.5 * ((j - i) / sigma) ** 2);
    const at = (pick: (g: RecordedFrame) => number) => localQuadratic((j) => pick(rec.frames[j]!), i, lo, hi, w);
    const vec = (key: 'eye' | 'forward' | 'up') => [0, 1, 2].map((k) => at((g) => g[key][k]!)) as [number, number, number];
    const view = orthonormalView(vec('forward'), vec('up')) ?? { forward: f.forward, up: f.up };
    return { ...f, eye: vec('eye'), ...view, vfov: at((g) => g.vfov) };
  });
  return { ...rec, frames };
}

/** The POIs of `poi` carried to the smoothed frames: the same distance along each frame's (smoothed) view. */
function poiAlong(smoothed: Recording, poi: PoiChoice): PoiChoice {
  const d = poi.offsets.map(length);
  return {
    ...poi,
    offsets: smoothed.frames.map((f, i) => scale(f.forward, -d[i]!)),
    pois: smoothed.frames.map((f, i) => add(f.eye, scale(f.forward, d[i]!))),
  };
}

/** The fit with its deviations measured against `raw` (recorded layout) instead of what was fitted. */
function againstRaw(core: CaptureFitter, fitted: FittedRecording, rec: Recording, raw: Float64Array): KeyframeFit {
  const { document } = fitted;
  const times = Float64Array.from(rec.frames.map((f) => f.time));
  const path = recordedFromSamples(core.samplePath(document.keyframes, document.settings, times), document.settings.aspect);
  const deviations = core.cameraDeviations(path, raw, document.settings);
  const worst = max(deviations);
  return { ...fitted.fit, worst, worstIndex: deviations.indexOf(worst), deviations };
}

/** Fits a capture (module docs): the fewest keyframes whose path stays within `options.tolerance` of every raw pose. */
export function fitCapture(core: CaptureFitter, rec: Recording, poi: PoiChoice, options: FitRecordingOptions): FittedCapture {
  const raw = packRecording(rec, poi);
  const tolerance = options.tolerance;
  let best: FittedCapture = { ...fitRecording(core, rec, poi, options, raw), smoothing: 0 };
  for (const sigma of SMOOTHING_SIGMAS) {
    if (sigma === 0 || rec.frames.length < 5) continue;
    const smoothed = smoothRecording(rec, sigma);
    const smoothedPoi = poiAlong(smoothed, poi);
    const packed = packRecording(smoothed, smoothedPoi);
    const settings = best.document.settings;
    const alone = max(core.cameraDeviations(packed, raw, settings));
    if (!(alone <= SMOOTHING_SHARE * tolerance)) continue;
    const fitted = fitRecording(core, smoothed, smoothedPoi, { ...options, tolerance: tolerance - alone }, packed);
    const fit = againstRaw(core, fitted, rec, raw);
    if (fit.worst > tolerance) continue;
    if (fit.keys.length < best.fit.keys.length || (fit.keys.length === best.fit.keys.length && fit.worst < best.fit.worst)) {
      best = { document: fitted.document, fit, precision: fitted.precision, smoothing: sigma };
    }
  }
  return best;
}
