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
