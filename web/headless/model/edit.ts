/**
 * Pure document edits: each returns a new document and never mutates its input.
 * Keyframes stay sorted by time; untouched keyframes keep their object identity.
 *
 * Edits keep the document valid. A change that would make it invalid (a time
 * another keyframe has, NaN, fov out of range, a zero eye offset, …) or that names
 * an unknown id returns the input document itself (`result === doc`), so a drag
 * onto another keyframe's time simply does not move. Call `validateKeyframe`
 * first to tell the user why; `addKeyframe` and `duplicateKeyframe` also return
 * the issues.
 */
import { newKeyframeId, sortedByTime } from './document';
import {
  DEFAULT_KEY_SPACING,
  ID_PATTERN,
  LIMITS,
  type CameraDocument,
  type DocumentSettings,
  KEY_TIMING_FIELDS,
  type Issue,
  type Keyframe,
  type KeyTiming,
  type Timing,
} from './schema';
import { validateCurrentDocument, validateKeyframe } from './validate';

export type NewKeyframe = Omit<Keyframe, 'id'> & { id?: string };
export interface AddResult {
  /** The new document, or the input document when the keyframe was refused. */
  document: CameraDocument;
  /** Id of the new keyframe ('' when refused). */
  id: string;
  /** Why the keyframe was refused (empty on success). */
  issues: Issue[];
}

/**
 * Adds a keyframe at its time. A given `id` is used when it is valid and unused;
 * otherwise a fresh id is made (the returned `id` is the one used).
 */
export function addKeyframe(doc: CameraDocument, k: NewKeyframe): AddResult {
  if (doc.keyframes.length >= LIMITS.maxKeyframes) {
    return refused(doc, [{ path: 'keyframes', message: `A document holds at most ${LIMITS.maxKeyframes} keyframes.` }]);
  }
  const taken = k.id === undefined || !ID_PATTERN.test(k.id) || doc.keyframes.some((other) => other.id === k.id);
  const id = taken ? newKeyframeId(doc) : k.id!;
  const key: Keyframe = withKeyTiming({ id, time: k.time, poi: k.poi, eyeOffset: k.eyeOffset, up: k.up, fov: k.fov, origin: k.origin }, k);
  const next = withKeyframes(doc, sortedByTime([...doc.keyframes, key]));
  const issues = documentIssues(next);
  return issues.length === 0 ? { document: next, id, issues } : refused(doc, issues);
}

/** Changes fields of one keyframe (the id cannot change); re-sorts when the time changes. */
export function updateKeyframe(doc: CameraDocument, id: string, patch: Partial<Omit<Keyframe, 'id'>>): CameraDocument {
  const index = doc.keyframes.findIndex((k) => k.id === id);
  if (index < 0) return doc;
  const old = doc.keyframes[index]!;
  const changed: Keyframe = withKeyTiming({ ...old, ...patch, id: old.id }, { ...old, ...patch });
  // The rest of the (valid) document is untouched: checking the one keyframe in its
  // context is checking the whole, at the cost of one keyframe (a gizmo drag runs this per pointer move).
  if (validateKeyframe(doc, changed).length > 0) return doc;
  const keys = doc.keyframes.map((k, i) => (i === index ? changed : k));
  return withKeyframes(doc, changed.time === old.time ? keys : sortedByTime(keys));
}

/**
 * `k` with the hold and eases of `timing`: each positive value set, anything else (0,
 * undefined) left out, as validation reads them back.
 */
function withKeyTiming(k: Keyframe, timing: KeyTiming): Keyframe {
  const out: Keyframe = { ...k };
  for (const field of KEY_TIMING_FIELDS) {
    const value = timing[field];
    if (typeof value === 'number' && value > 0) out[field] = value;
    else delete out[field];
  }
  return out;
}

/**
 * Sets the time from keyframe `id` to the next one to `seconds` (> 0) by moving every
 * later keyframe by the same amount, so the other segments keep their durations (a loop's
 * closing segment too: its end moves with the last keyframe). In a loop (settings.loop)
 * the last keyframe's segment is the closing one, back to the first keyframe. The input
 * document when `id` is the last keyframe of an open path, unknown, or the times would
 * leave the allowed range.
 */
export function setSegmentDuration(doc: CameraDocument, id: string, seconds: number): CameraDocument {
  const keys = doc.keyframes;
  const i = keys.findIndex((k) => k.id === id);
  if (i < 0 || !(seconds > 0) || !Number.isFinite(seconds)) return doc;
  if (i === keys.length - 1) return doc.settings.loop && keys.length >= 2 && seconds <= LIMITS.maxTime ? withClosing(doc, seconds) : doc;
  const delta = keys[i]!.time + seconds - keys[i + 1]!.time;
  return setKeyframeTimes(doc, keys.map((k, j) => (j === i + 1 ? keys[i]!.time + seconds : j > i ? k.time + delta : k.time)));
}

/**
 * Keyframe times `seconds` apart from the first keyframe's (nerfstudio's "seconds per
 * transition"; a loop's closing segment takes `seconds` too); the input document when they
 * would leave the range.
 */
export function spaceEvenly(doc: CameraDocument, seconds: number): CameraDocument {
  const keys = doc.keyframes;
  if (keys.length < 2 || !(seconds > 0) || !Number.isFinite(seconds)) return doc;
  const first = keys[0]!.time;
  const times = keys.map((_, i) => first + i * seconds);
  const next = setKeyframeTimes(doc, times);
  if (!doc.settings.loop) return next;
  // setKeyframeTimes refuses by returning its input; the same times give it back too.
  const refused = next === doc && keys.some((k, i) => k.time !== times[i]);
  return refused || seconds > LIMITS.maxTime ? doc : withClosing(next, seconds);
}

/** The document with its loop's closing segment `seconds` long (a loop only; see model/loop.ts). */
function withClosing(doc: CameraDocument, seconds: number): CameraDocument {
  return doc.settings.loop?.closing === seconds ? doc : { ...doc, settings: { ...doc.settings, loop: { closing: seconds } } };
}

/** Removes one keyframe. */
export function deleteKeyframe(doc: CameraDocument, id: string): CameraDocument {
  if (!doc.keyframes.some((k) => k.id === id)) return doc;
  return withKeyframes(doc, doc.keyframes.filter((k) => k.id !== id));
}

/**
 * Copies a keyframe (as a user keyframe with a new id) to `time`, or to the last
 * time + DEFAULT_KEY_SPACING when a keyframe lies within half a frame of `time`.
 */
export function duplicateKeyframe(doc: CameraDocument, id: string, time: number): AddResult {
  const source = doc.keyframes.find((k) => k.id === id);
  if (!source) return refused(doc, [{ path: 'keyframes', message: `There is no keyframe with id "${id}" to duplicate.` }]);
  const { id: _sourceId, ...fields } = source;
  return addKeyframe(doc, { ...fields, origin: 'user', time: insertionTime(doc, time) });
}

/** Moves one keyframe to `time` (seconds) and re-sorts. */
export function retimeKeyframe(doc: CameraDocument, id: string, time: number): CameraDocument {
  return updateKeyframe(doc, id, { time });
}

/**
 * Sets all keyframe times at once (e.g. "Redistribute times"). `times[i]` is for the
 * i-th keyframe in the current order; the times must strictly increase.
 */
export function setKeyframeTimes(doc: CameraDocument, times: readonly number[]): CameraDocument {
  if (times.length !== doc.keyframes.length) return doc;
  for (let i = 1; i < times.length; i++) if (!(times[i]! > times[i - 1]!)) return doc;
  return checked(doc, withKeyframes(doc, doc.keyframes.map((k, i) => (k.time === times[i] ? k : { ...k, time: times[i]! }))));
}

/**
 * Scales all times about the first keyframe so that last − first = `newDuration`
 * (seconds, > 0); a loop (settings.loop) scales its closing segment too, so the loop
 * end lands at first + `newDuration`.
 */
export function scaleDuration(doc: CameraDocument, newDuration: number): CameraDocument {
  const keys = doc.keyframes;
  if (keys.length < 2 || !(newDuration > 0) || !Number.isFinite(newDuration)) return doc;
  const first = keys[0]!.time;
  const closing = doc.settings.loop?.closing;
  const factor = newDuration / (keys[keys.length - 1]!.time + (closing ?? 0) - first);
  const times = keys.map((k, i) => (i === keys.length - 1 && closing === undefined ? first + newDuration : first + (k.time - first) * factor));
  const next = setKeyframeTimes(doc, times);
  if (next === doc || closing === undefined) return next;
  return { ...next, settings: { ...next.settings, loop: { closing: first + newDuration - times[times.length - 1]! } } };
}

/**
 * A settings change; `timing` may be partial (`{ timing: { mode: 'constant-speed' } }` keeps
 * the speed limit; `{ timing: { maxSpeed: null } }` removes it).
 */
export type SettingsPatch = Partial<Omit<DocumentSettings, 'timing'>> & { timing?: TimingPatch };
export type TimingPatch = Partial<Omit<Timing, 'maxSpeed'>> & { maxSpeed?: number | null };

/** `timing` with `patch` applied (a `maxSpeed` of null removes the limit). */
export function patchedTiming(timing: Timing, patch: TimingPatch | undefined): Timing {
  if (patch === undefined) return timing;
  const { maxSpeed, ...rest } = { ...timing, ...patch };
  return maxSpeed === null || maxSpeed === undefined ? rest : { ...rest, maxSpeed };
}

/** Changes settings; out-of-range or unknown values leave the document unchanged. */
export function updateSettings(doc: CameraDocument, patch: SettingsPatch): CameraDocument {
  const timing = patchedTiming(doc.settings.timing, patch.timing);
  return checked(doc, { ...doc, settings: { ...doc.settings, ...patch, timing } });
}

/**
 * Where a new keyframe goes: the playhead time (seconds, at least 0) if no keyframe is
 * within half a frame of it, otherwise the last keyframe's time + `defaultSpacing` seconds.
 */
export function insertionTime(doc: CameraDocument, playhead: number, defaultSpacing: number = DEFAULT_KEY_SPACING): number {
  const wanted = Number.isFinite(playhead) ? Math.min(Math.max(playhead, 0), LIMITS.maxTime) : 0;
  const halfFrame = 0.5 / doc.settings.fps;
  const keys = doc.keyframes;
  if (!keys.some((k) => Math.abs(k.time - wanted) < halfFrame)) return wanted;
  return keys[keys.length - 1]!.time + defaultSpacing;
}

function withKeyframes(doc: CameraDocument, keyframes: Keyframe[]): CameraDocument {
  return { ...doc, keyframes };
}

function documentIssues(doc: CameraDocument): Issue[] {
  const result = validateCurrentDocument(doc);
  return result.ok ? [] : result.issues;
}

function checked(doc: CameraDocument, next: CameraDocument): CameraDocument {
  return documentIssues(next).length === 0 ? next : doc;
}

function refused(doc: CameraDocument, issues: Issue[]): AddResult {
  return { document: doc, id: '', issues };
}
