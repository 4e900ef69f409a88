/**
 * Is an upload a Gaussian-splat or point-cloud file the editor opens? Decided by content, as
 * sceneCheck.ts decides glTF, reading only the start and the end of the upload (constant memory):
 * a PLY whose header's elements fit the size (3DGS, compressed, or plain points), SPZ v4 whose
 * table of contents fits, SPZ v2/v3 (gzip) whose trailer matches its header, a .sog zip with an
 * end record and a meta.json, a PCD header, a .ksplat header, or a .splat (32-byte rows of finite
 * positions and scales). The same checks as the editor's (web/headless/splat).
 */
import { looksLikePly, PLY_HEADER_MAX_BYTES, readPlyHeader } from '../web/headless/splat/ply';
import { isGzip, isSpzV4, readSpzHeaderFrom } from '../web/headless/splat/spz';
import { checkSplatRows } from '../web/headless/splat/sceneFormat';

export type SplatSceneFormat = 'ply' | 'spz' | 'sog' | 'pcd' | 'ksplat' | 'splat';

export type SplatCheck = { ok: true; format: SplatSceneFormat } | { ok: false; reason: 'invalid'; message: string };

type ReadAt = (offset: number, length: number) => Promise<Uint8Array>;

const ZIP_LOCAL = 0x04034b50;
const ZIP_END = 0x06054b50;
const ZIP_END_MAX = 22 + 65535;

const invalid = (message: string): SplatCheck => ({ ok: false, reason: 'invalid', message });

/** The check for a splat or point file, or null when the upload is none of those formats. */
export async function checkSplatScene(read: ReadAt, size: number): Promise<SplatCheck | null> {
  const head = await read(0, Math.min(size, PLY_HEADER_MAX_BYTES));
  const v = new DataView(head.buffer, head.byteOffset, head.byteLength);
  try {
    if (looksLikePly(head)) {
      const h = readPlyHeader(head);
      if (h.bodyBytes !== null && h.headerBytes + h.bodyBytes > size) return invalid(`The PLY file ends early: its header's ${h.count} ${h.kind === 'points' ? 'points' : 'splats'} need ${h.headerBytes + h.bodyBytes} bytes, but ${size} were uploaded (a truncated file).`);
      return { ok: true, format: 'ply' };
    }
    if (isSpzV4(head) || isGzip(head)) {
      readSpzHeaderFrom(head, size, await read(Math.max(0, size - 4), Math.min(4, size)));
      return { ok: true, format: 'spz' };
    }
  } catch (error) {
    return invalid(`The ${looksLikePly(head) ? 'PLY' : 'SPZ'} file is damaged: ${error instanceof Error ? error.message : String(error)}`);
  }
  if (head.length >= 4 && v.getUint32(0, true) === ZIP_LOCAL) return checkSog(read, size);
  const text = new TextDecoder('latin1').decode(head.subarray(0, 256)).trimStart();
  if (/^(# \.PCD|VERSION|FIELDS)/.test(text)) return { ok: true, format: 'pcd' };
  if (head.length >= 20 && head[0] === 0 && head[1]! >= 1 && v.getUint32(8, true) <= v.getUint32(4, true) && v.getUint32(4, true) <= 1_000_000 && size >= 4096 + 1024 * v.getUint32(4, true)) return { ok: true, format: 'ksplat' };
  if (size >= 32 && size % 32 === 0) {
    try {
      checkSplatRows(head.subarray(0, head.length - (head.length % 32)), Math.floor(head.length / 32));
      return { ok: true, format: 'splat' };
    } catch {
      return null;
    }
  }
  return null;
}

/** A .sog: a zip whose end record is there and whose central directory names meta.json; null for another (or a cut-off) zip. */
async function checkSog(read: ReadAt, size: number): Promise<SplatCheck | null> {
  const tailStart = Math.max(0, size - ZIP_END_MAX);
  const tail = await read(tailStart, size - tailStart);
  const t = new DataView(tail.buffer, tail.byteOffset, tail.byteLength);
  let end = -1;
  for (let at = tail.length - 22; at >= 0; at--) {
    if (t.getUint32(at, true) === ZIP_END) {
      end = at;
      break;
    }
  }
  // Without its end record a zip cannot be told from any other (a truncated .sog is one).
  if (end < 0) return null;
  const dirSize = t.getUint32(end + 12, true);
  const dirOffset = t.getUint32(end + 16, true);
  if (dirOffset + dirSize > size || dirSize > 16 * 1024 * 1024) return invalid('The zip archive’s directory runs past the end of the file (a damaged .sog file).');
  const dir = new TextDecoder('latin1').decode(await read(dirOffset, dirSize));
  if (!/(^|\/)meta\.json/m.test(dir.replace(/[^\x20-\x7e]/g, '\n'))) return null;
  return { ok: true, format: 'sog' };
}

/** How much of an upload's end UploadEnds keeps: a .sog's end record and its (small) central directory before it. */
const KEPT_TAIL_BYTES = 1024 * 1024 + ZIP_END_MAX;

/**
 * The start and the end of an upload as it streams past (at most PLY_HEADER_MAX_BYTES and
 * KEPT_TAIL_BYTES), so checkSplatScene can run on an upload that is not kept in memory. A read
 * outside what is kept fails, which checkSplatScene reports as a damaged file.
 */
export class UploadEnds {
  private head = new Uint8Array(0);
  /** The last chunks, together at least KEPT_TAIL_BYTES when the upload is that long (copies: callers may reuse their buffers). */
  private readonly chunks: Uint8Array[] = [];
  private chunkBytes = 0;
  private size = 0;

  push(chunk: Uint8Array): void {
    if (this.head.length < PLY_HEADER_MAX_BYTES) {
      const take = chunk.subarray(0, PLY_HEADER_MAX_BYTES - this.head.length);
      const head = new Uint8Array(this.head.length + take.length);
      head.set(this.head);
      head.set(take, this.head.length);
      this.head = head;
    }
    this.chunks.push(chunk.slice());
    this.chunkBytes += chunk.length;
    while (this.chunks.length > 1 && this.chunkBytes - this.chunks[0]!.length >= KEPT_TAIL_BYTES) this.chunkBytes -= this.chunks.shift()!.length;
    this.size += chunk.length;
  }

  readonly read = async (offset: number, length: number): Promise<Uint8Array> => {
    if (offset + length <= this.head.length) return this.head.subarray(offset, offset + length);
    const tailStart = this.size - this.chunkBytes;
    if (offset < tailStart) throw new Error(`bytes ${offset}–${offset + length} lie between the start and the end the check reads`);
    const tail = new Uint8Array(this.chunkBytes);
    let at = 0;
    for (const c of this.chunks) {
      tail.set(c, at);
      at += c.length;
    }
    return tail.subarray(offset - tailStart, offset - tailStart + length);
  };
}
