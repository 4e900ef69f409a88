/**
 * Reading a glTF 2.0 file's container: the binary `.glb` (12-byte header, a JSON chunk, an
 * optional BIN chunk; glTF 2.0 spec §4.4) or a `.gltf` JSON document. Only the JSON is parsed;
 * the BIN chunk is a view into the file's bytes, not a copy. Never throws anything but an
 * Error whose message a user can read.
 */

const GLB_MAGIC = 0x46546c67; // "glTF"
const CHUNK_JSON = 0x4e4f534a; // "JSON"
const CHUNK_BIN = 0x004e4942; // "BIN\0"
const HEADER_BYTES = 12;
const CHUNK_HEADER_BYTES = 8;

export type GltfJson = Record<string, unknown>;

export interface GltfContainer {
  format: 'glb' | 'gltf';
  json: GltfJson;
  /** The GLB's BIN chunk (the data of a `buffers[0]` without `uri`), or null. */
  bin: Uint8Array | null;
}

/** True when the bytes start like a GLB. */
export function isGlb(bytes: Uint8Array): boolean {
  return bytes.byteLength >= 4 && new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === GLB_MAGIC;
}

/** Splits a .glb/.gltf file into its JSON and binary chunk. */
export function readGltfContainer(bytes: Uint8Array): GltfContainer {
  if (isGlb(bytes)) return readGlb(bytes);
  const text = new TextDecoder().decode(bytes.subarray(0, 1024)).replace(/^\ufeff/, '').trimStart();
  if (!text.startsWith('{')) throw new Error('It is neither a binary glTF (.glb) nor glTF JSON.');
  return { format: 'gltf', json: parseJson(bytes, 'Its JSON'), bin: null };
}

function readGlb(bytes: Uint8Array): GltfContainer {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.byteLength < HEADER_BYTES + CHUNK_HEADER_BYTES) throw new Error(`The GLB is truncated: ${bytes.byteLength} bytes, shorter than its header.`);
  const version = view.getUint32(4, true);
  if (version !== 2) throw new Error(`It is a GLB of version ${version}; only glTF 2.0 is supported.`);
  const length = view.getUint32(8, true);
  if (length > bytes.byteLength) throw new Error(`The GLB is truncated: its header says ${length} bytes, the file has ${bytes.byteLength}.`);
  let json: GltfJson | null = null;
  let bin: Uint8Array | null = null;
  let offset = HEADER_BYTES;
  while (offset + CHUNK_HEADER_BYTES <= length) {
    const chunkLength = view.getUint32(offset, true);
    const chunkType = view.getUint32(offset + 4, true);
    const start = offset + CHUNK_HEADER_BYTES;
    if (start + chunkLength > length) throw new Error('The GLB is truncated: a chunk runs past the end of the file.');
    const data = bytes.subarray(start, start + chunkLength);
    if (json === null) {
      if (chunkType !== CHUNK_JSON) throw new Error('The GLB does not start with a JSON chunk.');
      json = parseJson(data, 'Its JSON chunk');
    } else if (chunkType === CHUNK_BIN && bin === null) {
      bin = data;
    }
    offset = start + chunkLength;
  }
  if (json === null) throw new Error('The GLB has no JSON chunk.');
  return { format: 'glb', json, bin };
}

function parseJson(bytes: Uint8Array, what: string): GltfJson {
  let value: unknown;
  try {
    value = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes).replace(/^\ufeff/, ''));
  } catch (error) {
    throw new Error(`${what} is not valid glTF JSON (${error instanceof Error ? error.message : String(error)}).`);
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) throw new Error(`${what} is not a JSON object.`);
  return value as GltfJson;
}
