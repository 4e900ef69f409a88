/**
 * One entry point from a camera document to an export file, shared by the editor and the
 * headless CLI: sample the path at every frame, then write the chosen format.
 *
 * Frames: frame i is at `first key time + i / fps`, for i = 0 … floor(playback duration·fps);
 * the end is exported only when it falls on a frame. Playback lasts from the first keyframe
 * time to the path's end plus every hold (and what a speed limit adds: the warp's end); the
 * path's end is the last keyframe time, or a loop's end, which is never exported (it is the
 * first frame again: a loop's frames stop one step before it, model/time.ts `framesAt`).
 *
 * Timing: frame times are *playback* times. The document's timing (constant perceived speed,
 * holds, eases, the speed limit; web/headless/analysis/timing.ts) maps each to the path time that is
 * sampled, and the written time column is the playback time — so every export plays like the
 * editor's preview. Keyframe timing without holds or eases samples the frame times directly
 * (the identity).
 *
 * Bounded work: the frame count is checked against {@link MAX_EXPORT_FRAMES} before
 * anything is allocated (a valid 1e6 s path at 240 fps would otherwise need gigabytes),
 * text formats come out in parts (`ExportResult.parts`, streamed by the CLI), and the
 * samples are checked before writing: no export ever holds a non-finite number.
 */
import type { CameraDocument, Keyframe, Settings } from '../model/document';
import { buildTimeWarp, samplePlayback } from '../analysis/timing';
import type { Core } from '../core/index';
import { checkFiniteSamples } from '../core/finiteSamples';
import { errorMessage } from '../model/errors';
import { framesAt, loopClosing, playbackRange } from '../model/time';
import { bakedCsvParts, bakedJsonParts } from './baked';
import { gltfPrecisionWarnings, writeEmbeddedGltf, writeGlb } from './gltf';
import { gscParts, type GscOptions } from './gsc';
import { nerfstudioParts } from './nerfstudio';
import { sampleCount } from './pose';
import { eyeOf } from '../model/keyframeCamera';

export type ExportFormat = 'glb' | 'gltf' | 'csv' | 'json' | 'gsc' | 'nerfstudio';
export const EXPORT_FORMATS: readonly ExportFormat[] = ['glb', 'gltf', 'csv', 'json', 'gsc', 'nerfstudio'];

/**
 * What exporting needs from the core facade (web/headless/core `Core`): `samplePath`, and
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
  /** glTF only: a scene `.glb` to include with the camera (sceneMerge.ts). */
  scene?: Uint8Array;
  /** .gsc only: scene units → Gaia Sky internal units, origin, epoch. */
  gsc?: Omit<GscOptions, 'fps'>;
  /** nerfstudio camera_path.json only: `render_height` in pixels (default 1080; the width follows the aspect). */
  renderHeight?: number;
}

export interface ExportResult {
  /**
   * The file's content in order, a fresh iteration each call: text formats as strings of a
   * thousand frames each (made as they are read), .glb as one byte array. Write or join
   * them (see {@link exportText}); never one giant string.
   */
  parts(): Iterable<string | Uint8Array>;
  mimeType: string;
  extension: ExportFormat;
  frames: number;
  fps: number;
  warnings: string[];
}

const MIME: Record<ExportFormat, string> = {
  glb: 'model/gltf-binary', gltf: 'model/gltf+json', csv: 'text/csv', json: 'application/json', gsc: 'text/plain', nerfstudio: 'application/json',
};

/**
 * Most frames one export writes (9 h 15 min at 30 fps, 69 min at 240 fps): about 36 MB of
 * glTF, 330 MB of CSV. A longer export is refused before anything is sampled.
 */
export const MAX_EXPORT_FRAMES = 1_000_000;

/** An export refused before any work because of its size; the message names the limit. */
export class ExportLimitError extends RangeError {
  override name = 'ExportLimitError';
}

/**
 * Frames an export of `doc` at `fps` writes: floor(playback duration·fps) + 1 (a loop:
 * ceil(playback duration·fps), its end being its first frame again), 0 with fewer than 2
 * keyframes (model/time.ts `framesAt`). Playback is `range` (the time warp's [start, end])
 * or the document's stated range (model/time.ts `playbackRange`: keyframe times, a loop's
 * closing and every hold).
 */
export function exportFrameCount(doc: CameraDocument, fps: number, range: readonly [number, number] = playbackRange(doc)): number {
  return doc.keyframes.length < 2 ? 0 : framesAt(doc, fps, range[1] - range[0]);
}

/** Why an export of `doc` at `fps` is refused for its size, or null when it fits (range as for {@link exportFrameCount}). */
export function exportLimitProblem(doc: CameraDocument, fps: number, range: readonly [number, number] = playbackRange(doc)): string | null {
  const frames = exportFrameCount(doc, fps, range);
  if (frames <= MAX_EXPORT_FRAMES) return null;
  const seconds = range[1] - range[0];
  const count = (n: number) => n.toLocaleString('en-US');
  return `this path is ${count(frames)} frames long (${count(seconds)} s at ${fps} fps), and an export holds at most ${count(MAX_EXPORT_FRAMES)} frames; lower the frame rate or shorten the path`;
}

/** Times of every frame, seconds (see module comment), over `range` as for {@link exportFrameCount}. Throws ExportLimitError beyond MAX_EXPORT_FRAMES. */
export function frameTimes(doc: CameraDocument, fps: number, range: readonly [number, number] = playbackRange(doc)): Float64Array {
  const problem = exportLimitProblem(doc, fps, range);
  if (problem) throw new ExportLimitError(problem);
  const count = exportFrameCount(doc, fps, range);
  if (count === 0) return new Float64Array(0);
  const [first, last] = range;
  return Float64Array.from({ length: count }, (_, i) => Math.min(first + i / fps, last));
}

/** `times` within [warp.start, warp.end]: clamped, or for a loop wrapped by its period. */
function withinPlayback(times: Float64Array, warp: { start: number; end: number }, loop: boolean): Float64Array {
  const { start, end } = warp;
  const period = end - start;
  return times.map((u) => {
    if (u >= start && u <= end) return u;
    if (!loop || !(period > 0)) return Math.min(end, Math.max(start, u));
    const w = start + ((((u - start) % period) + period) % period);
    return Math.min(end, Math.max(start, w));
  });
}

/** Whether `doc`'s timing needs the path measured (constant speed, a speed limit). */
function needsMeasuring(doc: CameraDocument): boolean {
  const { mode, maxSpeed } = doc.settings.timing;
  return mode === 'constant-speed' || maxSpeed !== undefined;
}

/** Sampled frames, and when (playback time, seconds) the camera is at each keyframe. */
interface SampledFrames {
  samples: Float64Array;
  keyTimes: number[];
}

/** The path at every frame's playback time (layout SAMPLE_STRIDE, time field = playback time); only finite cameras. */
function sampleFrames(doc: CameraDocument, core: PathSampler, fps: number): SampledFrames {
  return sampleTimes(doc, core, fps, null);
}

/**
 * The camera at any playback `times` (seconds), with the document's timing as for its
 * frames: the motion-blur sub-frames of the video renderer. A time outside playback (the
 * first keyframe time to the warp's end) is the end it passes, or for a loop the time one
 * period later or earlier (a loop plays on repeat: past its end comes its start again), so
 * a blurred first or last frame of a loop is blurred across the seam. The samples' time
 * field is that time within playback. Throws as {@link sampleExportFrames}.
 */
export function samplePlaybackTimes(doc: CameraDocument, core: PathSampler, times: Float64Array): Float64Array {
  checkInput(doc, doc.settings.fps);
  return sampleTimes(doc, core, doc.settings.fps, times).samples;
}

/** The path at playback `given` times, or at every frame's (null: {@link frameTimes} over the warp's range). */
function sampleTimes(doc: CameraDocument, core: PathSampler, fps: number, given: Float64Array | null): SampledFrames {
  const settings = { ...doc.settings, fps };
  if (needsMeasuring(doc) && !core.path) {
    throw new RangeError(`${doc.settings.timing.mode === 'constant-speed' ? 'settings.timing.mode "constant-speed"' : 'settings.timing.maxSpeed'} needs the core to measure the path by its imageFlowSpeed (core.path); this sampler has none`);
  }
  // The frame count is checked before the core builds anything (for a speed limit, again on the warp's range).
  if (!given) frameTimes(doc, fps);
  // One path in the core for the measurement and every frame.
  const path = needsMeasuring(doc) ? core.path!(doc.keyframes, settings) : null;
  try {
    const warp = buildTimeWarp(path, doc.keyframes, settings);
    const times = given ? withinPlayback(given, warp, loopClosing(doc.keyframes, doc.settings) !== null) : frameTimes(doc, fps, [warp.start, warp.end]);
    const samples = warp.identity ? core.samplePath(doc.keyframes, settings, times) : samplePlayback(path ?? core, doc.keyframes, settings, warp, times);
    checkFiniteSamples(samples, doc.keyframes, warp.identity ? undefined : (u) => warp.pathTime(u));
    return { samples, keyTimes: doc.keyframes.map((_, i) => warp.playbackTimeOfKey(i)) };
  } finally {
    path?.free();
  }
}

/**
 * The camera of every exported frame (layout SAMPLE_STRIDE, time field = playback time) at
 * `fps` (default the document's): what every export writes and the video renderer draws.
 * Bounded and finite: throws ExportLimitError (over MAX_EXPORT_FRAMES, before any work),
 * NonFiniteCameraError (no valid camera somewhere), the core's CoreError, or RangeError.
 */
export function sampleExportFrames(doc: CameraDocument, core: PathSampler, fps = doc.settings.fps): Float64Array {
  checkInput(doc, fps);
  return sampleFrames(doc, core, fps).samples;
}

function checkInput(doc: CameraDocument, fps: number): void {
  if (!(fps > 0) || !Number.isFinite(fps)) throw new RangeError(`fps must be a positive number, got ${fps}`);
  if (doc.keyframes.length < 2) throw new RangeError(`the document has ${doc.keyframes.length} keyframe(s); a path needs at least 2`);
}

/**
 * Samples and writes. Throws with a message on unusable input: ExportLimitError (too many
 * frames, before any work), NonFiniteCameraError (the path has no valid camera somewhere),
 * the core's CoreError, RangeError.
 */
export function exportDocument(doc: CameraDocument, core: PathSampler, format: ExportFormat, options: ExportOptions = {}): ExportResult {
  const fps = options.fps ?? doc.settings.fps;
  checkInput(doc, fps);
  const { samples, keyTimes } = sampleFrames(doc, core, fps);
  const frames = sampleCount(samples);
  const base = { mimeType: MIME[format], extension: format, frames, fps };
  const gltfOptions = { aspect: doc.settings.aspect, originShift: options.originShift ?? false, ...(options.scene ? { scene: options.scene } : {}) };
  switch (format) {
    case 'glb': {
      const r = writeGlb(samples, gltfOptions);
      return { ...base, parts: () => [r.bytes], warnings: r.warnings };
    }
    case 'gltf': {
      const r = writeEmbeddedGltf(samples, gltfOptions);
      return { ...base, parts: () => [r.text], warnings: r.warnings };
    }
    case 'csv':
      return { ...base, parts: () => bakedCsvParts(samples, fps), warnings: [] };
    case 'json':
      return { ...base, parts: () => bakedJsonParts(samples, fps), warnings: [] };
    case 'gsc': {
      const gsc = { ...options.gsc, fps };
      // Options are checked now (the generator would only check them when first read).
      gscParts(samples, gsc).next();
      return { ...base, parts: () => gscParts(samples, gsc), warnings: [] };
    }
    case 'nerfstudio': {
      // Our keyframes in nerfstudio's `keyframes`, at the playback times the video shows them.
      const keys = doc.keyframes.map((k, i) => ({ time: keyTimes[i]!, eye: eyeOf(k), forward: cameraForwardOf(k.eyeOffset), up: k.up, fovDeg: k.fov }));
      const ns = { fps, aspect: doc.settings.aspect, renderHeight: options.renderHeight, keys };
      nerfstudioParts(samples, ns).next(); // options are checked now
      return { ...base, parts: () => nerfstudioParts(samples, ns), warnings: [] };
    }
  }
}

/** The unit view direction of a keyframe: from the eye to the POI, −offset / |offset|. */
function cameraForwardOf(offset: readonly [number, number, number]): [number, number, number] {
  const n = Math.hypot(offset[0], offset[1], offset[2]);
  return [-offset[0] / n, -offset[1] / n, -offset[2] / n];
}

/** The text of a text export (small paths and tests; a long export should be written part by part). */
export function exportText(result: ExportResult): string {
  let text = '';
  for (const part of result.parts()) {
    if (typeof part !== 'string') throw new TypeError(`a .${result.extension} export is binary, not text`);
    text += part;
  }
  return text;
}

/** The whole file of `result` as bytes (text as UTF-8): for a file held in memory, e.g. one read back at once. */
export function exportBytes(result: ExportResult): Uint8Array {
  const encoder = new TextEncoder();
  const chunks = [...result.parts()].map((p) => (typeof p === 'string' ? encoder.encode(p) : p));
  if (chunks.length === 1) return chunks[0]!;
  const out = new Uint8Array(chunks.reduce((n, c) => n + c.length, 0));
  let at = 0;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  return out;
}

/** What the export dialog shows before writing anything: one sampling of the frames, bounded by MAX_EXPORT_FRAMES. */
export interface ExportPreview {
  frames: number;
  fps: number;
  /** Why this export is refused (size, a non-finite camera, the core), or null. */
  problem: string | null;
  /** glTF's float32 warning without and with the origin shift (null: precise enough). */
  gltf: { plain: string | null; shifted: string | null };
}

/** Frame count, refusal reason and glTF precision of an export of `doc`, without writing it. Never throws. */
export function previewExport(doc: CameraDocument, core: PathSampler, fps: number = doc.settings.fps): ExportPreview {
  const frames = exportFrameCount(doc, fps);
  const none = { plain: null, shifted: null };
  try {
    checkInput(doc, fps);
    const limit = exportLimitProblem(doc, fps);
    if (limit) return { frames, fps, problem: limit, gltf: none };
    const { samples } = sampleFrames(doc, core, fps);
    return { frames: sampleCount(samples), fps, problem: null, gltf: gltfPrecisionWarnings(samples) };
  } catch (error) {
    return { frames, fps, problem: errorMessage(error), gltf: none };
  }
}
