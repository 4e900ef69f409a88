/**
 * Plain point clouds from PLY (Turk 1994; paulbourke.net/dataformats/ply): the `vertex`
 * element's x/y/z and optional red/green/blue, in ascii, binary_little_endian and
 * binary_big_endian. Other elements (faces, …) before the vertices are skipped, after them ignored.
 *
 * Why not three's PLYLoader: it builds one JavaScript object per vertex and grows plain arrays of
 * every property (normals, custom ones) before copying them into typed arrays, so a cloud of
 * millions of points costs several times its size in memory and time. This reader decodes only
 * x/y/z (f64, so a LiDAR cloud at 5e6 m keeps its millimetres) and colour straight into typed
 * arrays, after checking the header's promise against the file's length. The unit tests check it
 * equals PLYLoader's positions on files written by python's plyfile, and reads three's PLYExporter.
 */
import { checkPointBudget, builtBytesPerPoint, truncatedError } from './limits';
import { type DecodedPoints, findAscii, MAX_HEADER_BYTES } from './decodedPoints';

type Format = 'ascii' | 'binary_little_endian' | 'binary_big_endian';

interface Property { name: string; type: string; listCount?: string }
interface Element { name: string; count: number; properties: Property[] }

const TYPE_SIZE: Record<string, number> = {
  char: 1, int8: 1, uchar: 1, uint8: 1, short: 2, int16: 2, ushort: 2, uint16: 2,
  int: 4, int32: 4, uint: 4, uint32: 4, float: 4, float32: 4, double: 8, float64: 8,
};
/** Full scale of each integer colour type (floats are 0–1). */
const COLOUR_SCALE: Record<string, number> = { uchar: 255, uint8: 255, char: 127, int8: 127, ushort: 65535, uint16: 65535, short: 32767, int16: 32767 };
const COLOUR_NAMES = [['red', 'green', 'blue'], ['r', 'g', 'b'], ['diffuse_red', 'diffuse_green', 'diffuse_blue']];

interface Header { format: Format; elements: Element[]; bodyStart: number }

function parseHeader(bytes: Uint8Array, fileName: string): Header {
  const notPly = (why: string) => new Error(`${fileName} is not a PLY point cloud: ${why}.`);
  if (!(bytes[0] === 0x70 && bytes[1] === 0x6c && bytes[2] === 0x79 && (bytes[3] === 0x0a || bytes[3] === 0x0d))) throw notPly('it does not start with "ply"');
  const end = findAscii(bytes, 'end_header', MAX_HEADER_BYTES);
  if (end < 0) throw notPly('no "end_header" in its first 64 kB');
  let bodyStart = end;
  if (bytes[bodyStart] === 0x0d) bodyStart++;
  if (bytes[bodyStart] === 0x0a) bodyStart++;
  const lines = new TextDecoder('latin1').decode(bytes.subarray(0, end)).split(/\r?\n|\r/);
  let format: Format | undefined;
  const elements: Element[] = [];
  for (const line of lines.slice(1)) {
    const words = line.trim().split(/\s+/);
    if (words[0] === 'format') {
      if (words[1] !== 'ascii' && words[1] !== 'binary_little_endian' && words[1] !== 'binary_big_endian') throw notPly(`unknown format "${words[1]}"`);
      format = words[1];
    } else if (words[0] === 'element') {
      const count = Number(words[2]);
      if (!Number.isSafeInteger(count) || count < 0) throw notPly(`element "${words[1]}" has count "${words[2]}"`);
      elements.push({ name: words[1] ?? '', count, properties: [] });
    } else if (words[0] === 'property') {
      const element = elements.at(-1);
      if (!element) throw notPly('a property comes before any element');
      const property: Property = words[1] === 'list' ? { name: words[4] ?? '', type: words[3] ?? '', listCount: words[2] } : { name: words[2] ?? '', type: words[1] ?? '' };
      if (!(property.type in TYPE_SIZE) || (property.listCount && !(property.listCount in TYPE_SIZE))) throw notPly(`property "${property.name}" has unknown type "${property.type}"`);
      element.properties.push(property);
    }
  }
  if (!format) throw notPly('its header has no "format" line');
  return { format, elements, bodyStart };
}

function readerFor(view: DataView, type: string, little: boolean): (at: number) => number {
  switch (type) {
    case 'char': case 'int8': return (at) => view.getInt8(at);
    case 'uchar': case 'uint8': return (at) => view.getUint8(at);
    case 'short': case 'int16': return (at) => view.getInt16(at, little);
    case 'ushort': case 'uint16': return (at) => view.getUint16(at, little);
    case 'int': case 'int32': return (at) => view.getInt32(at, little);
    case 'uint': case 'uint32': return (at) => view.getUint32(at, little);
    case 'float': case 'float32': return (at) => view.getFloat32(at, little);
    default: return (at) => view.getFloat64(at, little);
  }
}

/** Byte length of one binary row of `element` starting at `at` (list lengths read from the data). */
function binaryRowBytes(element: Element, view: DataView, at: number, little: boolean): number {
  let size = 0;
  for (const p of element.properties) {
    if (p.listCount) {
      const n = readerFor(view, p.listCount, little)(at + size);
      size += TYPE_SIZE[p.listCount]! + n * TYPE_SIZE[p.type]!;
    } else size += TYPE_SIZE[p.type]!;
  }
  return size;
}

/** Decodes the vertex positions (and colours) of a PLY file. Throws a user-facing Error. */
export function readPlyPoints(buffer: ArrayBuffer, fileName: string): DecodedPoints {
  const bytes = new Uint8Array(buffer);
  const header = parseHeader(bytes, fileName);
  const vertexIndex = header.elements.findIndex((e) => e.name === 'vertex');
  const vertex = header.elements[vertexIndex];
  if (!vertex) throw new Error(`${fileName} is not a PLY point cloud: it has no "vertex" element.`);
  const names = vertex.properties.map((p) => p.name);
  const xyz = ['x', 'y', 'z'].map((n) => names.indexOf(n));
  if (xyz.some((i) => i < 0)) throw new Error(`${fileName} is not a PLY point cloud: its vertices have no x, y, z.`);
  if (vertex.properties.some((p) => p.listCount)) throw new Error(`${fileName}: vertices with list properties are not supported.`);
  const rgbNames = COLOUR_NAMES.find((set) => set.every((n) => names.includes(n)));
  const rgb = rgbNames?.map((n) => names.indexOf(n)) ?? null;
  const count = vertex.count;
  checkPointBudget(fileName, count, count * builtBytesPerPoint(rgb !== null));
  const positions = new Float64Array(count * 3);
  const colors = rgb ? new Uint8Array(count * 3) : null;
  const colourScale = rgb ? rgb.map((i) => COLOUR_SCALE[vertex.properties[i]!.type] ?? 1) : [];
  const found = header.format === 'ascii'
    ? readAscii(bytes, header, vertexIndex, xyz, rgb, colourScale, positions, colors, fileName)
    : readBinary(buffer, header, vertexIndex, xyz, rgb, colourScale, positions, colors, fileName);
  if (found < count) throw truncatedError(fileName, count, found);
  return { positions, colors, count };
}

function toByte(value: number, scale: number): number {
  return Math.max(0, Math.min(255, Math.round((value / scale) * 255)));
}

function readBinary(
  buffer: ArrayBuffer, header: Header, vertexIndex: number, xyz: number[], rgb: number[] | null, scale: number[],
  positions: Float64Array, colors: Uint8Array | null, fileName: string,
): number {
  const view = new DataView(buffer);
  const little = header.format === 'binary_little_endian';
  let at = header.bodyStart;
  for (const element of header.elements.slice(0, vertexIndex)) {
    for (let row = 0; row < element.count; row++) {
      if (at >= buffer.byteLength) throw truncatedError(fileName, header.elements[vertexIndex]!.count, 0);
      at += binaryRowBytes(element, view, at, little);
    }
  }
  const vertex = header.elements[vertexIndex]!;
  const offsets: number[] = [];
  let stride = 0;
  for (const p of vertex.properties) {
    offsets.push(stride);
    stride += TYPE_SIZE[p.type]!;
  }
  const read = vertex.properties.map((p) => readerFor(view, p.type, little));
  const [rx, ry, rz] = xyz.map((i) => read[i]!);
  const [ox, oy, oz] = xyz.map((i) => offsets[i]!);
  const available = Math.min(vertex.count, Math.floor((buffer.byteLength - at) / stride));
  for (let i = 0; i < available; i++, at += stride) {
    positions[3 * i] = rx!(at + ox!);
    positions[3 * i + 1] = ry!(at + oy!);
    positions[3 * i + 2] = rz!(at + oz!);
    if (rgb && colors) {
      for (let c = 0; c < 3; c++) colors[3 * i + c] = toByte(read[rgb[c]!]!(at + offsets[rgb[c]!]!), scale[c]!);
    }
  }
  return available;
}

function readAscii(
  bytes: Uint8Array, header: Header, vertexIndex: number, xyz: number[], rgb: number[] | null, scale: number[],
  positions: Float64Array, colors: Uint8Array | null, fileName: string,
): number {
  const text = new TextDecoder('latin1').decode(bytes.subarray(header.bodyStart));
  let at = 0;
  const nextLine = (): string | null => {
    while (at < text.length) {
      let end = text.indexOf('\n', at);
      if (end < 0) end = text.length;
      const line = text.slice(at, end).trim();
      at = end + 1;
      if (line !== '') return line;
    }
    return null;
  };
  for (const element of header.elements.slice(0, vertexIndex)) {
    for (let row = 0; row < element.count; row++) if (nextLine() === null) return 0;
  }
  const vertex = header.elements[vertexIndex]!;
  const width = vertex.properties.length;
  for (let i = 0; i < vertex.count; i++) {
    const line = nextLine();
    if (line === null) return i;
    const words = line.split(/\s+/);
    if (words.length < width) {
      // The last line of a file cut mid-line: report it as truncated, not as bad data.
      if (nextLine() === null) return i;
      throw new Error(`${fileName}: vertex ${i + 1} has ${words.length} values, its header declares ${width}.`);
    }
    for (let c = 0; c < 3; c++) positions[3 * i + c] = asciiNumber(words[xyz[c]!]!, i, fileName);
    if (rgb && colors) for (let c = 0; c < 3; c++) colors[3 * i + c] = toByte(asciiNumber(words[rgb[c]!]!, i, fileName), scale[c]!);
  }
  return vertex.count;
}

function asciiNumber(word: string, vertex: number, fileName: string): number {
  const value = Number(word);
  if (!Number.isFinite(value)) throw new Error(`${fileName}: vertex ${vertex + 1} has "${word.slice(0, 20)}" where a number belongs.`);
  return value;
}
