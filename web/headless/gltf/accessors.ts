/**
 * Buffer views and accessors (glTF 2.0 §3.6): every range inside what it points into, and what
 * GLTFLoader will allocate for each — its copy of every buffer view (`ArrayBuffer.slice`),
 * meshopt output (`count × byteStride`, EXT_meshopt_compression), a zero-filled array for an
 * accessor without a buffer view, a copy for a sparse accessor, and the Draco decoder's output
 * as the file declares it (the accessor counts of a KHR_draco_mesh_compression primitive).
 */
import { count, type DecodeBudget } from './budget';
import { entries, extension, fail, index, int, isRecord, optionalIndex, type Json } from './shape';

const COMPONENT_BYTES: Readonly<Record<number, number>> = { 5120: 1, 5121: 1, 5122: 2, 5123: 2, 5125: 4, 5126: 4 };
const COMPONENTS: Readonly<Record<string, number>> = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
const INDEX_COMPONENT_TYPES = [5121, 5123, 5125];
const MESHOPT_EXTENSIONS = ['EXT_meshopt_compression', 'KHR_meshopt_compression'];
/** glTF 2.0 §3.6.2.4: a vertex attribute's byteStride is 4 … 252 and a multiple of 4. */
const MAX_BYTE_STRIDE = 252;
/** EXT_meshopt_compression: byteStride of an ATTRIBUTES stream is at most 256. */
const MAX_MESHOPT_STRIDE = 256;

export interface BufferInfo {
  byteLength: number;
  /** A meshopt fallback buffer: no data, only its decoded views exist. */
  fallback: boolean;
}

export interface AccessorInfo {
  count: number;
  elementBytes: number;
  normalized: boolean;
  components: number;
}

/** The meshopt extension object of a buffer view, if any. */
export function meshoptOf(obj: Json): Json | undefined {
  for (const name of MESHOPT_EXTENSIONS) {
    const ext = extension(obj, name);
    if (ext) return ext;
  }
  return undefined;
}

/** Checks every buffer view; returns their byte lengths. */
export function checkBufferViews(json: Json, buffers: readonly BufferInfo[], budget: DecodeBudget): number[] {
  return entries(json, 'bufferViews').map((view, i) => {
    const path = `bufferViews[${i}]`;
    const buffer = index(view, 'buffer', path, buffers.length, 'buffers');
    const byteOffset = int(view, 'byteOffset', path, 0, 0);
    const byteLength = int(view, 'byteLength', path, 1);
    if (view.byteStride !== undefined) {
      const stride = int(view, 'byteStride', path, 4);
      if (stride > MAX_BYTE_STRIDE || stride % 4 !== 0) fail(`${path}.byteStride is ${stride}; it must be a multiple of 4 from 4 to ${MAX_BYTE_STRIDE}.`);
    }
    const meshopt = meshoptOf(view);
    if (!buffers[buffer]!.fallback && byteOffset + byteLength > buffers[buffer]!.byteLength) {
      fail(`${path} (bytes ${byteOffset}–${byteOffset + byteLength}) runs past the end of buffers[${buffer}] (${buffers[buffer]!.byteLength} bytes).`);
    }
    if (meshopt) {
      const mpath = `${path}.extensions.EXT_meshopt_compression`;
      const source = index(meshopt, 'buffer', mpath, buffers.length, 'buffers');
      const offset = int(meshopt, 'byteOffset', mpath, 0, 0);
      const length = int(meshopt, 'byteLength', mpath, 1);
      const stride = int(meshopt, 'byteStride', mpath, 1);
      const n = int(meshopt, 'count', mpath, 1);
      if (stride > MAX_MESHOPT_STRIDE) fail(`${mpath}.byteStride is ${stride}; meshopt allows at most ${MAX_MESHOPT_STRIDE}.`);
      if (buffers[source]!.fallback || offset + length > buffers[source]!.byteLength) fail(`${mpath} (bytes ${offset}–${offset + length}) is not inside buffers[${source}].`);
      budget.add(n * stride, `${path} (meshopt: ${count(n)} × ${stride} bytes)`);
    } else {
      if (buffers[buffer]!.fallback) fail(`${path} refers to buffers[${buffer}], a meshopt fallback buffer without data.`);
      budget.add(byteLength, path);
    }
    return byteLength;
  });
}

/** Checks every accessor against its buffer view; `decodedByDraco` are the accessors a Draco primitive fills. */
export function checkAccessors(json: Json, views: readonly number[], decodedByDraco: ReadonlySet<number>, budget: DecodeBudget): AccessorInfo[] {
  const viewDefs = entries(json, 'bufferViews');
  return entries(json, 'accessors').map((accessor, i) => {
    const path = `accessors[${i}]`;
    const componentBytes = COMPONENT_BYTES[accessor.componentType as number];
    if (componentBytes === undefined) fail(`${path}.componentType ${String(accessor.componentType).slice(0, 20)} is not a glTF component type.`);
    const components = COMPONENTS[accessor.type as string];
    if (components === undefined) fail(`${path}.type "${String(accessor.type).slice(0, 20)}" is not a glTF accessor type.`);
    const n = int(accessor, 'count', path, 1);
    const elementBytes = componentBytes * components;
    const what = `${path} (${count(n)} × ${elementBytes} bytes)`;
    const view = optionalIndex(accessor, 'bufferView', path, views.length, 'bufferViews');
    if (view !== undefined) {
      const byteOffset = int(accessor, 'byteOffset', path, 0, 0);
      const stride = typeof viewDefs[view]!.byteStride === 'number' ? (viewDefs[view]!.byteStride as number) : elementBytes;
      const end = byteOffset + (n - 1) * stride + elementBytes;
      if (end > views[view]!) fail(`${what} needs ${count(end)} bytes of bufferViews[${view}], which has ${count(views[view]!)}.`);
    }
    if (decodedByDraco.has(i)) budget.add(n * elementBytes, `${what}, decoded by Draco`);
    else if (accessor.sparse !== undefined) {
      checkSparse(accessor.sparse, `${path}.sparse`, n, elementBytes, views);
      budget.add(n * elementBytes, `${what}, sparse`);
    } else if (view === undefined) budget.add(n * elementBytes, `${what} without a buffer view`);
    return { count: n, elementBytes, components, normalized: accessor.normalized === true };
  });
}

function checkSparse(sparse: unknown, path: string, accessorCount: number, elementBytes: number, views: readonly number[]): void {
  if (!isRecord(sparse)) fail(`${path} must be an object.`);
  const n = int(sparse, 'count', path, 1);
  if (n > accessorCount) fail(`${path}.count ${count(n)} is larger than the accessor's count ${count(accessorCount)}.`);
  const part = (key: 'indices' | 'values', bytes: (o: Json) => number) => {
    const obj = sparse[key];
    if (!isRecord(obj)) fail(`${path}.${key} must be an object.`);
    const view = index(obj, 'bufferView', `${path}.${key}`, views.length, 'bufferViews');
    const end = int(obj, 'byteOffset', `${path}.${key}`, 0, 0) + n * bytes(obj);
    if (end > views[view]!) fail(`${path}.${key} needs ${count(end)} bytes of bufferViews[${view}], which has ${count(views[view]!)}.`);
  };
  part('indices', (o) => {
    if (!INDEX_COMPONENT_TYPES.includes(o.componentType as number)) fail(`${path}.indices.componentType must be 5121, 5123 or 5125.`);
    return COMPONENT_BYTES[o.componentType as number]!;
  });
  part('values', () => elementBytes);
}
