/**
 * The camera document: one plain, versioned, JSON-serialisable object.
 * Autosave, JSON export and share links all serialise this same object and read
 * it back through {@link parseDocument} (migrate, then validate).
 *
 * Types, defaults and limits live in schema.ts and are re-exported here; units and
 * conventions are stated there once.
 */
import { migrateToCurrent } from './migrate';
import { DEFAULT_SETTINGS, DOCUMENT_FORMAT, DOCUMENT_VERSION, type CameraDocument, type Issue, type Keyframe, type SceneRef } from './schema';
import { validateCurrentDocument } from './validate';
import { errorMessage } from './errors';

export * from './schema';
export * from './keyframeCamera';
export * from './sceneParts';
export { validateKeyframe, validateSettings } from './validate';
export { migrations, type Migration } from './migrate';

export type ParseResult = { ok: true; document: CameraDocument; migratedFrom?: number } | { ok: false; issues: Issue[] };

/** A new document with default settings and no keyframes. */
export function createDocument(scene: SceneRef = { kind: 'none' }): CameraDocument {
  const settings = { ...DEFAULT_SETTINGS, timing: { ...DEFAULT_SETTINGS.timing } };
  return { format: DOCUMENT_FORMAT, version: DOCUMENT_VERSION, scene: { ...scene }, settings, keyframes: [] };
}

/**
 * Validates and migrates untrusted input (from JSON.parse, autosave, a share link).
 * On success the document is a fresh object (unknown fields dropped, keyframes
 * sorted by time); `migratedFrom` is set when the input was an older version.
 * Never throws, on anything.
 */
export function parseDocument(input: unknown): ParseResult {
  try {
    const migrated = migrateToCurrent(input);
    if (!migrated.ok) return migrated;
    const validated = validateCurrentDocument(migrated.document);
    if (!validated.ok) return validated;
    return migrated.from < validated.document.version
      ? { ok: true, document: validated.document, migratedFrom: migrated.from }
      : { ok: true, document: validated.document };
  } catch (error) {
    // Only reachable with exotic input (e.g. a Proxy or a getter that throws); plain JSON never gets here.
    return { ok: false, issues: [{ path: '', message: `The document could not be read: ${errorMessage(error)}` }] };
  }
}

/** Keyframes ordered by time (a stable sort; the input is not changed). */
export function sortedByTime(keys: readonly Keyframe[]): Keyframe[] {
  return [...keys].sort((a, b) => a.time - b.time);
}

/**
 * Display labels by id, derived from time order: user keyframes A, B, …, Z, AA, AB, …;
 * inserted ones a, b, …, z, aa, … (as in the paper's figures).
 */
export function keyframeLabels(keys: readonly Keyframe[]): Map<string, string> {
  const labels = new Map<string, string>();
  let user = 0;
  let inserted = 0;
  for (const k of sortedByTime(keys)) {
    labels.set(k.id, k.origin === 'inserted' ? alphabeticLabel(inserted++).toLowerCase() : alphabeticLabel(user++));
  }
  return labels;
}

/** 0 → A, 25 → Z, 26 → AA, 27 → AB, … (bijective base 26). */
export function alphabeticLabel(index: number): string {
  let n = index + 1;
  let label = '';
  while (n > 0) {
    const digit = (n - 1) % 26;
    label = String.fromCharCode(65 + digit) + label;
    n = Math.floor((n - 1) / 26);
  }
  return label;
}

/** Longest run of digits after `k` considered when looking for the highest `kN` id. */
const MAX_ID_DIGITS = 9;

/** `k<N>` with N one more than the highest such id in `doc`: unique, and the same for the same document. */
export function newKeyframeId(doc: CameraDocument): string {
  const used = new Set(doc.keyframes.map((k) => k.id));
  let highest = 0;
  for (const id of used) {
    const match = /^k(\d+)$/.exec(id);
    if (match && match[1]!.length <= MAX_ID_DIGITS) highest = Math.max(highest, Number(match[1]));
  }
  let n = highest + 1;
  while (used.has(`k${n}`)) n++;
  return `k${n}`;
}
