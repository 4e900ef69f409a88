/**
 * Validation of a current-version camera document from untrusted input.
 *
 * Builds a fresh, fully typed document (unknown fields dropped, arrays copied) or
 * reports every problem found as an {@link Issue} naming the field's path. Every
 * message has a bounded length (lists of other keyframes are cut), and the number of
 * issues is bounded by the keyframe limit; the editor and the CLI show the first few
 * (parseText.ts). Never throws. Migration from older versions happens before (see migrate.ts).
 */
import { describeChoices, describeValue, isPlainObject } from './describe';
import { isValidSceneFileName } from './sceneFileName';
import { readRenderSettings } from './renderSettings';
import {
  DEFAULT_TIMING,
  DOCUMENT_FORMAT,
  DOCUMENT_VERSION,
  ID_PATTERN,
  KEYFRAME_ORIGINS,
  LIMITS,
  METHODS,
  EYE_ROUNDING_SLACK,
  MIN_VECTOR_LENGTH,
  PARAMETRIZATIONS,
  SAME_POINT_RELATIVE_TOLERANCE,
  SHA256_PATTERN,
  TIMING_MODES,
  UP_PARALLEL_SINE_TOLERANCE,
  type CameraDocument,
  KEY_TIMING_FIELDS,
  type Issue,
  type Keyframe,
  type KeyTiming,
  type DocumentSettings,
  type Loop,
  type ScenePart,
  type SceneRef,
  type Timing,
  type Vec3,
} from './schema';

/** A duplicate id or time names at most this many of the other keyframes that share it. */
const MAX_NAMED_DUPLICATES = 3;

export type ValidationResult = { ok: true; document: CameraDocument } | { ok: false; issues: Issue[] };

/** Validates a current-version document object (format and version are checked too). */
export function validateCurrentDocument(raw: unknown): ValidationResult {
  const issues: Issue[] = [];
  if (!isPlainObject(raw)) {
    return fail([{ path: '', message: `A camera document must be a JSON object; got ${describeValue(raw)}.` }]);
  }
  if (raw.format !== DOCUMENT_FORMAT) {
    issues.push({ path: 'format', message: `Must be "${DOCUMENT_FORMAT}"; got ${describeValue(raw.format)}.` });
  }
  if (raw.version !== DOCUMENT_VERSION) {
    issues.push({ path: 'version', message: `Must be ${DOCUMENT_VERSION}; got ${describeValue(raw.version)}.` });
  }
  const scene = readScene(raw.scene, 'scene', issues);
  const settings = readSettings(raw.settings, 'settings', issues);
  const keyframes = readKeyframes(raw.keyframes, 'keyframes', issues);
  const render = raw.render === undefined ? undefined : readRenderSettings(raw.render, 'render', issues);
  if (issues.length > 0 || !scene || !settings || !keyframes) return fail(issues);
  const document: CameraDocument = { format: DOCUMENT_FORMAT, version: DOCUMENT_VERSION, scene, settings, keyframes };
  if (render) document.render = render;
  return { ok: true, document };
}

/**
 * Problems of one keyframe in the context of `doc`: bad numbers, fov range,
 * a zero eye offset, up parallel to the view, bad id, a time another
 * keyframe already has. Paths are `keyframes[i].field` with `i` the keyframe's
 * index in `doc` (or `keyframe.field` for a keyframe not in `doc` yet).
 */
export function validateKeyframe(doc: CameraDocument, k: Keyframe): Issue[] {
  const index = doc.keyframes.findIndex((other) => other.id === k.id);
  const path = index >= 0 ? `keyframes[${index}]` : 'keyframe';
  const issues: Issue[] = [];
  readKeyframe(k, path, issues);
  if (Number.isFinite(k.time)) {
    const clash = doc.keyframes.findIndex((other) => other.id !== k.id && other.time === k.time);
    if (clash >= 0) {
      issues.push({
        path: `${path}.time`,
        message: `Time ${k.time} s is already used by keyframes[${clash}]; each keyframe needs its own time.`,
      });
    }
  }
  return issues;
}

/** Problems of a settings object (paths `settings.method`, …, `settings.timing.mode`); a missing `timing` is fine (it defaults). */
export function validateSettings(settings: unknown): Issue[] {
  const issues: Issue[] = [];
  readSettings(settings, 'settings', issues);
  return issues;
}

/** The issue for a list of `count` keyframes, more than LIMITS.maxKeyframes (also checked before migration). */
export function tooManyKeyframes(count: number): Issue {
  return { path: 'keyframes', message: `Has ${count} keyframes; at most ${LIMITS.maxKeyframes} are allowed.` };
}

function fail(issues: Issue[]): ValidationResult {
  return { ok: false, issues };
}

function readScene(raw: unknown, path: string, issues: Issue[]): SceneRef | undefined {
  const kinds = 'one of { "kind": "sample", "id" }, { "kind": "file", "name", "sha256" } or { "kind": "none" }';
  if (!isPlainObject(raw)) {
    issues.push({ path, message: `Must be a scene reference, ${kinds}; got ${describeValue(raw)}.` });
    return undefined;
  }
  switch (raw.kind) {
    case 'none':
      if (raw.parts !== undefined) issues.push({ path: `${path}.parts`, message: 'Only a sample or a file scene can have added parts; this document has no scene.' });
      return { kind: 'none' };
    case 'sample': {
      const id = readId(raw.id, `${path}.id`, issues);
      const parts = readParts(raw.parts, `${path}.parts`, [], issues);
      return id === undefined || parts === undefined ? undefined : withParts({ kind: 'sample', id }, parts);
    }
    case 'file': {
      const name = readFileName(raw.name, `${path}.name`, issues);
      const sha256 = readSha256(raw.sha256, `${path}.sha256`, issues);
      const parts = readParts(raw.parts, `${path}.parts`, sha256 === undefined ? [] : [sha256], issues);
      return name === undefined || sha256 === undefined || parts === undefined ? undefined : withParts({ kind: 'file', name, sha256 }, parts);
    }
    default:
      issues.push({ path: `${path}.kind`, message: `Must be "sample", "file" or "none"; got ${describeValue(raw.kind)}.` });
      return undefined;
  }
}

function withParts<T extends SceneRef>(scene: T, parts: ScenePart[]): T {
  return parts.length > 0 ? { ...scene, parts } : scene;
}

function readSha256(raw: unknown, path: string, issues: Issue[]): string | undefined {
  if (typeof raw === 'string' && SHA256_PATTERN.test(raw)) return raw;
  issues.push({ path, message: `Must be the file's SHA-256 digest as 64 lowercase hexadecimal digits; got ${describeValue(raw)}.` });
  return undefined;
}

/**
 * `scene.parts`: absent, or a list of at most LIMITS.maxSceneParts `{ name,
 * sha256 }`, none the same file as the scene's or another part's. An empty list reads as none.
 */
function readParts(raw: unknown, path: string, taken: string[], issues: Issue[]): ScenePart[] | undefined {
  if (raw === undefined) return [];
  if (!Array.isArray(raw)) {
    issues.push({ path, message: `Must be a list of added files, each { "name", "sha256" }; got ${describeValue(raw)}.` });
    return undefined;
  }
  if (raw.length > LIMITS.maxSceneParts) {
    issues.push({ path, message: `Has ${raw.length} added files; a scene holds at most ${LIMITS.maxSceneParts}.` });
    return undefined;
  }
  const seen = new Set(taken);
  const parts: ScenePart[] = [];
  let ok = true;
  raw.forEach((item: unknown, i) => {
    const at = `${path}[${i}]`;
    if (!isPlainObject(item)) {
      issues.push({ path: at, message: `Must be an added file { "name", "sha256" }; got ${describeValue(item)}.` });
      ok = false;
      return;
    }
    const name = readFileName(item.name, `${at}.name`, issues);
    const sha256 = readSha256(item.sha256, `${at}.sha256`, issues);
    if (name === undefined || sha256 === undefined) {
      ok = false;
      return;
    }
    if (seen.has(sha256)) {
      issues.push({ path: `${at}.sha256`, message: `The file "${name}" is already in the scene (same SHA-256); each file is added once.` });
      ok = false;
      return;
    }
    seen.add(sha256);
    parts.push({ name, sha256 });
  });
  return ok ? parts : undefined;
}

function readSettings(raw: unknown, path: string, issues: Issue[]): DocumentSettings | undefined {
  if (!isPlainObject(raw)) {
    issues.push({ path, message: `Must be an object with method, parametrization, rho, fps, aspect and (optionally) timing; got ${describeValue(raw)}.` });
    return undefined;
  }
  const before = issues.length;
  const method = readChoice(raw.method, `${path}.method`, METHODS, issues);
  const parametrization = readChoice(raw.parametrization, `${path}.parametrization`, PARAMETRIZATIONS, issues);
  const rho = readNumber(raw.rho, `${path}.rho`, LIMITS.rhoMin, LIMITS.rhoMax, 'The zoom-out amount rho', '', issues);
  const fps = readNumber(raw.fps, `${path}.fps`, LIMITS.fpsMin, LIMITS.fpsMax, 'Frames per second', '', issues);
  const aspect = readNumber(raw.aspect, `${path}.aspect`, LIMITS.aspectMin, LIMITS.aspectMax, 'The aspect ratio (width / height)', '', issues);
  const timing = readTiming(raw.timing, `${path}.timing`, issues);
  const loop = readLoop(raw.loop, `${path}.loop`, issues);
  if (issues.length > before) return undefined;
  const settings: DocumentSettings = { method: method!, parametrization: parametrization!, rho: rho!, fps: fps!, aspect: aspect!, timing: timing! };
  if (loop) settings.loop = loop;
  return settings;
}

/** `loop` is optional (absent: an open path); a present one is `{ "closing": seconds > 0 }`. */
function readLoop(raw: unknown, path: string, issues: Issue[]): Loop | undefined {
  if (raw === undefined) return undefined;
  if (!isPlainObject(raw)) {
    issues.push({ path, message: `Must be an object { "closing": seconds } (or left out for an open path); got ${describeValue(raw)}.` });
    return undefined;
  }
  const closing = raw.closing;
  if (typeof closing !== 'number' || !Number.isFinite(closing) || closing <= 0 || closing > LIMITS.maxTime) {
    issues.push({ path: `${path}.closing`, message: `The closing segment's duration must be a number of seconds above 0 and at most ${LIMITS.maxTime}; got ${describeValue(closing)}.` });
    return undefined;
  }
  return { closing };
}

/**
 * `timing` is optional (added within version 1): absent → {@link DEFAULT_TIMING}; a present
 * `timing` needs `mode`; `maxSpeed` is optional. A version-2 `ease` left here means the
 * migration could not read it (an unknown value): it is named.
 */
function readTiming(raw: unknown, path: string, issues: Issue[]): Timing | undefined {
  if (raw === undefined) return { ...DEFAULT_TIMING };
  if (!isPlainObject(raw)) {
    issues.push({ path, message: `Must be an object { "mode", "maxSpeed"? } (or left out for keyframe timing); got ${describeValue(raw)}.` });
    return undefined;
  }
  const before = issues.length;
  const mode = readChoice(raw.mode, `${path}.mode`, TIMING_MODES, issues);
  if (raw.ease !== undefined) {
    issues.push({ path: `${path}.ease`, message: `Version ${DOCUMENT_VERSION} eases per keyframe ("easeIn", "easeOut"); a version-2 "ease" must be "none" or "in-out"; got ${describeValue(raw.ease)}.` });
  }
  const maxSpeed = raw.maxSpeed === undefined ? undefined
    : readNumber(raw.maxSpeed, `${path}.maxSpeed`, LIMITS.maxSpeedMin, LIMITS.maxSpeedMax, 'The max perceived speed', ' metric units per second', issues);
  if (issues.length > before) return undefined;
  return maxSpeed === undefined ? { mode: mode! } : { mode: mode!, maxSpeed };
}

function readKeyframes(raw: unknown, path: string, issues: Issue[]): Keyframe[] | undefined {
  if (!Array.isArray(raw)) {
    issues.push({ path, message: `Must be a list of keyframes (it may be empty); got ${describeValue(raw)}.` });
    return undefined;
  }
  if (raw.length > LIMITS.maxKeyframes) {
    issues.push(tooManyKeyframes(raw.length));
    return undefined;
  }
  const before = issues.length;
  const read = raw.map((k, i) => ({ index: i, key: readKeyframe(k, `${path}[${i}]`, issues) }));
  const valid = read.filter((r): r is { index: number; key: Keyframe } => r.key !== undefined);
  reportDuplicates(valid, 'id', (k) => k.id, (k) => `Id "${k.id}"`, 'each keyframe needs its own id', issues);
  const sorted = [...valid].sort((a, b) => a.key.time - b.key.time || a.index - b.index);
  reportDuplicates(sorted, 'time', (k) => k.time, (k) => `Time ${k.time} s`, 'keyframe times must all differ', issues);
  if (issues.length > before) return undefined;
  return sorted.map((r) => r.key);
}

/** One issue per keyframe that shares `field` with another, naming the other one (input indices). */
function reportDuplicates(
  entries: { index: number; key: Keyframe }[],
  field: 'id' | 'time',
  value: (k: Keyframe) => string | number,
  what: (k: Keyframe) => string,
  rule: string,
  issues: Issue[],
): void {
  const byValue = new Map<string | number, number[]>();
  for (const e of entries) {
    const list = byValue.get(value(e.key)) ?? [];
    list.push(e.index);
    byValue.set(value(e.key), list);
  }
  for (const e of entries) {
    const others = byValue.get(value(e.key))!.filter((i) => i !== e.index);
    if (others.length === 0) continue;
    const named = others.slice(0, MAX_NAMED_DUPLICATES).map((i) => `keyframes[${i}]`).join(', ');
    const rest = others.length - MAX_NAMED_DUPLICATES;
    const names = rest > 0 ? `${named} and ${rest} other${rest === 1 ? '' : 's'}` : named;
    issues.push({ path: `keyframes[${e.index}].${field}`, message: `${what(e.key)} is also used by ${names}; ${rule}.` });
  }
}

function readKeyframe(raw: unknown, path: string, issues: Issue[]): Keyframe | undefined {
  if (!isPlainObject(raw)) {
    issues.push({ path, message: `Must be a keyframe object (id, time, poi, eyeOffset, up, fov, origin); got ${describeValue(raw)}.` });
    return undefined;
  }
  const before = issues.length;
  const id = readId(raw.id, `${path}.id`, issues);
  const time = readNumber(raw.time, `${path}.time`, 0, LIMITS.maxTime, 'The time', ' seconds', issues);
  const poi = readVec3(raw.poi, `${path}.poi`, LIMITS.maxAbsCoordinate, issues);
  const eyeOffset = readEyeOffset(raw, path, issues);
  const up = readVec3(raw.up, `${path}.up`, LIMITS.maxAbsCoordinate, issues);
  const fov = readNumber(raw.fov, `${path}.fov`, LIMITS.fovMin, LIMITS.fovMax, 'The vertical field of view', ' degrees', issues);
  const origin = readChoice(raw.origin, `${path}.origin`, KEYFRAME_ORIGINS, issues);
  const timing = readKeyTiming(raw, path, issues);
  if (eyeOffset && poi) {
    const eye: Vec3 = [poi[0] + eyeOffset[0], poi[1] + eyeOffset[1], poi[2] + eyeOffset[2]];
    if (eye.some((c) => Math.abs(c) > LIMITS.maxAbsCoordinate * (1 + EYE_ROUNDING_SLACK))) {
      issues.push({ path: `${path}.eyeOffset`, message: `The eye (poi + eyeOffset) lies beyond ±${LIMITS.maxAbsCoordinate}; every coordinate of the eye must be within it.` });
    } else if (norm(eyeOffset) < MIN_VECTOR_LENGTH || norm(eyeOffset) <= SAME_POINT_RELATIVE_TOLERANCE * Math.max(norm(poi), norm(eye))) {
      issues.push({
        path: `${path}.eyeOffset`,
        message: `The eye is at the point of interest (eyeOffset = eye − poi is zero, or at most ${SAME_POINT_RELATIVE_TOLERANCE} of their distance from the origin); it must be away from the POI so the camera has a view direction.`,
      });
    } else if (up && upParallelToOffset(up, eyeOffset)) {
      issues.push({
        path: `${path}.up`,
        message: 'The up vector is zero or parallel to the view direction (eye to poi); it must point sideways from the view so it can set the roll.',
      });
    }
  }
  if (issues.length > before) return undefined;
  return { id: id!, time: time!, poi: poi!, eyeOffset: eyeOffset!, up: up!, fov: fov!, origin: origin!, ...timing };
}

/**
 * A keyframe's optional `hold` (0 – LIMITS.maxTime seconds), `easeIn` and `easeOut`
 * (strengths 0 – 1). Each is absent = 0; a 0 is dropped, so a keyframe without holds
 * or eases reads back the same whether the file wrote zeros or nothing.
 */
function readKeyTiming(raw: Record<string, unknown>, path: string, issues: Issue[]): KeyTiming {
  const out: KeyTiming = {};
  const read = (field: (typeof KEY_TIMING_FIELDS)[number], max: number, what: string, unit: string) => {
    if (raw[field] === undefined) return;
    const value = readNumber(raw[field], `${path}.${field}`, 0, max, what, unit, issues);
    if (value !== undefined && value > 0) out[field] = value;
  };
  read('hold', LIMITS.maxTime, 'The hold', ' seconds');
  read('easeIn', 1, 'The ease-in strength', '');
  read('easeOut', 1, 'The ease-out strength', '');
  return out;
}

/**
 * The keyframe's `eyeOffset`. A keyframe with `eye` instead is a version-1 keyframe that
 * migration could not convert because its eye or POI is not a valid vector: the eye's own
 * problems are reported under its path, as version 1 did.
 */
function readEyeOffset(raw: Record<string, unknown>, path: string, issues: Issue[]): Vec3 | undefined {
  if (raw.eyeOffset !== undefined || raw.eye === undefined) return readVec3(raw.eyeOffset, `${path}.eyeOffset`, LIMITS.maxAbsOffset, issues);
  const quiet: Issue[] = [];
  const eye = readVec3(raw.eye, `${path}.eye`, LIMITS.maxAbsCoordinate, issues);
  if (eye && readVec3(raw.poi, `${path}.poi`, LIMITS.maxAbsCoordinate, quiet)) {
    issues.push({ path: `${path}.eye`, message: `A version-${DOCUMENT_VERSION} keyframe stores "eyeOffset" (eye − poi) instead of "eye".` });
  }
  return undefined;
}

function readId(raw: unknown, path: string, issues: Issue[]): string | undefined {
  if (typeof raw === 'string' && ID_PATTERN.test(raw)) return raw;
  issues.push({
    path,
    message: `Must be an id of 1 to ${LIMITS.maxIdLength} characters from A–Z, a–z, 0–9, "_" and "-"; got ${describeValue(raw)}.`,
  });
  return undefined;
}

function readFileName(raw: unknown, path: string, issues: Issue[]): string | undefined {
  if (isValidSceneFileName(raw)) return raw;
  issues.push({
    path,
    message: `Must be a file name of 1 to ${LIMITS.maxFileNameLength} characters without control or bidirectional-control characters; got ${describeValue(raw)}.`,
  });
  return undefined;
}

function readChoice<T extends string>(raw: unknown, path: string, choices: readonly T[], issues: Issue[]): T | undefined {
  if (typeof raw === 'string' && (choices as readonly string[]).includes(raw)) return raw as T;
  issues.push({ path, message: `Must be ${describeChoices(choices)}; got ${describeValue(raw)}.` });
  return undefined;
}

function readNumber(raw: unknown, path: string, min: number, max: number, what: string, unit: string, issues: Issue[]): number | undefined {
  if (typeof raw === 'number' && Number.isFinite(raw) && raw >= min && raw <= max) return raw;
  issues.push({ path, message: `${what} must be a number from ${min} to ${max}${unit}; got ${describeValue(raw)}.` });
  return undefined;
}

function readVec3(raw: unknown, path: string, limit: number, issues: Issue[]): Vec3 | undefined {
  if (!Array.isArray(raw) || raw.length !== 3) {
    issues.push({ path, message: `Must be a list of 3 numbers [x, y, z]; got ${describeValue(raw)}.` });
    return undefined;
  }
  const before = issues.length;
  raw.forEach((c: unknown, i) => {
    if (typeof c !== 'number' || !Number.isFinite(c) || Math.abs(c) > limit) {
      issues.push({ path: `${path}[${i}]`, message: `Must be a finite number with magnitude at most ${limit}; got ${describeValue(c)}.` });
    }
  });
  if (issues.length > before) return undefined;
  return [raw[0] as number, raw[1] as number, raw[2] as number];
}

function norm(v: Vec3): number {
  // Scale first so that tiny or huge components neither underflow nor overflow.
  const scale = Math.max(Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2]));
  if (scale === 0) return 0;
  return scale * Math.hypot(v[0] / scale, v[1] / scale, v[2] / scale);
}

function unit(v: Vec3): Vec3 | undefined {
  const n = norm(v);
  if (n === 0 || !Number.isFinite(n)) return undefined;
  return [v[0] / n, v[1] / n, v[2] / n];
}

/** True when `up` is shorter than MIN_VECTOR_LENGTH or the sine of its angle to the view (`eyeOffset`) is at most UP_PARALLEL_SINE_TOLERANCE. */
function upParallelToOffset(up: Vec3, eyeOffset: Vec3): boolean {
  if (norm(up) < MIN_VECTOR_LENGTH) return true;
  const u = unit(up);
  const a = unit(eyeOffset);
  if (!u || !a) return true;
  const cross = norm([u[1] * a[2] - u[2] * a[1], u[2] * a[0] - u[0] * a[2], u[0] * a[1] - u[1] * a[0]]);
  return cross <= UP_PARALLEL_SINE_TOLERANCE;
}
