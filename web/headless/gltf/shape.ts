/**
 * Reading untrusted glTF JSON: typed accessors that throw a user-readable Error naming the
 * JSON path of the first bad field (`accessors[3].count`), so the checks read like the spec.
 */
import { MAX_ENTRIES } from './limits';

export type Json = Record<string, unknown>;

export const isRecord = (v: unknown): v is Json => typeof v === 'object' && v !== null && !Array.isArray(v);

export function fail(message: string): never {
  throw new Error(message);
}

/** `json[key]` as an array of objects (empty when absent), at most `max` entries. */
export function entries(json: Json, key: string, max = MAX_ENTRIES, path = key): Json[] {
  const value = json[key];
  if (value === undefined) return [];
  if (!Array.isArray(value)) fail(`${path} must be an array.`);
  if (value.length > max) fail(`This file has ${value.length.toLocaleString('en-US')} ${path}; the editor opens at most ${max.toLocaleString('en-US')}.`);
  value.forEach((v, i) => isRecord(v) || fail(`${path}[${i}] must be an object.`));
  return value as Json[];
}

/** An integer field ≥ `min`; `fallback` when absent (or a failure when there is none). */
export function int(obj: Json, key: string, path: string, min = 0, fallback?: number): number {
  const value = obj[key];
  if (value === undefined && fallback !== undefined) return fallback;
  if (typeof value !== 'number' || !Number.isSafeInteger(value) || value < min) fail(`${path}.${key} must be an integer ≥ ${min}${value === undefined ? ' (it is missing)' : ''}.`);
  return value;
}

/** An index into a top-level array of `length` entries. */
export function index(obj: Json, key: string, path: string, length: number, target: string): number {
  const i = int(obj, key, path);
  if (i >= length) fail(`${path}.${key} refers to ${target}[${i}], which does not exist.`);
  return i;
}

/** An optional index: `undefined` when absent. */
export function optionalIndex(obj: Json, key: string, path: string, length: number, target: string): number | undefined {
  return obj[key] === undefined ? undefined : index(obj, key, path, length, target);
}

/** The object of extension `name` on `obj`, if present. */
export function extension(obj: Json, name: string): Json | undefined {
  const extensions = obj.extensions;
  const value = isRecord(extensions) ? extensions[name] : undefined;
  return isRecord(value) ? value : undefined;
}

/** An array of indices (e.g. `children`, `joints`), each below `length`. */
export function indexList(obj: Json, key: string, path: string, length: number, target: string): number[] {
  const value = obj[key];
  if (value === undefined) return [];
  if (!Array.isArray(value)) fail(`${path}.${key} must be an array.`);
  if (value.length > MAX_ENTRIES) fail(`${path}.${key} has ${value.length} entries; the editor opens at most ${MAX_ENTRIES}.`);
  return value.map((v, i) => {
    if (typeof v !== 'number' || !Number.isSafeInteger(v) || v < 0) fail(`${path}.${key}[${i}] must be an index.`);
    if (v >= length) fail(`${path}.${key}[${i}] refers to ${target}[${v}], which does not exist.`);
    return v;
  });
}
