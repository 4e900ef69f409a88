/**
 * A small EBML (Matroska/WebM) reader and writer for the elements near the
 * start and end of a file — SeekHead, Tracks, Cues — parsed into a tree,
 * changed, and written back. Element IDs are kept as their bytes; sizes keep
 * their original width when the new size fits in it (so an untouched element
 * is written back byte for byte), else the shortest width that holds it.
 * Clusters (the video data) are never parsed; sinks keep them as Blob slices.
 */

export interface EbmlElement {
  /** The ID as written, e.g. 0x1654AE6B for Tracks. */
  id: number;
  /** Bytes of the size field as read (1 … 8); a new element may leave it 0 (shortest). */
  sizeWidth: number;
  /** Children (master elements this module descends into), else the raw data. */
  children?: EbmlElement[];
  data?: Uint8Array;
}

export const EBML_ID = Object.freeze({
  Segment: 0x18538067, SeekHead: 0x114d9b74, Seek: 0x4dbb, SeekID: 0x53ab, SeekPosition: 0x53ac,
  Tracks: 0x1654ae6b, TrackEntry: 0xae, Video: 0xe0, Cluster: 0x1f43b675, Cues: 0x1c53bb6b,
  CuePoint: 0xbb, CueTrackPositions: 0xb7, CueClusterPosition: 0xf1,
  Projection: 0x7670, ProjectionType: 0x7671, ProjectionPrivate: 0x7672,
  ProjectionPoseYaw: 0x7673, ProjectionPosePitch: 0x7674, ProjectionPoseRoll: 0x7675,
});

/** Master elements the parser descends into. */
const MASTERS = new Set<number>([EBML_ID.SeekHead, EBML_ID.Seek, EBML_ID.Tracks, EBML_ID.TrackEntry, EBML_ID.Video, EBML_ID.Cues, EBML_ID.CuePoint, EBML_ID.CueTrackPositions, EBML_ID.Projection]);

/** An element header at `offset`: its ID, the size, and where its data starts. `size` is null for "unknown". */
export function readHeader(bytes: Uint8Array, offset: number): { id: number; idWidth: number; size: number | null; sizeWidth: number; dataStart: number } {
  const first = bytes[offset];
  if (first === undefined) throw new RangeError(`EBML: no element at byte ${offset}`);
  const idWidth = Math.clz32(first) - 23;
  if (idWidth < 1 || idWidth > 4) throw new RangeError(`EBML: bad element ID at byte ${offset}`);
  let id = 0;
  for (let i = 0; i < idWidth; i++) id = id * 256 + bytes[offset + i]!;
  const sizeFirst = bytes[offset + idWidth];
  if (sizeFirst === undefined || sizeFirst === 0) throw new RangeError(`EBML: bad size at byte ${offset + idWidth}`);
  const sizeWidth = Math.clz32(sizeFirst) - 23;
  let size = sizeFirst & (0xff >> sizeWidth);
  let allOnes = size === 0xff >> sizeWidth;
  for (let i = 1; i < sizeWidth; i++) {
    const b = bytes[offset + idWidth + i]!;
    size = size * 256 + b;
    allOnes &&= b === 0xff;
  }
  return { id, idWidth, size: allOnes ? null : size, sizeWidth, dataStart: offset + idWidth + sizeWidth };
}

/** Parses the elements of `bytes` (a master element's data). */
export function parseElements(bytes: Uint8Array): EbmlElement[] {
  const out: EbmlElement[] = [];
  let offset = 0;
  while (offset < bytes.length) {
    const h = readHeader(bytes, offset);
    if (h.size === null) throw new RangeError('EBML: an element of unknown size inside a parsed element');
    const data = bytes.subarray(h.dataStart, h.dataStart + h.size);
    out.push(MASTERS.has(h.id) ? { id: h.id, sizeWidth: h.sizeWidth, children: parseElements(data) } : { id: h.id, sizeWidth: h.sizeWidth, data });
    offset = h.dataStart + h.size;
  }
  return out;
}

function idBytes(id: number): number[] {
  const out: number[] = [];
  for (let v = id; v > 0; v = Math.floor(v / 256)) out.unshift(v % 256);
  return out;
}

/** The size field for `size` in at least `minWidth` bytes (EBML variable-length integer). */
export function sizeField(size: number, minWidth = 0): number[] {
  let width = Math.max(1, minWidth);
  while (size >= 2 ** (7 * width) - 1) width++;
  if (width > 8) throw new RangeError(`EBML: size ${size} is too large`);
  const out = new Array<number>(width);
  let v = size;
  for (let i = width - 1; i >= 0; i--) {
    out[i] = v % 256;
    v = Math.floor(v / 256);
  }
  out[0]! |= 0x80 >> (width - 1);
  return out;
}

/** An unsigned integer's data in at least `minWidth` bytes. */
export function uintData(value: number, minWidth = 1): Uint8Array<ArrayBuffer> {
  let width = Math.max(1, minWidth);
  while (value >= 2 ** (8 * width)) width++;
  const out = new Uint8Array(width);
  let v = value;
  for (let i = width - 1; i >= 0; i--) {
    out[i] = v % 256;
    v = Math.floor(v / 256);
  }
  return out;
}

export function readUint(data: Uint8Array): number {
  let v = 0;
  for (const b of data) v = v * 256 + b;
  return v;
}

/** Writes `elements` back to bytes. */
export function writeElements(elements: readonly EbmlElement[]): Uint8Array<ArrayBuffer> {
  const parts: Uint8Array[] = [];
  let length = 0;
  for (const e of elements) {
    const data = e.children ? writeElements(e.children) : (e.data ?? new Uint8Array(0));
    const header = Uint8Array.from([...idBytes(e.id), ...sizeField(data.length, e.sizeWidth)]);
    parts.push(header, data);
    length += header.length + data.length;
  }
  const out = new Uint8Array(length);
  let offset = 0;
  for (const p of parts) {
    out.set(p, offset);
    offset += p.length;
  }
  return out;
}

/** Every element with `id` in the tree, depth first. */
export function findAll(elements: readonly EbmlElement[], id: number): EbmlElement[] {
  return elements.flatMap((e) => [...(e.id === id ? [e] : []), ...(e.children ? findAll(e.children, id) : [])]);
}
