/**
 * The rule for a scene file name stored in the document (`scene.name`), shared by the
 * validator and the editor, which cleans a name at entry (a file the user opens) so that
 * every document it writes reads back: 1 to LIMITS.maxFileNameLength characters, no
 * control characters. Nothing else in a name is interpreted; it is only ever shown as text.
 */
import { LIMITS } from './schema';

/**
 * Characters a stored name must not contain, so it can be shown safely: every control
 * character (C0, DEL and C1, e.g. U+0085, U+009B) and the bidirectional controls that
 * reorder what is shown (U+061C, U+200E/F, U+202A–U+202E, U+2066–U+2069: "gpj.exe" shown
 * as "exe.jpg").
 */
const CONTROLS = '\\p{Cc}\\u061c\\u200e\\u200f\\u202a-\\u202e\\u2066-\\u2069';
const REFUSED = new RegExp(`[${CONTROLS}]`, 'u');
/** What cleaning removes: the same characters. */
const STRIPPED = new RegExp(`[${CONTROLS}]`, 'gu');
/** A name that is empty once cleaned is stored as this. */
export const FALLBACK_SCENE_FILE_NAME = 'scene';
/** Longest ending kept whole when a long name is cut (".glb", ".gltf", ".backup.glb"). */
const MAX_KEPT_EXTENSION = 16;

/** True when `name` may be stored as a scene file name. */
export function isValidSceneFileName(name: unknown): name is string {
  return typeof name === 'string' && name.length >= 1 && name.length <= LIMITS.maxFileNameLength && !REFUSED.test(name);
}

/**
 * `name` made storable: control characters removed, then cut to LIMITS.maxFileNameLength
 * characters, keeping the extension (e.g. ".glb") and never splitting a surrogate pair.
 * Always satisfies {@link isValidSceneFileName}.
 */
export function sanitizeSceneFileName(name: string): string {
  const clean = name.replace(STRIPPED, '');
  if (clean === '') return FALLBACK_SCENE_FILE_NAME;
  const limit = LIMITS.maxFileNameLength;
  if (clean.length <= limit) return clean;
  const dot = clean.lastIndexOf('.');
  const extension = dot > 0 && clean.length - dot <= MAX_KEPT_EXTENSION ? clean.slice(dot) : '';
  return cutAt(clean.slice(0, clean.length - extension.length), limit - extension.length) + extension;
}

/** The first `length` UTF-16 units of `text`, one fewer if that would split a surrogate pair. */
function cutAt(text: string, length: number): string {
  const code = text.charCodeAt(length - 1);
  return text.slice(0, code >= 0xd800 && code <= 0xdbff ? length - 1 : length);
}
