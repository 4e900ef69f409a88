/**
 * Round trips as a user makes them: every sample document → Export (glTF, .gsc, CSV) →
 * Import camera path (with the sample scene loaded, as in the editor, so POIs come from the
 * scene surface; CSV brings its own) → the fitted document's path, sampled by the core at
 * every frame, stays within the tolerance of the recording — and of the original path up to
 * what the file itself lost (float32 in glTF) — with at most twice the original keyframes.
 *
 * `.gsc` has no field of view, so its documents get one FOV (the first keyframe's) before
 * export, and the import assumes that FOV (a Gaia Sky user keeps one FOV too).
 *
 * Two cases are held to the tolerance with their keyframe count logged, not bounded:
 * - `fig4-gap` (paper Fig. 4): its path jumps; after Fix gaps the repair keyframe sits
 *   between two frames, 1.6 frames before the next keyframe, where no recorded sample can
 *   stand in for it, so the fit needs dense keyframes there (about 31; also measured
 *   without Fix gaps, where the recording itself jumps).
 * - `solar` as glTF: too large for float32 even with the origin shift (the exporter warns
 *   and recommends CSV/JSON); the recording's jitter near the planet hides one keyframe's
 *   kink and costs keyframes. Its .gsc and CSV round trips are exact.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import { loadCoreSync, DEFAULT_FIT_TOLERANCE } from '../core/index';
import { exportBytes, exportDocument, frameTimes } from '../export/exportDocument';
import { addKeyframe } from '../model/edit';
import { parseDocument, type CameraDocument } from '../model/document';
import { fitRecording, packRecording } from './fitRecording';
import { openRecording } from './openRecording';
import { choosePoi } from './poi';
import { recordedFromSamples, RECORDED_STRIDE, sampleSceneSurface } from './testing';

const root = new URL('../../../', import.meta.url).pathname;
const core = loadCoreSync(readFileSync(`${root}web/headless/core/pkg/optflowcam_core_bg.wasm`));
const SAMPLES = ['tabletop', 'gallery', 'rover', 'fig4-gap', 'deep-zoom', 'solar'];
const TOLERANCE = DEFAULT_FIT_TOLERANCE;
/** Relative slack for re-sampling the fitted document (its eyes are stored as absolute f64 coordinates). */
const RESAMPLING = 1e-3;

function sampleDocument(id: string): CameraDocument {
  const parsed = parseDocument(JSON.parse(readFileSync(`${root}public/scenes/${id}.json`, 'utf8')).document);
  if (!parsed.ok) throw new Error(`${id}: ${JSON.stringify(parsed.issues)}`);
  return parsed.document;
}

/** The document after the editor's Fix gaps. */
function gapsFixed(doc: CameraDocument): CameraDocument {
  let next = doc;
  for (const k of core.fixGaps(doc.keyframes, doc.settings).inserted) {
    next = addKeyframe(next, { time: k.time, poi: k.poi, eyeOffset: k.eyeOffset, up: k.up, fov: k.fov, origin: 'inserted' }).document;
  }
  return next;
}

/** The scene surface along the view rays, per sample (the formats record the same eyes and views). */
const surfaces = new Map<string, ReturnType<typeof sampleSceneSurface>>();
function surfaceOf(id: string, rec: Parameters<typeof sampleSceneSurface>[1]): ReturnType<typeof sampleSceneSurface> {
  if (!surfaces.has(id)) surfaces.set(id, sampleSceneSurface(id, rec));
  return surfaces.get(id)!;
}

const max = (a: Float64Array) => a.reduce((m, v) => Math.max(m, v), 0);

interface RoundTrip {
  keys: number;
  originalKeys: number;
  /** The fitted document's path vs the recording, and vs the original path. */
  toRecording: number;
  toOriginal: number;
  /** What the file lost: the recording vs the original path. */
  fileLoss: number;
  lossy: boolean;
  /** The tolerance the fit used: TOLERANCE, or the file's precision limit when that is coarser (float32 glTF). */
  tolerance: number;
}

function roundTrip(source: CameraDocument, format: 'glb' | 'gsc' | 'csv'): RoundTrip {
  const doc = format === 'gsc' ? { ...source, keyframes: source.keyframes.map((k) => ({ ...k, fov: source.keyframes[0]!.fov })) } : source;
  const plain = exportDocument(doc, core, format);
  const lossy = plain.warnings.length > 0;
  const exported = lossy ? exportDocument(doc, core, format, { originShift: true }) : plain;
  const bytes = exportBytes(exported);
  const rec = openRecording(`shot.${format}`, bytes).record(0, { gscFovDeg: doc.keyframes[0]!.fov });
  const id = doc.scene.kind === 'sample' ? doc.scene.id : '';
  const poi = choosePoi(rec, { surface: surfaceOf(id, rec) });
  const { document: fitted, fit, precision } = fitRecording(core, rec, poi, { tolerance: TOLERANCE, scene: doc.scene, aspect: doc.settings.aspect });
  expect(parseDocument(fitted).ok, 'the import is a valid document').toBe(true);
  // The fitted document as the editor and the exporters sample it, at every recorded frame.
  const times = Float64Array.from(rec.frames.map((f) => f.time));
  const fittedPath = recordedFromSamples(core.samplePath(fitted.keyframes, fitted.settings, times), fitted.settings.aspect);
  const original = recordedFromSamples(core.samplePath(doc.keyframes, doc.settings, frameTimes(doc, doc.settings.fps)), doc.settings.aspect);
  expect(original.length / RECORDED_STRIDE).toBe(rec.frames.length);
  const recorded = packRecording(rec, poi);
  const result = {
    keys: fit.keys.length,
    originalKeys: doc.keyframes.length,
    toRecording: max(core.cameraDeviations(fittedPath, recorded, fitted.settings)),
    toOriginal: max(core.cameraDeviations(fittedPath, original, fitted.settings)),
    fileLoss: max(core.cameraDeviations(recorded, original, fitted.settings)),
    lossy,
    tolerance: precision?.tolerance ?? TOLERANCE,
  };
  if (precision) console.log(`${format} ${id}: ${precision.message}`);
  console.log(`${format} ${id}: ${result.originalKeys} → ${result.keys} keyframes; worst deviation ${result.toRecording.toExponential(2)} from the recording, ${result.toOriginal.toExponential(2)} from the original (file loss ${result.fileLoss.toExponential(2)}); ${poi.rule}; ${rec.frames.length} frames`);
  return result;
}

describe.each(['glb', 'gsc', 'csv'] as const)('%s → Import camera path', (format) => {
  test.each(SAMPLES)('%s', (id) => {
    const doc = id === 'fig4-gap' ? gapsFixed(sampleDocument(id)) : sampleDocument(id);
    const r = roundTrip(doc, format);
    // Only a lossy (float32) file may raise the tolerance, to its own precision limit.
    if (!r.lossy) expect(r.tolerance).toBe(TOLERANCE);
    expect(r.toRecording, 'fitted path vs the recording, at every frame').toBeLessThanOrEqual(r.tolerance * (1 + RESAMPLING));
    expect(r.toOriginal, 'fitted path vs the original, at every frame').toBeLessThanOrEqual(r.tolerance * (1 + RESAMPLING) + r.fileLoss);
    if (!r.lossy && id !== 'fig4-gap') expect(r.keys, 'keyframes, at most twice the original').toBeLessThanOrEqual(2 * r.originalKeys);
  });
});

test('a recorded jump (fig4-gap without Fix gaps) is reproduced within the tolerance', () => {
  const r = roundTrip(sampleDocument('fig4-gap'), 'csv');
  expect(r.toRecording).toBeLessThanOrEqual(TOLERANCE * (1 + RESAMPLING));
});
