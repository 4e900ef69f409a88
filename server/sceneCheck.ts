/**
 * Is an upload a glTF 2.0 scene the editor can open on its own? Decided by content, never by
 * file name: a GLB (binary glTF, glTF 2.0 spec §4.4: 12-byte header with magic "glTF",
 * version 2 and the total length, then a JSON chunk) or a glTF JSON document whose
 * `asset.version` is 2.x. A published scene must be self-contained — the share server stores
 * one file — so buffers and images may only be embedded (GLB's binary chunk or `data:` URIs);
 * a reference to another file or a web address is refused with a message that names it.
 */

export type SceneFormat = 'glb' | 'gltf';

/** `not-gltf`: some other kind of file; `invalid`: glTF, but broken or not self-contained. */
export type SceneCheck = { ok: true; format: SceneFormat } | { ok: false; reason: 'not-gltf' | 'invalid'; message: string };

/** Reads `length` bytes at `offset` of the upload (fewer at its end). */
export type ReadAt = (offset: number, length: number) => Promise<Uint8Array>;

const GLB_MAGIC = 0x46546c67; // "glTF" little-endian
const GLB_VERSION = 2;
const GLB_HEADER_BYTES = 12;
const CHUNK_HEADER_BYTES = 8;
const CHUNK_JSON = 0x4e4f534a; // "JSON"
const UTF8_BOM = '\ufeff';

const fail = (message: string, reason: 'not-gltf' | 'invalid' = 'invalid'): SceneCheck => ({ ok: false, reason, message });

/** Checks an upload of `size` bytes. Never throws for bad content. */
export async function checkScene(read: ReadAt, size: number): Promise<SceneCheck> {
  if (size === 0) return fail('The scene file is empty.');
  const head = await read(0, GLB_HEADER_BYTES + CHUNK_HEADER_BYTES);
  const view = new DataView(head.buffer, head.byteOffset, head.byteLength);
  if (head.length >= 4 && view.getUint32(0, true) === GLB_MAGIC) return checkGlb(read, view, size);
  const first = new TextDecoder().decode(head).replace(UTF8_BOM, '').trimStart()[0];
  if (first === '{') return checkGltfJson(await read(0, size), 'gltf');
  return fail('The scene is neither a GLB (binary glTF) nor a glTF JSON file; only glTF 2.0 scenes can be published.', 'not-gltf');
}

async function checkGlb(read: ReadAt, view: DataView, size: number): Promise<SceneCheck> {
  if (view.byteLength < GLB_HEADER_BYTES + CHUNK_HEADER_BYTES) return fail(`The GLB file is truncated (${size} bytes, shorter than its header).`);
  const version = view.getUint32(4, true);
  if (version !== GLB_VERSION) return fail(`The GLB file has container version ${version}; only glTF 2.0 (version 2) is supported.`);
  const declared = view.getUint32(8, true);
  if (declared !== size) return fail(`The GLB header says the file is ${declared} bytes, but ${size} bytes were uploaded (truncated or padded file).`);
  const jsonLength = view.getUint32(12, true);
  if (view.getUint32(16, true) !== CHUNK_JSON) return fail('The GLB file does not start with a JSON chunk.');
  if (jsonLength === 0 || GLB_HEADER_BYTES + CHUNK_HEADER_BYTES + jsonLength > size) return fail('The GLB file’s JSON chunk runs past the end of the file.');
  return checkGltfJson(await read(GLB_HEADER_BYTES + CHUNK_HEADER_BYTES, jsonLength), 'glb');
}

function checkGltfJson(bytes: Uint8Array, format: SceneFormat): SceneCheck {
  const where = format === 'glb' ? 'The GLB file’s JSON chunk' : 'The glTF file';
  let json: unknown;
  try {
    json = JSON.parse(new TextDecoder('utf-8', { fatal: true }).decode(bytes).replace(UTF8_BOM, ''));
  } catch (error) {
    return fail(`${where} is not valid UTF-8 JSON (${error instanceof Error ? error.message : String(error)}).`);
  }
  if (!isObject(json)) return fail(`${where} is not a JSON object.`);
  const asset = json.asset;
  const version = isObject(asset) ? asset.version : undefined;
  if (typeof version !== 'string') return fail(`${where} has no asset.version; it is not a glTF 2.0 document.`);
  if (!/^2\.\d+$/.test(version)) return fail(`${where} has asset.version "${version.slice(0, 20)}"; only glTF 2.x can be published.`);
  const external = firstExternalUri(json);
  if (external) {
    return fail(`The scene refers to the external file "${external.uri.slice(0, 120)}" (${external.path}); a published scene must be self-contained. Export it as a .glb (binary glTF) or with embedded resources.`);
  }
  return { ok: true, format };
}

/** The first buffer or image URI that is not an embedded `data:` URI. */
function firstExternalUri(json: Record<string, unknown>): { uri: string; path: string } | undefined {
  for (const key of ['buffers', 'images'] as const) {
    const list = json[key];
    if (!Array.isArray(list)) continue;
    for (let i = 0; i < list.length; i++) {
      const entry: unknown = list[i];
      const uri = isObject(entry) ? entry.uri : undefined;
      if (uri === undefined) continue;
      if (typeof uri !== 'string' || !/^data:/i.test(uri)) return { uri: String(uri), path: `${key}[${i}].uri` };
    }
  }
  return undefined;
}

function isObject(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}
