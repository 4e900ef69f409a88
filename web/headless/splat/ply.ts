/**
 * The header of a `.ply` file (ASCII or binary): its elements and their properties, and what
 * the file is — 3D Gaussians (3DGS: x y z, f_dc_*, opacity, scale_*, rot_*), PlayCanvas's
 * compressed Gaussians (`chunk` + `vertex` with packed_*), or a plain point cloud (x y z with
 * optional colour). Only the header is read; the body's expected size tells a truncated file.
 */

/** Bytes of the header searched for `end_header`. */
export const PLY_HEADER_MAX_BYTES = 64 * 1024;

const TYPE_BYTES: Record<string, number> = { char: 1, uchar: 1, int8: 1, uint8: 1, short: 2, ushort: 2, int16: 2, uint16: 2, int: 4, uint: 4, int32: 4, uint32: 4, float: 4, float32: 4, double: 8, float64: 8 };

export interface PlyElement {
  name: string;
  count: number;
  properties: string[];
  /** Bytes per row for binary files (null when a property is a list). */
  rowBytes: number | null;
}

export type PlyKind = 'gaussians' | 'compressed-gaussians' | 'points';

export interface PlyHeader {
  format: 'ascii' | 'binary_little_endian' | 'binary_big_endian';
  headerBytes: number;
  elements: PlyElement[];
  kind: PlyKind;
  /** Gaussians (or points) in the file. */
  count: number;
  /** Spherical-harmonic degree of a Gaussian file (0–3), else 0. */
  shDegree: number;
  /** Bytes the body must have (binary files with fixed rows), else null. */
  bodyBytes: number | null;
}

/** True when `head` starts like a PLY file. */
export const looksLikePly = (head: Uint8Array): boolean => head.length >= 4 && head[0] === 0x70 && head[1] === 0x6c && head[2] === 0x79 && (head[3] === 0x0a || head[3] === 0x0d);

/** Reads the header from the first bytes of the file; throws an Error with a user-facing message. */
export function readPlyHeader(head: Uint8Array): PlyHeader {
  if (!looksLikePly(head)) throw new Error('It does not start with "ply", so it is not a PLY file.');
  const text = new TextDecoder('latin1').decode(head.subarray(0, PLY_HEADER_MAX_BYTES));
  const end = text.indexOf('end_header');
  if (end < 0) throw new Error(`Its PLY header has no "end_header" in the first ${PLY_HEADER_MAX_BYTES / 1024} KiB (a truncated or damaged file).`);
  const newline = text.indexOf('\n', end);
  if (newline < 0) throw new Error('Its PLY header ends without a newline (a truncated file).');
  const lines = text.slice(0, end).split(/\r?\n/);
  let format: PlyHeader['format'] | null = null;
  const elements: PlyElement[] = [];
  for (const raw of lines) {
    const words = raw.trim().split(/\s+/);
    if (words[0] === 'format') {
      if (words[1] !== 'ascii' && words[1] !== 'binary_little_endian' && words[1] !== 'binary_big_endian') throw new Error(`Its PLY format "${words[1] ?? ''}" is not ascii or binary.`);
      format = words[1];
    } else if (words[0] === 'element') {
      const count = Number(words[2]);
      if (!Number.isSafeInteger(count) || count < 0) throw new Error(`Its PLY element "${words[1] ?? ''}" has a bad count "${words[2] ?? ''}".`);
      elements.push({ name: words[1] ?? '', count, properties: [], rowBytes: 0 });
    } else if (words[0] === 'property') {
      const element = elements.at(-1);
      if (!element) throw new Error('Its PLY header names a property before any element.');
      if (words[1] === 'list') {
        element.rowBytes = null;
        element.properties.push(words[4] ?? '');
      } else {
        const size = TYPE_BYTES[words[1] ?? ''];
        if (size === undefined) throw new Error(`Its PLY property type "${words[1] ?? ''}" is unknown.`);
        if (element.rowBytes !== null) element.rowBytes += size;
        element.properties.push(words[2] ?? '');
      }
    }
  }
  if (!format) throw new Error('Its PLY header has no "format" line.');
  const vertex = elements.find((e) => e.name === 'vertex');
  if (!vertex) throw new Error('It has no "vertex" element, so it holds neither splats nor points.');
  const has = (name: string) => vertex.properties.includes(name);
  if (!has('x') && !(elements.some((e) => e.name === 'chunk') && has('packed_position'))) throw new Error('Its vertices have no x, y, z positions.');
  const kind: PlyKind = elements.some((e) => e.name === 'chunk') && has('packed_position') ? 'compressed-gaussians' : has('f_dc_0') && has('opacity') && has('scale_0') && has('rot_0') ? 'gaussians' : 'points';
  const rest = vertex.properties.filter((p) => p.startsWith('f_rest_')).length;
  const shDegree = kind === 'compressed-gaussians' ? shDegreeOfRest(elements.find((e) => e.name === 'sh')?.properties.length ?? 0) : kind === 'gaussians' ? shDegreeOfRest(rest) : 0;
  const fixed = format !== 'ascii' && elements.every((e) => e.rowBytes !== null);
  const bodyBytes = fixed ? elements.reduce((sum, e) => sum + e.count * e.rowBytes!, 0) : null;
  return { format, headerBytes: newline + 1, elements, kind, count: vertex.count, shDegree, bodyBytes };
}

/** SH degree from the number of rest coefficients (3 channels × 3, 8, 15); anything else rounds down. */
function shDegreeOfRest(rest: number): number {
  if (rest >= 45) return 3;
  if (rest >= 24) return 2;
  if (rest >= 9) return 1;
  return 0;
}
