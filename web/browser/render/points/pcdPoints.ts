/**
 * Point clouds from PCD (the Point Cloud Library's format, pointclouds.org/documentation/tutorials/pcd_file_format.html):
 * ascii, binary and binary_compressed (LZF), decoded by three's PCDLoader. Before the loader runs,
 * the header is checked here: x/y/z present, sizes consistent, the data as long as the header
 * promises (PCDLoader would read past the end of a truncated binary file), and the decoded memory
 * within budget. The loader's float32 positions and linear colours become f64 positions and sRGB bytes.
 */
import { PCDLoader } from 'three/examples/jsm/loaders/PCDLoader.js';
import { builtBytesPerPoint, checkPointBudget, truncatedError } from './limits';
import { type DecodedPoints, findAscii, MAX_HEADER_BYTES } from './decodedPoints';

type DataKind = 'ascii' | 'binary' | 'binary_compressed';

interface PcdHeader { fields: string[]; size: number[]; count: number[]; points: number; data: DataKind; bodyStart: number }

function parseHeader(bytes: Uint8Array, fileName: string): PcdHeader {
  const notPcd = (why: string) => new Error(`${fileName} is not a PCD point cloud: ${why}.`);
  const dataAt = findAscii(bytes, '\nDATA ', MAX_HEADER_BYTES);
  if (dataAt < 0) throw notPcd('no "DATA" line in its first 64 kB');
  let bodyStart = dataAt;
  while (bodyStart < bytes.length && bytes[bodyStart] !== 0x0a) bodyStart++;
  bodyStart++;
  const lines = new TextDecoder('latin1').decode(bytes.subarray(0, bodyStart)).split(/\r?\n/);
  const entries = new Map<string, string[]>();
  for (const line of lines) {
    const words = line.trim().split(/\s+/);
    if (words[0] && !words[0].startsWith('#')) entries.set(words[0].toUpperCase(), words.slice(1));
  }
  const fields = entries.get('FIELDS');
  if (!fields) throw notPcd('its header has no "FIELDS" line');
  const numbers = (key: string, fallback: number[]) => (entries.get(key) ?? fallback.map(String)).map(Number);
  const size = numbers('SIZE', []);
  const count = numbers('COUNT', fields.map(() => 1));
  if (size.length !== fields.length || count.length !== fields.length || [...size, ...count].some((n) => !Number.isInteger(n) || n < 1)) {
    throw notPcd('its FIELDS, SIZE and COUNT lines do not match');
  }
  const width = Number(entries.get('WIDTH')?.[0] ?? NaN);
  const height = Number(entries.get('HEIGHT')?.[0] ?? 1);
  const points = Number(entries.get('POINTS')?.[0] ?? width * height);
  if (!Number.isSafeInteger(points) || points < 0) throw notPcd('its header has no valid POINTS count');
  const data = entries.get('DATA')?.[0]?.toLowerCase();
  if (data !== 'ascii' && data !== 'binary' && data !== 'binary_compressed') throw notPcd(`unknown DATA "${data}"`);
  for (const axis of ['x', 'y', 'z']) if (!fields.includes(axis)) throw notPcd(`its points have no ${axis}`);
  return { fields, size, count, points, data, bodyStart };
}

/** Memory PCDLoader and we take per point: its JS arrays (8 bytes per value) and their float32 copies (4), plus ours. */
function decodedBytesPerPoint(header: PcdHeader, rowBytes: number): number {
  const has = (f: string) => header.fields.includes(f);
  const values = 3 + (has('rgb') ? 3 : 0) + (has('normal_x') ? 3 : 0) + (has('intensity') ? 1 : 0) + (has('label') ? 1 : 0);
  return values * 12 + (header.data === 'binary_compressed' ? rowBytes : 0) + builtBytesPerPoint(has('rgb'));
}

/** The points PCD data of this header holds, judged from its length (before decoding). */
function pointsPresent(bytes: Uint8Array, header: PcdHeader, rowBytes: number, fileName: string): number {
  const body = bytes.length - header.bodyStart;
  if (header.data === 'binary') return rowBytes > 0 ? Math.floor(body / rowBytes) : 0;
  if (header.data === 'binary_compressed') {
    if (body < 8) return 0;
    const view = new DataView(bytes.buffer, bytes.byteOffset + header.bodyStart, 8);
    const compressed = view.getUint32(0, true);
    const uncompressed = view.getUint32(4, true);
    if (uncompressed !== header.points * rowBytes) {
      throw new Error(`${fileName} is damaged: its compressed data unpacks to ${uncompressed} bytes, its header needs ${header.points * rowBytes}.`);
    }
    return body - 8 >= compressed ? header.points : Math.floor(((body - 8) / Math.max(1, compressed)) * header.points);
  }
  return header.points; // ascii: counted after decoding
}

/** Decodes a PCD file's points (and rgb colours). Throws a user-facing Error. */
export function readPcdPoints(buffer: ArrayBuffer, fileName: string): DecodedPoints {
  const bytes = new Uint8Array(buffer);
  const header = parseHeader(bytes, fileName);
  const rowBytes = header.size.reduce((sum, s, i) => sum + s * header.count[i]!, 0);
  checkPointBudget(fileName, header.points, header.points * decodedBytesPerPoint(header, rowBytes));
  const present = pointsPresent(bytes, header, rowBytes, fileName);
  if (present < header.points) throw truncatedError(fileName, header.points, present);
  let geometry;
  try {
    geometry = new PCDLoader().parse(buffer).geometry;
  } catch (e) {
    throw new Error(`${fileName} is damaged: ${e instanceof Error ? e.message.replace(/^THREE\.PCDLoader: /, '') : String(e)}.`);
  }
  const position = geometry.getAttribute('position');
  const found = position ? position.count : 0;
  if (found < header.points) throw truncatedError(fileName, header.points, found);
  const count = header.points;
  const positions = new Float64Array(count * 3);
  const source = position.array as Float32Array;
  for (let i = 0; i < count * 3; i++) positions[i] = source[i]!;
  const colour = geometry.getAttribute('color');
  let colors: Uint8Array | null = null;
  if (colour) {
    const linear = colour.array as Float32Array;
    colors = new Uint8Array(count * 3);
    for (let i = 0; i < count * 3; i++) colors[i] = linearToSrgbByte(linear[i]!);
  }
  geometry.dispose();
  return { positions, colors, count };
}

function linearToSrgbByte(c: number): number {
  const s = c <= 0.0031308 ? 12.92 * c : 1.055 * c ** (1 / 2.4) - 0.055;
  return Math.max(0, Math.min(255, Math.round(s * 255)));
}
