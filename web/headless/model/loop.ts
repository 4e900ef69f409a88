/**
 * Closed paths ("Loop path", `settings.loop`): turning a loop on and off, its
 * default closing duration, and the edits that must keep the loop's end where
 * it was (redistributed times, keyframes inserted into the closing segment).
 * Pure document edits like edit.ts.
 *
 * The closing segment's duration when a loop is made (our rule): the time the
 * document's knot spacing (`settings.parametrization`) gives the pair last → first
 * at the path's mean pace, i.e. closing = w_close · (t_last − t_first) / Σ w_i with
 * w = (geodesic distance)^α over the open path's segments (α = 0 uniform, ½
 * centripetal, 1 chordal). With uniform spacing that is the mean segment duration;
 * an orbit's evenly spaced keyframes get a closing segment as long as the others.
 * It is then rounded to whole frames, so the loop lasts a whole number of frames
 * and a video of it repeats seamlessly. The weights come from the core
 * (`redistributeTimes` of the closed path: its intervals are ∝ w).
 */
import { loopClosing, pathEnd } from './time';
import type { CameraDocument, Keyframe } from './schema';
import { setKeyframeTimes } from './edit';

/** The closing duration of the rule above, from the closed path's redistributed times (n + 1: the keyframes' and the loop end). */
export function closingFromSpacing(keys: readonly Keyframe[], spacedTimes: readonly number[] | null, fps: number): number {
  const n = keys.length;
  const span = keys[n - 1]!.time - keys[0]!.time;
  let closing = span / Math.max(1, n - 1);
  if (spacedTimes && spacedTimes.length === n + 1) {
    const open = spacedTimes[n - 1]! - spacedTimes[0]!;
    const close = spacedTimes[n]! - spacedTimes[n - 1]!;
    if (open > 0 && close > 0 && Number.isFinite(close / open)) closing = (close / open) * span;
  }
  return roundToWholeLoop(keys, closing, fps);
}

/** `closing` adjusted (by less than a frame, at least one frame) so the loop lasts a whole number of frames at `fps`. */
export function roundToWholeLoop(keys: readonly Keyframe[], closing: number, fps: number): number {
  const start = keys[0]!.time;
  const last = keys[keys.length - 1]!.time;
  const frames = Math.max(Math.round((last + closing - start) * fps), Math.floor((last - start) * fps + 1e-9) + 1);
  const rounded = start + frames / fps - last;
  return rounded > 0 ? rounded : closing;
}

/** The document with the loop on (closing seconds) or off (null). */
export function setLoop(doc: CameraDocument, closing: number | null): CameraDocument {
  const { loop: _old, ...rest } = doc.settings;
  return { ...doc, settings: closing === null ? rest : { ...rest, loop: { closing } } };
}

/**
 * Keyframe times for a document, as "Redistribute times" returns them: n times, or for
 * a loop n + 1 (the last is the loop end, kept), which also sets the closing duration.
 * Returns the input document when the times do not fit.
 */
export function setTimesKeepingLoop(doc: CameraDocument, times: readonly number[]): CameraDocument {
  const n = doc.keyframes.length;
  if (loopClosing(doc.keyframes, doc.settings) === null || times.length !== n + 1) return setKeyframeTimes(doc, times);
  const closing = times[n]! - times[n - 1]!;
  if (!(closing > 0)) return doc;
  const next = setKeyframeTimes(doc, times.slice(0, n));
  return next === doc ? doc : setLoop(next, closing);
}

/**
 * After keyframes were added to a loop (e.g. by Fix gaps, inside the closing segment):
 * the closing duration that keeps the loop's end of `before`. Unchanged for an open path.
 */
export function keepLoopEnd(before: CameraDocument, after: CameraDocument): CameraDocument {
  if (loopClosing(before.keyframes, before.settings) === null || after.keyframes.length < 2) return after;
  const end = pathEnd(before.keyframes, before.settings);
  const closing = end - after.keyframes[after.keyframes.length - 1]!.time;
  return closing > 0 ? setLoop(after, closing) : after;
}
