/**
 * A recording with its POIs → the fewest keyframes (core-rs/src/fit/mod.rs, through the facade)
 * → a normal camera document: one keyframe per chosen recorded camera, at its time, with
 * its eye, POI, up and FOV; the recording's fps; the file's aspect when it has one. A file
 * whose own precision is coarser than the tolerance (float32 glTF far from the origin) is
 * fitted to PRECISION_MARGIN × its noise floor instead, and says so.
 */
import { packRecorded, type KeyframeFit } from '../core/fit';
import { sampleCount, sampleOffset, sampleQuaternion, sampleTime, samplePoi } from '../core/layout';
import { cameraForward, cameraUp } from '../export/pose';
import { createDocument, LIMITS, type CameraDocument, type Keyframe, type SceneRef, type Settings } from '../model/document';
import type { PoiChoice } from './poi';
import type { Recording } from './recording';
import { add, scale, sub } from './vec';

/** What fitting needs from the core facade (web/headless/core `Core`). */
export interface KeyframeFitter {
  fitKeyframes(recorded: Float64Array, settings: Pick<Settings, 'rho' | 'aspect'>, options: { tolerance: number; maxKeys: number }): KeyframeFit;
}

export interface FitRecordingOptions {
  tolerance: number;
  /** At most this many keyframes; default and ceiling: the document's limit (1000). */
  maxKeys?: number;
  /** The document's scene reference. */
  scene: SceneRef;
  /** Output aspect when the recording has none (e.g. the current document's). */
  aspect: number;
}

export interface FittedRecording {
  document: CameraDocument;
  fit: KeyframeFit;
  /**
   * Set when the file's own precision is coarser than the tolerance asked for: the
   * tolerance the fit used instead (metric units) and a sentence saying so ("the file's
   * float32 positions limit the fit to …"). The fit never chases the file's rounding.
   */
  precision: { tolerance: number; floor: number; message: string } | null;
}

/**
 * The fit needs this much room above the file's rounding: a keyframe's own recorded camera
 * is off by up to the rounding, and so is every camera it is compared with.
 */
export const PRECISION_MARGIN = 3;

/**
 * The recording's noise floor, metric units: the largest deviation its number format can
 * cause by itself — per frame the eye's rounding (`eyePrecision`, scene units) over the view
 * width at the POI (the metric's unit of pan, s = |eye − POI| / f) — 0 when the file is exact.
 */
export function precisionFloor(rec: Recording, poi: PoiChoice, aspect: number): number {
  let floor = 0;
  rec.frames.forEach((f, i) => {
    if (!f.eyePrecision) return;
    const o = poi.offsets[i]!;
    const distance = Math.hypot(o[0], o[1], o[2]);
    const focal = 1 / (2 * aspect * Math.tan(f.vfov / 2));
    if (distance > 0) floor = Math.max(floor, (f.eyePrecision * focal) / distance);
  });
  return floor;
}

const DEG = 180 / Math.PI;

/** The recording in the core's recorded-camera layout (POI + eye offset). */
export function packRecording(rec: Recording, poi: PoiChoice): Float64Array {
  return packRecorded(rec.frames.map((f, i) => ({ time: f.time, poi: poi.pois[i]!, offset: poi.offsets[i]!, up: f.up, vfov: f.vfov })));
}

/** The document's settings for a recording: its fps (within the document's limits) and aspect. */
export function recordingSettings(rec: Recording, fallbackAspect: number): { fps: number; aspect: number } {
  const fps = Math.min(LIMITS.fpsMax, Math.max(LIMITS.fpsMin, rec.fps));
  const aspect = Math.min(LIMITS.aspectMax, Math.max(LIMITS.aspectMin, rec.aspect ?? fallbackAspect));
  return { fps, aspect };
}

/** Fits and builds the document. Throws the core's error on cameras it rejects. */
export function fitRecording(core: KeyframeFitter, rec: Recording, poi: PoiChoice, options: FitRecordingOptions, packed = packRecording(rec, poi)): FittedRecording {
  const base = createDocument(options.scene);
  const settings = { ...base.settings, ...recordingSettings(rec, options.aspect) };
  const maxKeys = Math.min(LIMITS.maxKeyframes, Math.max(2, Math.floor(options.maxKeys ?? LIMITS.maxKeyframes)));
  const floor = precisionFloor(rec, poi, settings.aspect);
  const tolerance = Math.max(options.tolerance, PRECISION_MARGIN * floor);
  const precision = tolerance > options.tolerance
    ? { tolerance, floor, message: `The file's ${rec.format === 'gltf' ? 'float32 ' : ''}positions limit the fit to ${tolerance.toExponential(2)} (their rounding alone moves the view by up to ${floor.toExponential(2)}); it does not chase that noise.` }
    : null;
  const fit = core.fitKeyframes(packed, settings, { tolerance, maxKeys });
  const keyframes: Keyframe[] = fit.keys.map((index, k) => {
    const f = rec.frames[index]!;
    const offset = poi.offsets[index]!;
    // The fit may slide the POI along the view ray: `depth` times the chosen distance. The
    // eye stays at POI + offset; the new POI is reached from the old one without forming the
    // absolute eye, so the offset keeps its precision at any zoom.
    const depth = fit.depths[k]!;
    return { id: `k${k + 1}`, time: f.time, poi: add(poi.pois[index]!, scale(offset, 1 - depth)), eyeOffset: scale(offset, depth), up: f.up, fov: f.vfov * DEG, origin: 'user' };
  });
  return { document: { ...base, settings, keyframes }, fit, precision };
}

/** Core samples (stride SAMPLE_STRIDE) as recorded cameras: POI = m, eye offset = −f·s·forward (exact at any zoom). */
export function recordedFromSamples(samples: Float64Array, aspect: number): Float64Array {
  return packRecorded(
    Array.from({ length: sampleCount(samples) }, (_, i) => {
      const q = sampleQuaternion(samples, i);
      const vfov = samples[sampleOffset(i, 'vfov')]!;
      const f = 1 / (2 * aspect * Math.tan(vfov / 2));
      const s = samples[sampleOffset(i, 'scale')]!;
      return { time: sampleTime(samples, i), poi: samplePoi(samples, i), offset: scale(cameraForward(q), -f * s), up: cameraUp(q), vfov };
    }),
  );
}
