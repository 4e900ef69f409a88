/**
 * Share links: the whole camera document in the URL fragment, `#doc=v1.<payload>`, where
 * payload = base64url (RFC 4648 §5, no padding) of the raw DEFLATE (RFC 1951, fflate level 9)
 * of the document's UTF-8 JSON. The fragment never reaches a server.
 *
 * Reading a link is a trust boundary: the fragment length and the inflated size are capped
 * (inflation stops as soon as the cap is passed, so a tiny "zip bomb" link costs at most
 * the cap), every step is caught, and the result goes through web/headless/model's parseDocument.
 * Failures return a message for the user, never an exception.
 *
 * Scenes loaded from the user's disk (`scene.kind === 'file'`) cannot travel in a link: the
 * reference (name + SHA-256) does, and both sides are told (`sceneFileRequired`) so the UI
 * can ask the recipient to open the same file.
 */
import { deflateSync, Inflate } from 'fflate';
import { savedDocument, type CameraDocument } from '../model/document';
import { errorMessage } from '../model/errors';
import { parseDocumentText } from '../model/parseText';
import { base64UrlToBytes, bytesToBase64Url } from './base64';

export const SHARE_PREFIX = 'doc=';
export const SHARE_VERSION = 'v1';
/** Longest fragment we read, characters (64 KiB). */
export const MAX_FRAGMENT_CHARS = 64 * 1024;
/** Largest inflated document we accept, bytes (1 MiB). */
export const MAX_INFLATED_BYTES = 1024 * 1024;
/** Compressed bytes fed to the inflater per step; bounds the output of one step (~1032× for DEFLATE). */
const INFLATE_INPUT_STEP = 256;

export interface SceneFileRef {
  name: string;
  sha256: string;
}

export interface ShareLink {
  url: string;
  /** The fragment including `#`. */
  fragment: string;
  /** Set when the document's scene is a user file: the link carries only its name and hash. */
  sceneFileRequired?: SceneFileRef;
}

export type ShareDecodeResult =
  | { ok: true; document: CameraDocument; sceneFileRequired?: SceneFileRef }
  | { ok: false; message: string };

function sceneFileOf(doc: CameraDocument): SceneFileRef | undefined {
  return doc.scene.kind === 'file' ? { name: doc.scene.name, sha256: doc.scene.sha256 } : undefined;
}

/** The fragment (with `#`) for `doc`. */
export function encodeShareFragment(doc: CameraDocument): string {
  const deflated = deflateSync(new TextEncoder().encode(JSON.stringify(savedDocument(doc))), { level: 9 });
  return `#${SHARE_PREFIX}${SHARE_VERSION}.${bytesToBase64Url(deflated)}`;
}

/** `baseUrl` with its fragment replaced by the document's. */
export function encodeShareLink(doc: CameraDocument, baseUrl: string): ShareLink {
  const fragment = encodeShareFragment(doc);
  const hashAt = baseUrl.indexOf('#');
  const url = (hashAt >= 0 ? baseUrl.slice(0, hashAt) : baseUrl) + fragment;
  const sceneFileRequired = sceneFileOf(doc);
  return sceneFileRequired ? { url, fragment, sceneFileRequired } : { url, fragment };
}

/** Inflates at most `limit` bytes; `undefined` when the output would exceed it. Throws on corrupt data. */
function inflateCapped(data: Uint8Array, limit: number): Uint8Array | undefined {
  const chunks: Uint8Array[] = [];
  let total = 0;
  let ended = false;
  const inflater = new Inflate((chunk, final) => {
    total += chunk.length;
    if (total <= limit) chunks.push(chunk);
    if (final) ended = true;
  });
  for (let at = 0; at < data.length && total <= limit; at += INFLATE_INPUT_STEP) {
    const end = Math.min(at + INFLATE_INPUT_STEP, data.length);
    inflater.push(data.subarray(at, end), end === data.length);
  }
  if (total > limit) return undefined;
  if (!ended) throw new Error('the compressed data ends early');
  const out = new Uint8Array(total);
  let o = 0;
  for (const c of chunks) {
    out.set(c, o);
    o += c.length;
  }
  return out;
}

const fail = (message: string): ShareDecodeResult => ({ ok: false, message });

/**
 * Reads a location hash (`#doc=v1.…`, with or without `#`). Never throws. `ok: false` with a
 * message for the user on any problem; a hash that is not a share link at all also gives
 * `ok: false` (check {@link isShareFragment} first to stay silent on ordinary hashes).
 */
export function decodeShareFragment(hash: string): ShareDecodeResult {
  try {
    if (typeof hash !== 'string') return fail('The share link is not text.');
    if (hash.length > MAX_FRAGMENT_CHARS) {
      return fail(`The share link is too long (${hash.length} characters; the limit is ${MAX_FRAGMENT_CHARS}).`);
    }
    const body = hash.startsWith('#') ? hash.slice(1) : hash;
    if (!body.startsWith(SHARE_PREFIX)) return fail('This link does not contain a shared document (expected "#doc=…").');
    const value = body.slice(SHARE_PREFIX.length);
    const dot = value.indexOf('.');
    const version = dot >= 0 ? value.slice(0, dot) : '';
    if (version !== SHARE_VERSION) {
      return fail(`This share link has version "${version.slice(0, 16)}"; this editor reads "${SHARE_VERSION}". It may come from a newer editor.`);
    }
    const bytes = base64UrlToBytes(value.slice(dot + 1));
    if (!bytes || bytes.length === 0) return fail('The share link is damaged: its data is not valid base64url.');
    let inflated: Uint8Array | undefined;
    try {
      inflated = inflateCapped(bytes, MAX_INFLATED_BYTES);
    } catch (e) {
      return fail(`The share link is damaged or truncated: the compressed data cannot be read (${errorMessage(e)}).`);
    }
    if (!inflated) return fail(`The shared document is larger than ${MAX_INFLATED_BYTES / 1024 / 1024} MiB when unpacked; refused.`);
    let text: string;
    try {
      text = new TextDecoder('utf-8', { fatal: true }).decode(inflated);
    } catch {
      return fail('The share link is damaged: the document is not valid UTF-8 text.');
    }
    const parsed = parseDocumentText(text);
    if (!parsed.ok) {
      return fail(parsed.notJson ? `The share link is damaged: the document is not valid JSON (${parsed.reason}).` : `The shared document is not valid: ${parsed.reason}.`);
    }
    const sceneFileRequired = sceneFileOf(parsed.document);
    return sceneFileRequired ? { ok: true, document: parsed.document, sceneFileRequired } : { ok: true, document: parsed.document };
  } catch (e) {
    return fail(`The share link could not be read: ${errorMessage(e)}`);
  }
}

/** True when the hash looks like a share link (so the UI only reports errors for those). */
export function isShareFragment(hash: string): boolean {
  return (hash.startsWith('#') ? hash.slice(1) : hash).startsWith(SHARE_PREFIX);
}
