/**
 * One entry point from a camera document to an export file, shared by the editor and the
 * headless CLI: sample the path at every frame, then write the chosen format.
 *
 * Frames: frame i is at `first key time + i / fps`, for i = 0 … floor(duration·fps) (the
 * model's `frameCount`); the last keyframe is exported only when it falls on a frame.
 *
 * Timing: frame times are *playback* times. `doc.settings.timing` (constant perceived speed,
 * ease in/out; web/analysis/timing.ts) maps each to the path time that is sampled, and the
 * written time column is the playback time — so every export plays like the editor's preview.
 * Keyframe timing without easing samples the frame times directly (the identity).
 */
import type { CameraDocument, Keyframe, Settings } from '../model/document';
import { buildTimeWarp, samplePlayback } from '../analysis/timing';
import type { Core } from '../core/index';
import { writeBakedCsv, writeBakedJson } from './baked';
import { writeEmbeddedGltf, writeGlb } from './gltf';
import { writeGsc, type GscOptions } from './gsc';
import { sampleCount } from './pose';

export type ExportFormat = 'glb' | 'gltf' | 'csv' | 'json' | 'gsc';
export const EXPORT_FORMATS: readonly ExportFormat[] = ['glb', 'gltf', 'csv', 'json', 'gsc'];

/**
 * What exporting needs from the core facade (web/core `Core`): `samplePath`, and
 * `path` to measure the path (its arc length, by image-flow speed) for
 * constant-speed timing (a sampler without it can export keyframe timing only).
 */
export interface PathSampler {
  samplePath(keys: readonly Keyframe[], settings: Settings, times: Float64Array): Float64Array;
  path?: Core['path'];
}

export interface ExportOptions {
  /** Frames per second; default the document's `settings.fps`. */
  fps?: number;
  /** glTF only: subtract the last POI from all eyes (see gltf.ts). */
  originShift?: boolean;
  /** .gsc only: scene units → Gaia Sky internal units, origin, epoch. */
  gsc?: Omit<GscOptions, 'fps'>;
}

export interface ExportResult {
  /** File content: text formats as a string, .glb as bytes. */
  content: string | Uint8Array;
  mimeType: string;
  extension: ExportFormat;
  frames: number;
  fps: number;
  warnings: string[];
}

const MIME: Record<ExportFormat, string> = {
  glb: 'model/gltf-binary', gltf: 'model/gltf+json', csv: 'text/csv', json: 'application/json', gsc: 'text/plain',
};

/** Times of every frame, seconds (see module comment). */
export function frameTimes(doc: CameraDocument, fps: number): Float64Array {
  const keys = doc.keyframes;
  if (keys.length < 2) return new Float64Array(0);
  const first = keys[0]!.time;
  const last = keys[keys.length - 1]!.time;
  // The tolerance keeps a last key that lies on a frame despite rounding (e.g. 0.1·30).
  const count = Math.floor((last - first) * fps + 1e-9) + 1;
  return Float64Array.from({ length: count }, (_, i) => Math.min(first + i / fps, last));
}

/** The path at every frame's playback time (layout SAMPLE_STRIDE, time field = playback time). */
function sampleFrames(doc: CameraDocument, core: PathSampler, fps: number): Float64Array {
  const settings = { ...doc.settings, fps };
  const times = frameTimes(doc, fps);
  const { mode, ease } = settings.timing;
  if (mode === 'keyframes' && ease === 'none') return core.samplePath(doc.keyframes, settings, times);
  if (!core.path) {
    if (mode === 'constant-speed') {
      throw new RangeError('settings.timing.mode "constant-speed" needs the core to measure the path by its imageFlowSpeed (core.path); this sampler has none');
    }
    return samplePlayback(core, doc.keyframes, settings, buildTimeWarp(null, doc.keyframes, settings), times);
  }
  // One path in the core for the measurement and every frame.
  const path = core.path(doc.keyframes, settings);
  try {
    return samplePlayback(path, doc.keyframes, settings, buildTimeWarp(path, doc.keyframes, settings), times);
  } finally {
    path.free();
  }
}

/**
 * The camera of every exported frame (layout SAMPLE_STRIDE, time field = playback time) at
 * `fps` (default the document's): what every export writes and the video renderer draws.
 * Throws (CoreError / RangeError) with a message on unusable input.
 */
export function sampleExportFrames(doc: CameraDocument, core: PathSampler, fps = doc.settings.fps): Float64Array {
  if (!(fps > 0) || !Number.isFinite(fps)) throw new RangeError(`fps must be a positive number, got ${fps}`);
  if (doc.keyframes.length < 2) throw new RangeError(`the document has ${doc.keyframes.length} keyframe(s); a path needs at least 2`);
  return sampleFrames(doc, core, fps);
}

/** Samples and writes. Throws (CoreError / RangeError) with a message on unusable input. */
export function exportDocument(doc: CameraDocument, core: PathSampler, format: ExportFormat, options: ExportOptions = {}): ExportResult {
  const fps = options.fps ?? doc.settings.fps;
  const samples = sampleExportFrames(doc, core, fps);
  const frames = sampleCount(samples);
  const base = { mimeType: MIME[format], extension: format, frames, fps };
  const gltfOptions = { aspect: doc.settings.aspect, originShift: options.originShift ?? false };
  switch (format) {
    case 'glb': {
      const r = writeGlb(samples, gltfOptions);
      return { ...base, content: r.bytes, warnings: r.warnings };
    }
    case 'gltf': {
      const r = writeEmbeddedGltf(samples, gltfOptions);
      return { ...base, content: r.text, warnings: r.warnings };
    }
    case 'csv':
      return { ...base, content: writeBakedCsv(samples, fps), warnings: [] };
    case 'json':
      return { ...base, content: writeBakedJson(samples, fps), warnings: [] };
    case 'gsc':
      return { ...base, content: writeGsc(samples, { ...options.gsc, fps }), warnings: [] };
  }
}
