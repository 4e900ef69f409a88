/**
 * What a scene file is, from its content (never trusting the extension alone): glTF, one of the
 * Gaussian-splat formats Spark draws, or a plain point cloud. A file whose content contradicts
 * its extension, a truncated file, and one past a limit (limits.ts) are refused here, before any
 * decoder runs, with a message naming what was wrong.
 *
 * Formats: 3DGS `.ply` (any SH degree) and PlayCanvas `.compressed.ply`; `.spz` v2–v4; `.splat`
 * (antimatter15: 32 bytes a splat, no header); `.ksplat` (a 4096-byte header, 1024 per section);
 * `.sog` (a zip with meta.json and WebP textures); point clouds: `.ply` without Gaussian
 * properties, `.pcd`.
 */
import { unzipSync } from 'fflate';
import { formatBytes } from '../gltf/limits';
import { readPlyHeader, looksLikePly } from './ply';
import { isGzip, isSpzV4, readSpzHeader } from './spz';
import { checkSplatBudget, MAX_SPLAT_FILE_BYTES } from './limits';

export type SplatFormat = 'ply' | 'compressed-ply' | 'spz' | 'splat' | 'ksplat' | 'sog';
export type PointFormat = 'ply' | 'pcd';

export type SceneFileKind =
  | { kind: 'gltf' }
  | { kind: 'splat'; format: SplatFormat; count: number; shDegree: number; spzVersion?: number }
  | { kind: 'points'; format: PointFormat };

/** File name endings of splat and point files (lower case, with the dot). */
export const SPLAT_EXTENSIONS = ['.ply', '.spz', '.splat', '.ksplat', '.sog', '.pcd'] as const;

/** The extension the name claims: '.spz', '.compressed.ply', '.glb', …, or '' when none. */
export function claimedExtension(name: string): string {
  const lower = name.toLowerCase();
  if (lower.endsWith('.compressed.ply')) return '.compressed.ply';
  const dot = lower.lastIndexOf('.');
  return dot > 0 ? lower.slice(dot) : '';
}

/** True when the name is one of the splat/point-cloud kinds (the caller then reads the whole file). */
export const isSplatOrPointFileName = (name: string): boolean => (SPLAT_EXTENSIONS as readonly string[]).includes(claimedExtension(name) === '.compressed.ply' ? '.ply' : claimedExtension(name));

const KSPLAT_HEADER_BYTES = 4096;
const KSPLAT_SECTION_HEADER_BYTES = 1024;
const SPLAT_ROW_BYTES = 32;
const ZIP_LOCAL = 0x04034b50;
const ZIP_END = 0x06054b50;

/** What the content looks like, regardless of the name: for the wrong-extension message. */
export function contentName(b: Uint8Array): string | null {
  if (b.length >= 4 && b[0] === 0x67 && b[1] === 0x6c && b[2] === 0x54 && b[3] === 0x46) return 'a binary glTF (.glb)';
  if (looksLikePly(b)) return 'a PLY file';
  if (isSpzV4(b) || isGzip(b)) return isGzip(b) ? 'gzip data (an .spz v2/v3 is gzip)' : 'an SPZ file';
  if (b.length >= 4 && new DataView(b.buffer, b.byteOffset, 4).getUint32(0, true) === ZIP_LOCAL) return 'a zip archive (a .sog is one)';
  const text = new TextDecoder('latin1').decode(b.subarray(0, 64)).trimStart();
  if (text.startsWith('{')) return 'JSON text';
  if (/^(# \.PCD|VERSION|FIELDS)/.test(text)) return 'a PCD point cloud';
  if (/^<(!doctype|html)/i.test(text)) return 'a web page (HTML)';
  return null;
}

function mismatch(name: string, expected: string, b: Uint8Array): Error {
  const actual = contentName(b);
  return new Error(`It is named ${claimedExtension(name) || `"${name}"`} but ${actual ? `its content is ${actual}` : `its content is not ${expected}`}; rename it to what it is, or export it again.`);
}

function truncated(what: string, need: number, have: number): Error {
  return new Error(`It ends early: ${what} needs ${need.toLocaleString('en-US')} bytes but the file has ${have.toLocaleString('en-US')} (a truncated file — download or copy it again).`);
}

/** Inspects a whole splat/point file (bytes as read) and refuses what cannot open; throws an Error with a user-facing message. */
export function inspectSplatOrPointFile(name: string, b: Uint8Array): SceneFileKind {
  if (b.length > MAX_SPLAT_FILE_BYTES) throw new Error(`It is ${formatBytes(b.length)}; the editor opens splat and point files of at most ${formatBytes(MAX_SPLAT_FILE_BYTES)}.`);
  if (b.length === 0) throw new Error('It is empty (0 bytes).');
  const ext = claimedExtension(name);
  switch (ext) {
    case '.ply':
    case '.compressed.ply': {
      if (!looksLikePly(b)) throw mismatch(name, 'a PLY file', b);
      const h = readPlyHeader(b);
      if (h.bodyBytes !== null && h.headerBytes + h.bodyBytes > b.length) throw truncated(`its header's ${h.count.toLocaleString('en-US')} ${h.kind === 'points' ? 'points' : 'splats'}`, h.headerBytes + h.bodyBytes, b.length);
      if (h.kind === 'points') return { kind: 'points', format: 'ply' };
      checkSplatBudget(h.count, h.shDegree);
      return { kind: 'splat', format: h.kind === 'compressed-gaussians' ? 'compressed-ply' : 'ply', count: h.count, shDegree: h.shDegree };
    }
    case '.spz': {
      if (!isSpzV4(b) && !isGzip(b)) throw mismatch(name, 'an SPZ file', b);
      const h = readSpzHeader(b);
      checkSplatBudget(h.count, h.shDegree);
      return { kind: 'splat', format: 'spz', count: h.count, shDegree: h.shDegree, spzVersion: h.version };
    }
    case '.splat': {
      const other = contentName(b);
      if (other) throw mismatch(name, 'a .splat file', b);
      if (b.length % SPLAT_ROW_BYTES !== 0) throw new Error(`Its size (${b.length.toLocaleString('en-US')} bytes) is not a whole number of 32-byte splats (a truncated .splat file — download or copy it again).`);
      const count = b.length / SPLAT_ROW_BYTES;
      checkSplatRows(b, count);
      checkSplatBudget(count, 0);
      return { kind: 'splat', format: 'splat', count, shDegree: 0 };
    }
    case '.ksplat': {
      if (contentName(b)) throw mismatch(name, 'a .ksplat file', b);
      if (b.length < KSPLAT_HEADER_BYTES) throw truncated('a .ksplat header', KSPLAT_HEADER_BYTES, b.length);
      const v = new DataView(b.buffer, b.byteOffset, b.length);
      const major = v.getUint8(0);
      const minor = v.getUint8(1);
      const maxSections = v.getUint32(4, true);
      const sections = v.getUint32(8, true);
      const count = v.getUint32(16, true);
      if (major !== 0 || minor < 1 || sections > maxSections || maxSections > 1_000_000) throw new Error(`Its header is not a .ksplat header (version ${major}.${minor}, ${sections} of ${maxSections} sections).`);
      if (KSPLAT_HEADER_BYTES + maxSections * KSPLAT_SECTION_HEADER_BYTES > b.length) throw truncated(`its ${maxSections} section headers`, KSPLAT_HEADER_BYTES + maxSections * KSPLAT_SECTION_HEADER_BYTES, b.length);
      checkSplatBudget(count, 0);
      return { kind: 'splat', format: 'ksplat', count, shDegree: 0 };
    }
    case '.sog': {
      if (b.length < 4 || new DataView(b.buffer, b.byteOffset, 4).getUint32(0, true) !== ZIP_LOCAL) throw mismatch(name, 'a .sog (zip) file', b);
      if (!hasZipEnd(b)) throw new Error('Its zip archive has no end record (a truncated .sog file — download or copy it again).');
      const meta = sogMeta(b);
      checkSplatBudget(meta.count, meta.shDegree);
      return { kind: 'splat', format: 'sog', count: meta.count, shDegree: meta.shDegree };
    }
    case '.pcd': {
      const text = new TextDecoder('latin1').decode(b.subarray(0, 4096));
      if (!/^(# \.PCD|VERSION|FIELDS)/m.test(text.trimStart())) throw mismatch(name, 'a PCD point cloud', b);
      return { kind: 'points', format: 'pcd' };
    }
    default:
      throw new Error(`Its extension "${ext}" is not a scene format; the editor opens .glb/.gltf, splats (.ply, .spz, .splat, .ksplat, .sog) and point clouds (.ply, .pcd).`);
  }
}

/** A .splat row holds a position and linear scales: check the first rows are finite numbers (a renamed file is not). */
export function checkSplatRows(b: Uint8Array, count: number): void {
  const v = new DataView(b.buffer, b.byteOffset, b.length);
  for (let i = 0; i < Math.min(count, 64); i++) {
    for (let k = 0; k < 6; k++) {
      const x = v.getFloat32(i * SPLAT_ROW_BYTES + 4 * k, true);
      if (!Number.isFinite(x) || (k >= 3 && x < 0)) throw new Error(`Its splat ${i + 1} has ${k < 3 ? 'a position' : 'a scale'} of ${x}, so it is not a .splat file (or a damaged one).`);
    }
  }
}

function hasZipEnd(b: Uint8Array): boolean {
  const v = new DataView(b.buffer, b.byteOffset, b.length);
  for (let at = b.length - 22; at >= Math.max(0, b.length - 22 - 65535); at--) if (v.getUint32(at, true) === ZIP_END) return true;
  return false;
}

/** The splat count and SH degree from a .sog's meta.json (version 2 `count`, or version 1 `means.shape`). */
function sogMeta(b: Uint8Array): { count: number; shDegree: number } {
  let files: Record<string, Uint8Array>;
  try {
    files = unzipSync(b, { filter: (f) => f.name === 'meta.json' || f.name.endsWith('/meta.json') });
  } catch (error) {
    throw new Error(`Its zip archive is damaged (${error instanceof Error ? error.message : String(error)}).`);
  }
  const entry = Object.values(files)[0];
  if (!entry) throw new Error('Its zip archive has no meta.json, so it is not a .sog file.');
  let meta: Record<string, unknown>;
  try {
    meta = JSON.parse(new TextDecoder().decode(entry)) as Record<string, unknown>;
  } catch {
    throw new Error('Its meta.json is not valid JSON (a damaged .sog file).');
  }
  const means = meta.means as { shape?: unknown } | undefined;
  const count = typeof meta.count === 'number' ? meta.count : Array.isArray(means?.shape) && typeof means.shape[0] === 'number' ? means.shape[0] : NaN;
  if (!Number.isSafeInteger(count) || count < 0) throw new Error('Its meta.json gives no splat count (a damaged .sog file).');
  const shN = meta.shN as { bands?: unknown } | undefined;
  return { count, shDegree: typeof shN?.bands === 'number' ? shN.bands : shN ? 3 : 0 };
}
