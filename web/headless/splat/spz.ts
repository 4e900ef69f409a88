/**
 * SPZ (Niantic's compressed Gaussian splats): the header, the checks that tell a truncated or
 * foreign file, and the one conversion the editor needs — version 4 to version 3.
 *
 * Versions 2 and 3 are one gzip stream holding a 16-byte header (u32 magic "NGSP", u32 version,
 * u32 point count, u8 SH degree, u8 fractional bits, u8 flags, u8 reserved) and then the
 * attribute blocks: positions (3 × 24-bit fixed point), alphas (u8), colours (3 × u8), scales
 * (3 × u8), rotations (3 × u8 in v2, 4 bytes "smallest three" in v3), SH (u8 per coefficient).
 * Version 4 (what @playcanvas/splat-transform 3.7 and the current Niantic library write) is not
 * gzip-wrapped: a 32-byte header (the same first 15 bytes, u8 stream count at 14+1, u32 offset of
 * the table of contents at 16), optional extensions, a table of contents of (u64 compressed,
 * u64 uncompressed) sizes, and one Zstandard stream per attribute block, in the same order and
 * encoding as version 3. Spark 2.2.0 reads only the gzip form ("Invalid gzip header" on v4), so
 * `spzV4ToV3` unpacks the streams (fzstd) and wraps the blocks unchanged in a stored gzip
 * (fflate, level 0: no recompression) — lossless and about as fast as a copy.
 */
import { decompress } from 'fzstd';
import { Gunzip, gzipSync } from 'fflate';

export const SPZ_MAGIC = 0x5053474e; // "NGSP" little endian
const V3_HEADER_BYTES = 16;
const V4_HEADER_BYTES = 32;
const TOC_ENTRY_BYTES = 16;
const FLAG_ANTIALIASED = 0x1;

export interface SpzHeader {
  version: number;
  count: number;
  shDegree: number;
  fractionalBits: number;
  flags: number;
  /** Gzip-wrapped (v2/v3) or Zstandard streams (v4). */
  container: 'gzip' | 'zstd';
}

/** SH coefficients per channel for degree 0–3 (SPZ stores 3 channels each). */
const shPerChannel = (degree: number) => (degree + 1) ** 2 - 1;

/** Byte sizes of the attribute blocks, in file order (positions, alphas, colours, scales, rotations[, SH]). */
export function spzBlockSizes(h: Pick<SpzHeader, 'version' | 'count' | 'shDegree'>): number[] {
  const n = h.count;
  const sizes = [9 * n, n, 3 * n, 3 * n, (h.version === 2 ? 3 : 4) * n];
  if (h.shDegree > 0) sizes.push(3 * shPerChannel(h.shDegree) * n);
  return sizes;
}

export const isGzip = (b: Uint8Array): boolean => b.length >= 2 && b[0] === 0x1f && b[1] === 0x8b;
export const isSpzV4 = (b: Uint8Array): boolean => b.length >= 8 && new DataView(b.buffer, b.byteOffset, 8).getUint32(0, true) === SPZ_MAGIC;

function parseHeader(b: Uint8Array, container: SpzHeader['container']): SpzHeader {
  if (b.length < V3_HEADER_BYTES) throw new Error('It is too short to hold an SPZ header (a truncated file).');
  const v = new DataView(b.buffer, b.byteOffset, b.length);
  if (v.getUint32(0, true) !== SPZ_MAGIC) throw new Error('It is not an SPZ file: its data does not start with "NGSP".');
  const version = v.getUint32(4, true);
  if (version < 2 || version > 4) throw new Error(`It is SPZ version ${version}; the editor reads versions 2 to 4.`);
  if (version === 4 && container !== 'zstd') throw new Error('It is SPZ version 4 inside gzip, which no SPZ writer produces (a damaged file).');
  if (version < 4 && container !== 'gzip') throw new Error(`It is SPZ version ${version} without its gzip wrapper (a damaged file).`);
  const shDegree = v.getUint8(12);
  if (shDegree > 3) throw new Error(`Its spherical harmonics are of degree ${shDegree}; the editor reads degrees 0 to 3.`);
  return { version, count: v.getUint32(8, true), shDegree, fractionalBits: v.getUint8(13), flags: v.getUint8(14), container };
}

/**
 * The header of an SPZ file, and a check that the whole file is there: for v4 the table of
 * contents must fit and the streams' sizes must add up to the file; for v2/v3 the gzip trailer's
 * length must be the size the header implies. Throws an Error with a user-facing message.
 */
export function readSpzHeader(bytes: Uint8Array): SpzHeader {
  return readSpzHeaderFrom(bytes, bytes.length, bytes.subarray(Math.max(0, bytes.length - 4)));
}

/**
 * The same check from parts of a file (the share server reads uploads in windows): `head` its
 * first bytes (the header and v4's table of contents; 64 KiB is plenty), `size` its length,
 * `tail` its last 4 bytes (the gzip trailer of v2/v3).
 */
export function readSpzHeaderFrom(head: Uint8Array, size: number, tail: Uint8Array): SpzHeader {
  if (isSpzV4(head)) {
    if (size < V4_HEADER_BYTES || head.length < V4_HEADER_BYTES) throw new Error('It is too short to hold an SPZ header (a truncated file).');
    const header = parseHeader(head, 'zstd');
    tableOfContents(head, header, size);
    return header;
  }
  if (!isGzip(head)) throw new Error('It is neither gzip-wrapped (SPZ v2/v3) nor starts with "NGSP" (SPZ v4), so it is not an SPZ file.');
  const header = parseHeader(gunzipHead(head, V3_HEADER_BYTES), 'gzip');
  const expected = V3_HEADER_BYTES + spzBlockSizes(header).reduce((a, b) => a + b, 0);
  if (tail.length < 4 || size < 22) throw new Error('It is too short to hold its gzip stream (a truncated file).');
  const trailer = new DataView(tail.buffer, tail.byteOffset + tail.length - 4, 4).getUint32(0, true);
  if (trailer !== expected % 2 ** 32) throw new Error(`It ends early: its header announces ${header.count.toLocaleString('en-US')} splats but the gzip stream does not close where they would end (a truncated file).`);
  return header;
}

interface TocEntry {
  offset: number;
  compressed: number;
  uncompressed: number;
}

function tableOfContents(bytes: Uint8Array, header: SpzHeader, size = bytes.length): TocEntry[] {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.length);
  const streams = v.getUint8(15);
  const tocOffset = v.getUint32(16, true);
  const sizes = spzBlockSizes(header);
  if (streams !== sizes.length) throw new Error(`Its header lists ${streams} data streams where SPZ v4 with SH degree ${header.shDegree} has ${sizes.length} (a damaged file).`);
  if (tocOffset < V4_HEADER_BYTES || tocOffset + streams * TOC_ENTRY_BYTES > Math.min(size, bytes.length)) throw new Error('It ends before its table of contents (a truncated file).');
  let offset = tocOffset + streams * TOC_ENTRY_BYTES;
  const entries: TocEntry[] = [];
  for (let i = 0; i < streams; i++) {
    const compressed = Number(v.getBigUint64(tocOffset + i * TOC_ENTRY_BYTES, true));
    const uncompressed = Number(v.getBigUint64(tocOffset + i * TOC_ENTRY_BYTES + 8, true));
    if (uncompressed !== sizes[i]) throw new Error(`Its data stream ${i + 1} holds ${uncompressed} bytes where ${header.count.toLocaleString('en-US')} splats need ${sizes[i]} (a damaged file).`);
    entries.push({ offset, compressed, uncompressed });
    offset += compressed;
  }
  if (offset > size) throw new Error(`It ends early: its streams need ${offset.toLocaleString('en-US')} bytes and the file has ${size.toLocaleString('en-US')} (a truncated file).`);
  return entries;
}

/** The first `length` bytes of the gzip stream's content (or fewer, when it holds less). */
function gunzipHead(bytes: Uint8Array, length: number): Uint8Array {
  const out = new Uint8Array(length);
  let filled = 0;
  const gunzip = new Gunzip((chunk) => {
    const take = Math.min(chunk.length, length - filled);
    out.set(chunk.subarray(0, take), filled);
    filled += take;
  });
  try {
    for (let at = 0; at < bytes.length && filled < length; at += 16384) gunzip.push(bytes.subarray(at, Math.min(bytes.length, at + 16384)));
  } catch {
    throw new Error('Its gzip data is damaged.');
  }
  return out.subarray(0, filled);
}

/** An SPZ v4 file rewritten as SPZ v3 (the same blocks, stored in gzip), for Spark. Throws on damaged streams. */
export function spzV4ToV3(bytes: Uint8Array, header: SpzHeader = readSpzHeader(bytes)): Uint8Array {
  if (header.container !== 'zstd') return bytes;
  const entries = tableOfContents(bytes, header);
  const total = V3_HEADER_BYTES + entries.reduce((a, e) => a + e.uncompressed, 0);
  const body = new Uint8Array(total);
  const v = new DataView(body.buffer);
  v.setUint32(0, SPZ_MAGIC, true);
  v.setUint32(4, 3, true);
  v.setUint32(8, header.count, true);
  v.setUint8(12, header.shDegree);
  v.setUint8(13, header.fractionalBits);
  v.setUint8(14, header.flags & FLAG_ANTIALIASED);
  let at = V3_HEADER_BYTES;
  entries.forEach((e, i) => {
    const target = body.subarray(at, at + e.uncompressed);
    let out: Uint8Array;
    try {
      out = decompress(bytes.subarray(e.offset, e.offset + e.compressed), target);
    } catch (error) {
      throw new Error(`Its data stream ${i + 1} could not be decompressed (${error instanceof Error ? error.message : String(error)}): a damaged file.`);
    }
    if (out.length !== e.uncompressed) throw new Error(`Its data stream ${i + 1} decompressed to ${out.length} bytes instead of ${e.uncompressed} (a damaged file).`);
    if (out.buffer !== body.buffer || out.byteOffset !== target.byteOffset) target.set(out);
    at += e.uncompressed;
  });
  return gzipSync(body, { level: 0 });
}
