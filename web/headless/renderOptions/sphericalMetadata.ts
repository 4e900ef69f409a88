/**
 * Spherical-video metadata for 360° renders, written into a finished file:
 * mediabunny (the muxer) writes neither the MP4 boxes nor the WebM element
 * (its WebM Projection is only the rectangular pose), so this module edits the
 * container after muxing — only its header and index; the video data stays
 * the Blob slices it was.
 *
 * MP4 (Google Spherical Video V2 RFC): in the video sample entry (avc1/av01),
 * `st3d` (stereo_mode 0 = mono) and `sv3d` { `svhd` (metadata source),
 * `proj` { `prhd` (pose yaw/pitch/roll 0), `equi` (bounds 0: the full sphere) } };
 * every enclosing box grows by their size. When `moov` comes before `mdat`
 * (fast start), the `free` box behind it gives up the room when it has enough;
 * otherwise every chunk offset (`stco`/`co64`) moves by the growth.
 *
 * WebM (Matroska Projection, the WebM spherical spec): `Projection`
 * { `ProjectionType` 1 = equirectangular, `ProjectionPrivate` (version 0, bounds 0) }
 * in the track's `Video`; the SeekHead's and Cues' positions after the grown
 * Tracks move by the growth, and a Segment of known size grows too.
 *
 * ffprobe shows both as the stream's "Spherical Mapping" side data (equirectangular).
 */
import { EBML_ID, findAll, parseElements, readHeader, readUint, sizeField, uintData, writeElements, type EbmlElement } from './ebml';

const METADATA_SOURCE = 'OptFlowCam';

/** `file` (a finished MP4 or WebM) with the metadata of a mono equirectangular 360° video. */
export async function withSphericalMetadata(file: Blob, container: 'mp4' | 'webm'): Promise<Blob> {
  return container === 'mp4' ? mp4WithSpherical(file) : webmWithSpherical(file);
}

const bytesOf = async (blob: Blob, start: number, end: number) => new Uint8Array(await blob.slice(start, end).arrayBuffer());
const ascii = (text: string) => [...text].map((c) => c.charCodeAt(0));
const u32 = (v: number) => [(v >>> 24) & 0xff, (v >>> 16) & 0xff, (v >>> 8) & 0xff, v & 0xff];
function box(type: string, ...payload: number[][]): number[] {
  const body = payload.flat();
  return [...u32(8 + body.length), ...ascii(type), ...body];
}
const FULL_BOX_V0 = [0, 0, 0, 0];

/** The `st3d` and `sv3d` boxes of a mono, full-sphere equirectangular video. */
export function mp4SphericalBoxes(): Uint8Array {
  const svhd = box('svhd', FULL_BOX_V0, [...ascii(METADATA_SOURCE), 0]);
  const prhd = box('prhd', FULL_BOX_V0, u32(0), u32(0), u32(0));
  const equi = box('equi', FULL_BOX_V0, u32(0), u32(0), u32(0), u32(0));
  return Uint8Array.from([...box('st3d', FULL_BOX_V0, [0]), ...box('sv3d', svhd, box('proj', prhd, equi))]);
}

interface Box { type: string; start: number; end: number; headerSize: number }

function readBoxes(bytes: Uint8Array, start: number, end: number): Box[] {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out: Box[] = [];
  for (let at = start; at + 8 <= end;) {
    let size = view.getUint32(at);
    let headerSize = 8;
    if (size === 1) {
      size = Number(view.getBigUint64(at + 8));
      headerSize = 16;
    } else if (size === 0) size = end - at;
    if (size < headerSize || at + size > end) throw new RangeError(`MP4: a box at byte ${at} runs past its parent`);
    out.push({ type: String.fromCharCode(...bytes.subarray(at + 4, at + 8)), start: at, end: at + size, headerSize });
    at += size;
  }
  return out;
}

/** Top-level boxes of `file`, read header by header. */
async function topLevelBoxes(file: Blob): Promise<Box[]> {
  const out: Box[] = [];
  for (let at = 0; at + 8 <= file.size;) {
    const head = await bytesOf(file, at, Math.min(file.size, at + 16));
    const view = new DataView(head.buffer);
    let size = view.getUint32(0);
    let headerSize = 8;
    if (size === 1) {
      size = Number(view.getBigUint64(8));
      headerSize = 16;
    } else if (size === 0) size = file.size - at;
    if (size < headerSize) throw new RangeError(`MP4: a box at byte ${at} has size ${size}`);
    out.push({ type: String.fromCharCode(...head.subarray(4, 8)), start: at, end: at + size, headerSize });
    at += size;
  }
  return out;
}

async function mp4WithSpherical(file: Blob): Promise<Blob> {
  const top = await topLevelBoxes(file);
  const moovBox = top.find((b) => b.type === 'moov');
  const mdatIndex = top.findIndex((b) => b.type === 'mdat');
  if (!moovBox || mdatIndex < 0) throw new Error('MP4: no moov or mdat box');
  const moov = await bytesOf(file, moovBox.start, moovBox.end);
  const rel = (b: Box) => ({ ...b, start: b.start - moovBox.start, end: b.end - moovBox.start });
  // moov > trak (the video one) > mdia > minf > stbl > stsd > the first sample entry.
  const path: Box[] = [rel(moovBox)];
  const child = (parent: Box, type: string, skip = 0) => readBoxes(moov, parent.start + parent.headerSize + skip, parent.end).find((b) => b.type === type);
  const traks = readBoxes(moov, 8, moov.length).filter((b) => b.type === 'trak');
  const video = traks.find((t) => {
    const hdlr = child(child(t, 'mdia') ?? t, 'hdlr');
    return hdlr && String.fromCharCode(...moov.subarray(hdlr.start + 16, hdlr.start + 20)) === 'vide';
  });
  if (!video) throw new Error('MP4: no video track');
  path.push(video);
  for (const type of ['mdia', 'minf', 'stbl', 'stsd']) {
    const next = child(path.at(-1)!, type);
    if (!next) throw new Error(`MP4: the video track has no ${type} box`);
    path.push(next);
  }
  // stsd: full box + entry count (8 bytes) before its entries.
  const entry = readBoxes(moov, path.at(-1)!.start + path.at(-1)!.headerSize + 8, path.at(-1)!.end)[0];
  if (!entry) throw new Error('MP4: no sample entry');
  path.push(entry);
  const extra = mp4SphericalBoxes();
  const grown = new Uint8Array(moov.length + extra.length);
  grown.set(moov.subarray(0, entry.end));
  grown.set(extra, entry.end);
  grown.set(moov.subarray(entry.end), entry.end + extra.length);
  const view = new DataView(grown.buffer);
  for (const b of path) {
    if (b.headerSize !== 8) throw new Error(`MP4: a 64-bit ${b.type} box is not supported here`);
    view.setUint32(b.start, b.end - b.start + extra.length);
  }
  const moovIndex = top.indexOf(moovBox);
  const parts: BlobPart[] = [file.slice(0, moovBox.start), grown];
  let restStart = moovBox.end;
  if (moovIndex < mdatIndex) {
    const free = top[moovIndex + 1];
    if (free && free.type === 'free' && (free.end - free.start === extra.length || free.end - free.start >= extra.length + 8)) {
      const left = free.end - free.start - extra.length;
      if (left > 0) parts.push(Uint8Array.from([...u32(left), ...ascii('free')]), new Uint8Array(left - 8));
      restStart = free.end;
    } else {
      shiftChunkOffsets(grown, extra.length);
    }
  }
  parts.push(file.slice(restStart));
  return new Blob(parts, { type: file.type });
}

/** Adds `delta` to every chunk offset (stco, co64) in `moov`. */
function shiftChunkOffsets(moov: Uint8Array, delta: number): void {
  const view = new DataView(moov.buffer, moov.byteOffset, moov.byteLength);
  const containers = new Set(['moov', 'trak', 'mdia', 'minf', 'stbl']);
  const visit = (start: number, end: number) => {
    for (const b of readBoxes(moov, start, end)) {
      const body = b.start + b.headerSize;
      if (containers.has(b.type)) visit(body, b.end);
      else if (b.type === 'stco' || b.type === 'co64') {
        const count = view.getUint32(body + 4);
        for (let i = 0; i < count; i++) {
          if (b.type === 'stco') view.setUint32(body + 8 + 4 * i, view.getUint32(body + 8 + 4 * i) + delta);
          else view.setBigUint64(body + 8 + 8 * i, view.getBigUint64(body + 8 + 8 * i) + BigInt(delta));
        }
      }
    }
  };
  visit(0, moov.length);
}

/** The Projection element of a full-sphere equirectangular video. */
export function webmProjection(): EbmlElement {
  return {
    id: EBML_ID.Projection, sizeWidth: 0,
    children: [
      { id: EBML_ID.ProjectionType, sizeWidth: 0, data: uintData(1) },
      { id: EBML_ID.ProjectionPrivate, sizeWidth: 0, data: new Uint8Array(20) },
    ],
  };
}

async function webmWithSpherical(file: Blob): Promise<Blob> {
  const start = await bytesOf(file, 0, Math.min(file.size, 64));
  const ebml = readHeader(start, 0);
  const segmentAt = ebml.dataStart + ebml.size!;
  const segmentHead = await bytesOf(file, segmentAt, segmentAt + 12);
  const segment = readHeader(segmentHead, 0);
  if (segment.id !== EBML_ID.Segment) throw new Error('WebM: no Segment after the EBML header');
  const segmentData = segmentAt + segment.dataStart;
  // The Segment's children up to the first Cluster, and where the Cues are.
  const children: { id: number; start: number; end: number }[] = [];
  for (let at = segmentData; at < file.size;) {
    const h = readHeader(await bytesOf(file, at, Math.min(file.size, at + 12)), 0);
    if (h.size === null) throw new Error('WebM: an element of unknown size (a live stream) cannot take spherical metadata');
    children.push({ id: h.id, start: at, end: at + h.dataStart + h.size });
    at += h.dataStart + h.size;
  }
  const find = (id: number) => children.find((c) => c.id === id);
  const tracksAt = find(EBML_ID.Tracks);
  const seekAt = find(EBML_ID.SeekHead);
  const cuesAt = find(EBML_ID.Cues);
  if (!tracksAt) throw new Error('WebM: no Tracks element');
  const read = async (c: { start: number; end: number }) => parseElements(await bytesOf(file, c.start, c.end));
  const tracks = await read(tracksAt);
  const videos = findAll(tracks, EBML_ID.Video);
  if (videos.length === 0) throw new Error('WebM: no video track');
  for (const v of videos) v.children = [...v.children!.filter((c) => c.id !== EBML_ID.Projection), webmProjection()];
  const newTracks = writeElements(tracks);
  const tracksDelta = newTracks.length - (tracksAt.end - tracksAt.start);
  const tracksRel = tracksAt.start - segmentData;
  // Positions (relative to the Segment's data) behind the Tracks move; a grown SeekHead moves them again.
  const seek = seekAt ? await read(seekAt) : null;
  const cues = cuesAt ? await read(cuesAt) : null;
  let seekDelta = 0;
  let newSeek = seekAt ? await bytesOf(file, seekAt.start, seekAt.end) : new Uint8Array(0);
  let newCues = cuesAt ? await bytesOf(file, cuesAt.start, cuesAt.end) : new Uint8Array(0);
  const seekRel = seekAt ? seekAt.start - segmentData : -1;
  for (let round = 0; round < 4; round++) {
    const moved = (p: number) => p + (p > tracksRel ? tracksDelta : 0) + (seekAt && p > seekRel ? seekDelta : 0);
    if (cues) {
      const copy = structuredClone(cues);
      for (const pos of findAll(copy, EBML_ID.CueClusterPosition)) pos.data = uintData(moved(readUint(pos.data!)), pos.data!.length);
      newCues = writeElements(copy);
    }
    const cuesRel = cuesAt ? cuesAt.start - segmentData : Infinity;
    const cuesDelta = cuesAt ? newCues.length - (cuesAt.end - cuesAt.start) : 0;
    if (!seek) break;
    const copy = structuredClone(seek);
    for (const pos of findAll(copy, EBML_ID.SeekPosition)) {
      const p = readUint(pos.data!);
      pos.data = uintData(moved(p) + (p > cuesRel ? cuesDelta : 0), pos.data!.length);
    }
    newSeek = writeElements(copy);
    const delta = newSeek.length - (seekAt!.end - seekAt!.start);
    if (delta === seekDelta) break;
    seekDelta = delta;
  }
  const parts: BlobPart[] = [file.slice(0, segmentAt)];
  const growth = tracksDelta + seekDelta + (cuesAt ? newCues.length - (cuesAt.end - cuesAt.start) : 0);
  const segmentSize = segment.size === null ? null : segment.size + growth;
  const idLength = segment.dataStart - segment.sizeWidth;
  parts.push(segmentHead.subarray(0, idLength), Uint8Array.from(segmentSize === null ? segmentHead.subarray(idLength, segment.dataStart) : sizeField(segmentSize, segment.sizeWidth)));
  let at = segmentData;
  const edits = ([[seekAt, newSeek], [tracksAt, newTracks], [cuesAt, newCues]] as const).filter((e) => e[0] !== undefined);
  for (const [element, bytes] of [...edits].sort((a, b) => a[0]!.start - b[0]!.start)) {
    if (!element) continue;
    parts.push(file.slice(at, element.start), bytes);
    at = element.end;
  }
  parts.push(file.slice(at));
  return new Blob(parts, { type: file.type });
}
