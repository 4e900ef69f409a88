/**
 * A COLMAP sparse model's cameras and image poses, read as COLMAP 4 writes them
 * (src/colmap/scene/reconstruction_io_text.cc and reconstruction_io_binary.cc):
 *
 * - `cameras.txt`: `CAMERA_ID MODEL WIDTH HEIGHT PARAMS…`; `cameras.bin`: u64 count, then per
 *   camera u32 id, i32 model id, u64 width, u64 height, the model's f64 parameters.
 * - `images.txt`: two lines per image, `IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME` then the
 *   2D points (possibly empty); `images.bin`: u64 count, then per image u32 id, f64 qw qx qy qz
 *   tx ty tz, u32 camera id, the NUL-terminated name, u64 point count and 24 bytes per point.
 * - `rigs.txt` / `rigs.bin` (COLMAP 4, optional): rigs of several cameras. The images file
 *   already holds each image's composed `cam_from_world`, so rigs only tell which cameras
 *   were mounted together; `frames.*` and `points3D.*` are not needed.
 *
 * Poses are world-to-camera (`x_cam = R(q)·x_world + t`, q = (w, x, y, z) unit) in COLMAP's
 * OpenCV camera: x right, y down, looking down +z. All numbers little-endian.
 */
import type { Vec3 } from '../model/document';
import { colmapModelById, colmapModelByName, type CameraModel } from './cameraIntrinsics';
import { ImportError } from './recording';

export interface ColmapCamera {
  id: number;
  model: CameraModel;
  width: number;
  height: number;
  params: number[];
}

export interface ColmapImage {
  id: number;
  /** cam_from_world rotation (w, x, y, z). */
  q: [number, number, number, number];
  /** cam_from_world translation. */
  t: Vec3;
  cameraId: number;
  name: string;
}

export interface ColmapModel {
  cameras: Map<number, ColmapCamera>;
  images: ColmapImage[];
  /** Camera ids of each rig with more than one camera (COLMAP 4 `rigs.*`); empty without. */
  rigs: number[][];
  encoding: 'text' | 'binary';
}

/** The bytes of one model file, by its base name (`images.bin`, `cameras.txt`, …). */
export type ColmapFiles = ReadonlyMap<string, Uint8Array>;

const decoder = new TextDecoder();

function dataLines(bytes: Uint8Array): string[] {
  return decoder.decode(bytes).split(/\r?\n/);
}

function numberAt(items: readonly string[], i: number, what: string): number {
  const v = Number(items[i]);
  if (items[i] === undefined || items[i] === '' || !Number.isFinite(v)) throw new ImportError(`${what}: "${items[i] ?? ''}" is not a number`);
  return v;
}

function camerasText(bytes: Uint8Array): ColmapCamera[] {
  const out: ColmapCamera[] = [];
  dataLines(bytes).forEach((raw, n) => {
    const line = raw.trim();
    if (line === '' || line.startsWith('#')) return;
    const what = `cameras.txt line ${n + 1}`;
    const items = line.split(/\s+/);
    const model = colmapModelByName(items[1] ?? '');
    if (!model) throw new ImportError(`${what}: unknown camera model "${items[1] ?? ''}"`);
    const params = items.slice(4).map((_, i) => numberAt(items, 4 + i, what));
    out.push({ id: numberAt(items, 0, what), model, width: numberAt(items, 2, what), height: numberAt(items, 3, what), params });
  });
  return out;
}

function imagesText(bytes: Uint8Array): ColmapImage[] {
  const lines = dataLines(bytes);
  const out: ColmapImage[] = [];
  for (let n = 0; n < lines.length; n++) {
    const line = lines[n]!.trim();
    if (line === '' || line.startsWith('#')) continue;
    const what = `images.txt line ${n + 1}`;
    const items = line.split(/\s+/);
    if (items.length < 10) throw new ImportError(`${what}: an image line needs IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME`);
    const v = (i: number) => numberAt(items, i, what);
    // The rest of the line is the name (COLMAP writes names without spaces; be lenient).
    out.push({ id: v(0), q: [v(1), v(2), v(3), v(4)], t: [v(5), v(6), v(7)], cameraId: v(8), name: items.slice(9).join(' ') });
    n++; // the image's 2D points line, which may be empty
  }
  return out;
}

function rigsText(bytes: Uint8Array): number[][] {
  const rigs: number[][] = [];
  dataLines(bytes).forEach((raw, n) => {
    const line = raw.trim();
    if (line === '' || line.startsWith('#')) return;
    const what = `rigs.txt line ${n + 1}`;
    const items = line.split(/\s+/);
    const sensors = numberAt(items, 1, what);
    const cameras: number[] = [];
    // REF_SENSOR_TYPE REF_SENSOR_ID, then per sensor TYPE ID HAS_POSE [7 numbers].
    if (sensors > 0 && items[2] === 'CAMERA') cameras.push(numberAt(items, 3, what));
    for (let i = 4, s = 1; s < sensors && i < items.length; s++) {
      if (items[i] === 'CAMERA') cameras.push(numberAt(items, i + 1, what));
      i += items[i + 2] === '1' ? 10 : 3;
    }
    if (cameras.length > 1) rigs.push(cameras);
  });
  return rigs;
}

/** Bounds-checked little-endian reads; a read past the end names the file and the record. */
class Reader {
  private at = 0;
  private readonly view: DataView;
  constructor(private readonly bytes: Uint8Array, private readonly file: string) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  }
  record = '';
  private need(n: number): number {
    if (this.at + n > this.bytes.length) {
      throw new ImportError(`${this.file} is truncated: ${this.record} ends past the file's ${this.bytes.length.toLocaleString('en-US')} bytes`);
    }
    const at = this.at;
    this.at += n;
    return at;
  }
  get remaining(): number {
    return this.bytes.length - this.at;
  }
  u8(): number {
    return this.view.getUint8(this.need(1));
  }
  u32(): number {
    return this.view.getUint32(this.need(4), true);
  }
  i32(): number {
    return this.view.getInt32(this.need(4), true);
  }
  u64(): number {
    const at = this.need(8);
    const v = this.view.getBigUint64(at, true);
    if (v > BigInt(Number.MAX_SAFE_INTEGER)) throw new ImportError(`${this.file}: ${this.record} holds the count ${v}, which no file of this size can hold`);
    return Number(v);
  }
  f64(): number {
    return this.view.getFloat64(this.need(8), true);
  }
  skip(n: number): void {
    this.need(n);
  }
  cString(): string {
    const end = this.bytes.indexOf(0, this.at);
    if (end < 0) this.need(this.remaining + 1);
    const s = decoder.decode(this.bytes.subarray(this.at, end));
    this.at = end + 1;
    return s;
  }
  /** A count of records at least `minBytes` each: refused when the rest of the file cannot hold them. */
  count(minBytes: number, what: string): number {
    this.record = `the ${what} count`;
    const n = this.u64();
    if (n * minBytes > this.remaining) throw new ImportError(`${this.file} is truncated or not a COLMAP file: it declares ${n.toLocaleString('en-US')} ${what}, more than its ${this.bytes.length.toLocaleString('en-US')} bytes hold`);
    return n;
  }
}

function camerasBinary(bytes: Uint8Array): ColmapCamera[] {
  const r = new Reader(bytes, 'cameras.bin');
  const n = r.count(24, 'cameras');
  return Array.from({ length: n }, (_, i) => {
    r.record = `camera ${i + 1} of ${n}`;
    const id = r.u32();
    const modelId = r.i32();
    const model = colmapModelById(modelId);
    if (!model) throw new ImportError(`cameras.bin: camera ${id} has the unknown model id ${modelId}`);
    const width = r.u64();
    const height = r.u64();
    return { id, model, width, height, params: Array.from({ length: model.params }, () => r.f64()) };
  });
}

function imagesBinary(bytes: Uint8Array): ColmapImage[] {
  const r = new Reader(bytes, 'images.bin');
  const n = r.count(73, 'images');
  return Array.from({ length: n }, (_, i) => {
    r.record = `image ${i + 1} of ${n}`;
    const id = r.u32();
    const q: ColmapImage['q'] = [r.f64(), r.f64(), r.f64(), r.f64()];
    const t: Vec3 = [r.f64(), r.f64(), r.f64()];
    const cameraId = r.u32();
    const name = r.cString();
    const points = r.u64();
    r.skip(points * 24);
    return { id, q, t, cameraId, name };
  });
}

function rigsBinary(bytes: Uint8Array): number[][] {
  const r = new Reader(bytes, 'rigs.bin');
  const n = r.count(12, 'rigs');
  const rigs: number[][] = [];
  const CAMERA = 0; // SensorType::CAMERA (INVALID = -1, CAMERA, IMU)
  for (let i = 0; i < n; i++) {
    r.record = `rig ${i + 1} of ${n}`;
    r.u32();
    const sensors = r.u32();
    const cameras: number[] = [];
    if (sensors > 0) {
      const type = r.i32();
      const id = r.u32();
      if (type === CAMERA) cameras.push(id);
    }
    for (let s = 1; s < sensors; s++) {
      const type = r.i32();
      const id = r.u32();
      if (type === CAMERA) cameras.push(id);
      // HAS_POSE (one byte), then the pose: 7 f64.
      if (r.u8()) r.skip(56);
    }
    if (cameras.length > 1) rigs.push(cameras);
  }
  return rigs;
}

/** COLMAP model file names the reader uses, and the ones it knows but leaves unread. */
export const COLMAP_MODEL_FILES = ['cameras.txt', 'cameras.bin', 'images.txt', 'images.bin', 'rigs.txt', 'rigs.bin'] as const;
export const COLMAP_OTHER_FILES = ['frames.txt', 'frames.bin', 'points3D.txt', 'points3D.bin', 'project.ini'] as const;

/** Reads a model from its files (base name → bytes). Throws ImportError naming what is missing or wrong. */
export function readColmapModel(files: ColmapFiles): ColmapModel {
  const imagesTxt = files.get('images.txt');
  const imagesBin = files.get('images.bin');
  if (!imagesTxt && !imagesBin) throw new ImportError('a COLMAP model needs its images.txt or images.bin (the image poses)');
  const camerasTxt = files.get('cameras.txt');
  const camerasBin = files.get('cameras.bin');
  if (!camerasTxt && !camerasBin) {
    throw new ImportError(`a COLMAP model needs its cameras${imagesBin ? '.bin' : '.txt'} beside ${imagesBin ? 'images.bin' : 'images.txt'} (the intrinsics): choose both files, or the model folder`);
  }
  const encoding = imagesBin ? 'binary' : 'text';
  const images = imagesBin ? imagesBinary(imagesBin) : imagesText(imagesTxt!);
  const cameraList = camerasBin && (encoding === 'binary' || !camerasTxt) ? camerasBinary(camerasBin) : camerasText(camerasTxt!);
  const rigsBin = files.get('rigs.bin');
  const rigsTxt = files.get('rigs.txt');
  const rigs = rigsBin && (encoding === 'binary' || !rigsTxt) ? rigsBinary(rigsBin) : rigsTxt ? rigsText(rigsTxt) : [];
  return { cameras: new Map(cameraList.map((c) => [c.id, c])), images, rigs, encoding };
}
