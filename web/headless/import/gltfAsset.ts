/**
 * Reading a glTF 2.0 asset far enough for its cameras and animations: the container (read
 * by web/headless/gltf; `.gltf` buffers from `data:` URIs, glTF 2.0 spec §3.6) and accessors (every component type, normalized integers, byte strides, sparse substitution;
 * §3.6.2, §3.6.2.3). Meshes, images and compressed extensions are never decoded, so a file
 * that needs Draco or KTX2 to be drawn still yields its camera path.
 */
import { base64ToBytes } from '../export/base64';
import { readGltfContainer } from '../gltf/container';
import { errorMessage } from '../model/errors';
import { ImportError } from './recording';

export interface GltfNode {
  name?: string;
  camera?: number;
  children?: number[];
  matrix?: number[];
  translation?: number[];
  rotation?: number[];
  scale?: number[];
  extras?: Record<string, unknown>;
}

export interface GltfCamera {
  name?: string;
  type: string;
  perspective?: { yfov: number; aspectRatio?: number; znear?: number; zfar?: number };
}

export interface GltfChannelTarget {
  node?: number;
  path: string;
  extensions?: { KHR_animation_pointer?: { pointer?: string } };
}

export interface GltfAnimation {
  name?: string;
  channels: { sampler: number; target: GltfChannelTarget }[];
  samplers: { input: number; output: number; interpolation?: string }[];
}

interface GltfAccessor {
  bufferView?: number;
  byteOffset?: number;
  componentType: number;
  normalized?: boolean;
  count: number;
  type: string;
  sparse?: {
    count: number;
    indices: { bufferView: number; byteOffset?: number; componentType: number };
    values: { bufferView: number; byteOffset?: number };
  };
}

interface GltfBufferView {
  buffer: number;
  byteOffset?: number;
  byteLength: number;
  byteStride?: number;
}

export interface GltfJson {
  asset?: { version?: string };
  scene?: number;
  scenes?: { nodes?: number[] }[];
  nodes?: GltfNode[];
  cameras?: GltfCamera[];
  animations?: GltfAnimation[];
  accessors?: GltfAccessor[];
  bufferViews?: GltfBufferView[];
  buffers?: { byteLength: number; uri?: string }[];
  extensionsRequired?: string[];
}

export interface GltfAsset {
  json: GltfJson;
  /** Buffer bytes by index; null for a buffer the file only refers to (an external .bin). */
  buffers: (Uint8Array | null)[];
}

const COMPONENT: Record<number, { bytes: number; read: (v: DataView, o: number) => number; normalize: (x: number) => number }> = {
  5120: { bytes: 1, read: (v, o) => v.getInt8(o), normalize: (x) => Math.max(x / 127, -1) },
  5121: { bytes: 1, read: (v, o) => v.getUint8(o), normalize: (x) => x / 255 },
  5122: { bytes: 2, read: (v, o) => v.getInt16(o, true), normalize: (x) => Math.max(x / 32767, -1) },
  5123: { bytes: 2, read: (v, o) => v.getUint16(o, true), normalize: (x) => x / 65535 },
  5125: { bytes: 4, read: (v, o) => v.getUint32(o, true), normalize: (x) => x / 4294967295 },
  5126: { bytes: 4, read: (v, o) => v.getFloat32(o, true), normalize: (x) => x },
};

const TYPE_SIZE: Record<string, number> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };

/** The JSON must be glTF 2.0. */
function checkVersion(json: GltfJson): GltfJson {
  const version = json.asset?.version;
  if (typeof version !== 'string' || !version.startsWith('2.')) {
    throw new ImportError(`this is not a glTF 2.0 file (asset.version is ${JSON.stringify(version ?? null)})`);
  }
  return json;
}

function dataUri(uri: string | undefined): Uint8Array | null {
  if (uri === undefined || !uri.startsWith('data:')) return null;
  const comma = uri.indexOf(',');
  if (comma < 0 || !uri.slice(0, comma).endsWith(';base64')) throw new ImportError('a buffer data URI is not base64');
  const bytes = base64ToBytes(uri.slice(comma + 1));
  if (!bytes) throw new ImportError('a buffer data URI is not valid base64');
  return bytes;
}

/** Reads a `.glb` or `.gltf` file's bytes (the container by web/headless/gltf). Throws ImportError. */
export function readGltfAsset(bytes: Uint8Array): GltfAsset {
  let container;
  try {
    container = readGltfContainer(bytes);
  } catch (e) {
    throw new ImportError(errorMessage(e).replace(/\.$/, ''));
  }
  const json = checkVersion(container.json as GltfJson);
  const buffers = (json.buffers ?? []).map((b, i) => (i === 0 && b.uri === undefined && container.bin ? container.bin : dataUri(b.uri)));
  return { json, buffers };
}

function bufferViewBytes(asset: GltfAsset, index: number): { bytes: Uint8Array; stride?: number } {
  const view = asset.json.bufferViews?.[index];
  if (!view) throw new ImportError(`bufferView ${index} does not exist`);
  const buffer = asset.buffers[view.buffer];
  if (!buffer) {
    const uri = asset.json.buffers?.[view.buffer]?.uri;
    throw new ImportError(`buffer ${view.buffer}${uri ? ` ("${uri}")` : ''} is a separate file; import the .glb, or a .gltf with embedded buffers`);
  }
  const start = view.byteOffset ?? 0;
  if (start + view.byteLength > buffer.byteLength) throw new ImportError(`bufferView ${index} runs past the end of its buffer`);
  return { bytes: buffer.subarray(start, start + view.byteLength), stride: view.byteStride };
}

function readElements(
  bytes: Uint8Array, offset: number, stride: number | undefined, count: number, size: number, componentType: number, normalized: boolean,
): Float64Array {
  const component = COMPONENT[componentType];
  if (!component) throw new ImportError(`unknown accessor component type ${componentType}`);
  const elementBytes = size * component.bytes;
  const step = stride ?? elementBytes;
  if (count > 0 && offset + step * (count - 1) + elementBytes > bytes.byteLength) throw new ImportError('an accessor runs past the end of its bufferView');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const out = new Float64Array(count * size);
  for (let i = 0; i < count; i++) {
    for (let c = 0; c < size; c++) {
      const raw = component.read(view, offset + i * step + c * component.bytes);
      out[i * size + c] = normalized ? component.normalize(raw) : raw;
    }
  }
  return out;
}

/** Accessor `index` as f64 values, `size` per element (VEC3 → 3). Throws ImportError. */
export function readAccessor(asset: GltfAsset, index: number): { values: Float64Array; size: number; count: number } {
  const accessor = asset.json.accessors?.[index];
  if (!accessor) throw new ImportError(`accessor ${index} does not exist`);
  const size = TYPE_SIZE[accessor.type];
  if (!size) throw new ImportError(`accessor ${index} has unknown type "${accessor.type}"`);
  const normalized = accessor.normalized === true;
  let values: Float64Array = new Float64Array(accessor.count * size);
  if (accessor.bufferView !== undefined) {
    const { bytes, stride } = bufferViewBytes(asset, accessor.bufferView);
    values = readElements(bytes, accessor.byteOffset ?? 0, stride, accessor.count, size, accessor.componentType, normalized);
  }
  const sparse = accessor.sparse;
  if (sparse) {
    const idx = bufferViewBytes(asset, sparse.indices.bufferView);
    const indices = readElements(idx.bytes, sparse.indices.byteOffset ?? 0, undefined, sparse.count, 1, sparse.indices.componentType, false);
    const val = bufferViewBytes(asset, sparse.values.bufferView);
    const substitutes = readElements(val.bytes, sparse.values.byteOffset ?? 0, undefined, sparse.count, size, accessor.componentType, normalized);
    indices.forEach((target, k) => {
      if (target >= accessor.count) throw new ImportError(`accessor ${index}: sparse index ${target} is out of range`);
      values.set(substitutes.subarray(k * size, (k + 1) * size), target * size);
    });
  }
  if (values.some((v) => !Number.isFinite(v))) throw new ImportError(`accessor ${index} holds a value that is not a finite number`);
  return { values, size, count: accessor.count };
}
