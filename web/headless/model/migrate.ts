/**
 * Document versions and migration to the current version.
 *
 * Policy: every saved document carries `format` and `version`. A change to the
 * format bumps the version and adds `migrations[old] = (doc) => doc` turning a
 * version-`old` object into a version-`old + 1` object. Migrations run in a chain
 * before validation, work on untrusted input and never throw; validation of the
 * final result reports what is still wrong. Documents from a newer version are
 * refused, never guessed at.
 *
 * Version 0 is not a saved format but the lenient import of hand-written files:
 * a bare array of keyframes, or `{ keyframes, settings?, scene? }` without
 * `format`/`version`. Missing fields get defaults.
 *
 * Version 1 stored each keyframe's `eye` as an absolute position; version 2 stores
 * `eyeOffset = eye − poi` instead (full relative precision at any zoom). Version 3 is
 * version 2 with `scene.parts` (Add to scene…): nothing to migrate, and a document is only
 * version 3 while its scene has parts (sceneParts.ts), so older editors refuse exactly those.
 *
 * Version 2 had one global `settings.timing.ease` ("none" | "in-out"); version 3 eases
 * per keyframe (`easeIn`, `easeOut`, with `hold`), and "in-out" becomes the first
 * keyframe's `easeOut: 1` and the last one's `easeIn: 1`: one eased run over the whole
 * path, the same smootherstep warp, so the document plays exactly as before.
 *
 * Work is bounded before any step runs: a keyframe list longer than
 * LIMITS.maxKeyframes is refused without being migrated.
 */
import { isPlainObject, describeValue } from './describe';
import {
  DEFAULT_FOV,
  DEFAULT_KEY_SPACING,
  DEFAULT_SETTINGS,
  DOCUMENT_FORMAT,
  DOCUMENT_VERSION,
  LIMITS,
  NEWEST_DOCUMENT_VERSION,
  type Issue,
} from './schema';
import { tooManyKeyframes } from './validate';

export type Migration = (doc: unknown) => unknown;

/** `migrations[v]` turns a version-`v` document into a version-`v + 1` document. */
export const migrations: Readonly<Record<number, Migration>> = Object.freeze({
  0: fromVersion0,
  1: fromVersion1,
  2: fromVersion2,
});

export type MigrationResult = { ok: true; document: unknown; from: number } | { ok: false; issues: Issue[] };

/**
 * Finds the input's version and migrates it to {@link DOCUMENT_VERSION}; a version-3 document
 * (version 2 plus added scene parts) is read as it is. The result still needs validation.
 */
export function migrateToCurrent(input: unknown): MigrationResult {
  const detected = detectVersion(input);
  if (!detected.ok) return detected;
  const keys = Array.isArray(input) ? input : (input as Record<string, unknown>).keyframes;
  if (Array.isArray(keys) && keys.length > LIMITS.maxKeyframes) return { ok: false, issues: [tooManyKeyframes(keys.length)] };
  let doc = input;
  for (let v = detected.version; v < DOCUMENT_VERSION; v++) {
    doc = migrations[v]!(doc);
  }
  return { ok: true, document: doc, from: detected.version };
}

type Detected = { ok: true; version: number } | { ok: false; issues: Issue[] };

function detectVersion(input: unknown): Detected {
  if (Array.isArray(input)) return { ok: true, version: 0 };
  if (!isPlainObject(input)) {
    return refuse('', `A camera document must be a JSON object; got ${describeValue(input)}.`);
  }
  if (!('format' in input) && !('version' in input)) {
    if ('keyframes' in input) return { ok: true, version: 0 };
    return refuse('', `This is not a camera document: it has no "format": "${DOCUMENT_FORMAT}", no "version" and no "keyframes".`);
  }
  if (input.format !== DOCUMENT_FORMAT) {
    return refuse('format', `Must be "${DOCUMENT_FORMAT}"; got ${describeValue(input.format)}. This file is not a camera document of this editor.`);
  }
  const version = input.version;
  if (typeof version !== 'number' || !Number.isInteger(version)) {
    return refuse('version', `Must be a whole number (this editor reads versions up to ${NEWEST_DOCUMENT_VERSION}); got ${describeValue(version)}.`);
  }
  if (version > NEWEST_DOCUMENT_VERSION) {
    return refuse(
      'version',
      `This document is from a newer version ${version} of the editor; this editor reads versions up to ${NEWEST_DOCUMENT_VERSION}. Open it in a newer editor.`,
    );
  }
  if (version < 0 || (version < DOCUMENT_VERSION && !(version in migrations))) {
    return refuse('version', `Version ${version} is unknown; this editor reads versions 0 to ${NEWEST_DOCUMENT_VERSION}.`);
  }
  return { ok: true, version };
}

function refuse(path: string, message: string): Detected {
  return { ok: false, issues: [{ path, message }] };
}

/** Version 0 → 1: wraps bare keyframe arrays and fills every missing field with its default. */
function fromVersion0(input: unknown): unknown {
  const source: Record<string, unknown> = Array.isArray(input) ? { keyframes: input } : isPlainObject(input) ? input : {};
  const settings =
    source.settings === undefined ? { ...DEFAULT_SETTINGS }
    : isPlainObject(source.settings) ? { ...DEFAULT_SETTINGS, ...source.settings }
    : source.settings;
  return {
    format: DOCUMENT_FORMAT,
    version: 1,
    scene: source.scene === undefined ? { kind: 'none' } : source.scene,
    settings,
    keyframes: Array.isArray(source.keyframes) ? fillKeyframeDefaults(source.keyframes) : source.keyframes,
  };
}

/**
 * Missing `id` → `k1`, `k2`… (skipping ids in use); `up` → [0, 1, 0]; `fov` → DEFAULT_FOV;
 * `origin` → "user"; `time` → index × DEFAULT_KEY_SPACING, but only when no keyframe has a time
 * (a partly timed list is left for validation to report).
 */
function fillKeyframeDefaults(keys: unknown[]): unknown[] {
  const usedIds = new Set(keys.map((k) => (isPlainObject(k) ? k.id : undefined)).filter((id) => typeof id === 'string'));
  const anyTimed = keys.some((k) => isPlainObject(k) && k.time !== undefined);
  let nextId = 1;
  const freshId = (): string => {
    while (usedIds.has(`k${nextId}`)) nextId++;
    const id = `k${nextId}`;
    usedIds.add(id);
    return id;
  };
  return keys.map((k, i) => {
    if (!isPlainObject(k)) return k;
    return {
      ...k,
      id: k.id === undefined ? freshId() : k.id,
      time: k.time === undefined && !anyTimed ? i * DEFAULT_KEY_SPACING : k.time,
      up: k.up === undefined ? [0, 1, 0] : k.up,
      fov: k.fov === undefined ? DEFAULT_FOV : k.fov,
      origin: k.origin === undefined ? 'user' : k.origin,
    };
  });
}

/**
 * Version 1 → 2: each keyframe's absolute `eye` becomes `eyeOffset = eye − poi`. A keyframe
 * whose eye or POI is not a valid vector keeps its `eye`, so validation reports that field
 * by its version-1 path.
 */
function fromVersion1(input: unknown): unknown {
  if (!isPlainObject(input)) return input;
  const keyframes = Array.isArray(input.keyframes) ? input.keyframes.map(offsetKeyframe) : input.keyframes;
  return { ...input, version: 2, keyframes };
}

function offsetKeyframe(k: unknown): unknown {
  if (!isPlainObject(k) || !isCoordinate(k.eye) || !isCoordinate(k.poi)) return k;
  const { eye, ...rest } = k;
  return { ...rest, eyeOffset: [eye[0] - k.poi[0], eye[1] - k.poi[1], eye[2] - k.poi[2]] };
}

/** Three finite numbers within LIMITS.maxAbsCoordinate: a valid version-1 eye or POI. */
function isCoordinate(v: unknown): v is [number, number, number] {
  return Array.isArray(v) && v.length === 3 && v.every((c) => typeof c === 'number' && Number.isFinite(c) && Math.abs(c) <= LIMITS.maxAbsCoordinate);
}

/**
 * Version 2 → 3: the global ease moves onto the keyframes. `settings.timing.ease`
 * "in-out" becomes `easeOut: 1` on the first keyframe (by time) and `easeIn: 1` on the
 * last — for a loop (`settings.loop`, kept) `easeIn: 1` on the first keyframe too, whose
 * ease-in is the arrival at the loop end (analysis/timing.ts), so the one eased run still
 * spans [first key, loop end]; "none" (or no timing) adds nothing. The `ease` field is dropped either way.
 * Anything that is not a version-2 shape (no timing object, keyframes without valid
 * times) is left as it is for validation to report; an unknown `ease` value is kept so
 * that validation names it.
 */
function fromVersion2(input: unknown): unknown {
  if (!isPlainObject(input)) return input;
  const settings = input.settings;
  if (!isPlainObject(settings) || !isPlainObject(settings.timing) || !('ease' in settings.timing)) return { ...input, version: 3 };
  const { ease, ...timing } = settings.timing;
  if (ease !== 'none' && ease !== 'in-out') return { ...input, version: 3 };
  const migrated = { ...input, version: 3, settings: { ...settings, timing } };
  if (ease === 'none' || !Array.isArray(input.keyframes)) return migrated;
  const keys: unknown[] = input.keyframes;
  const timed = keys.flatMap((k, i) => (isPlainObject(k) && typeof k.time === 'number' && Number.isFinite(k.time) ? [{ i, time: k.time }] : []));
  if (timed.length < 2) return migrated;
  // First and last by time; the first index among equal times (validation reports those).
  const first = timed.reduce((a, b) => (b.time < a.time ? b : a)).i;
  const last = timed.reduce((a, b) => (b.time > a.time ? b : a)).i;
  // A loop arrives at its end, keyframe 0 again: the closing point takes the first keyframe's ease-in.
  const arrival = isPlainObject(settings.loop) ? first : last;
  const keyframes = keys.map((k, i) => {
    if (i !== first && i !== arrival) return k;
    return { ...(k as object), ...(i === first ? { easeOut: 1 } : {}), ...(i === arrival ? { easeIn: 1 } : {}) };
  });
  return { ...migrated, keyframes };
}
