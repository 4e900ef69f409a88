/**
 * Is an upload a glTF 2.0 scene the editor can open on its own? Decided by content, never by
 * file name: a GLB (binary glTF, glTF 2.0 spec §4.4: 12-byte header with magic "glTF",
 * version 2 and the total length, then a JSON chunk) or a glTF JSON document whose
 * `asset.version` is 2.x. A published scene must be self-contained — the share server stores
 * one file — so buffers and images may only be embedded (GLB's binary chunk or `data:` URIs);
 * a reference to another file or a web address is refused with a message that names it.
 */

import { JsonScanner, type JsonPath } from './jsonScan';

import { checkSplatScene, type SplatSceneFormat } from './splatCheck';

/** glTF (this file) or a splat/point-cloud format (splatCheck.ts). */
export type SceneFormat = 'glb' | 'gltf' | SplatSceneFormat;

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
/** A GLB's 12-byte header and its first chunk's 8-byte header. */
const HEAD_BYTES = GLB_HEADER_BYTES + CHUNK_HEADER_BYTES;

const fail = (message: string, reason: 'not-gltf' | 'invalid' = 'invalid'): SceneCheck => ({ ok: false, reason, message });

/** How much checkScene reads at a time: the check never holds more of an upload than this. */
export const READ_WINDOW = 1024 * 1024;

/** Checks an upload of `size` bytes, read in windows of at most READ_WINDOW bytes. Never throws for bad content. */
export async function checkScene(read: ReadAt, size: number): Promise<SceneCheck> {
  const inspector = new SceneInspector();
  for (let offset = 0; offset < size && inspector.needsMore(); ) {
    const bytes = await read(offset, Math.min(READ_WINDOW, size - offset));
    if (bytes.length === 0) break;
    inspector.push(bytes);
    offset += bytes.length;
  }
  const verdict = inspector.finish(size);
  if (verdict.ok || verdict.reason !== 'not-gltf') return verdict;
  // Not glTF: a Gaussian-splat or point-cloud file? (splatCheck.ts reads only its start and end.)
  return (await checkSplatScene(read, size)) ?? verdict;
}

/**
 * The check fed as the bytes arrive (the share server inspects an upload while it streams to
 * storage). Memory stays constant whatever the size: the GLB header is parsed from its first
 * 20 bytes and the JSON (a .gltf, or a GLB's JSON chunk) goes through a streaming checker
 * (jsonScan.ts) that keeps only `asset.version` and the start of each buffer/image URI.
 */
export class SceneInspector {
  private seen = 0;
  private head = new Uint8Array(0);
  private kind: 'unknown' | 'glb' | 'json' = 'unknown';
  private failure: SceneCheck | null = null;
  private glb: { declared: number; jsonEnd: number } | null = null;
  private readonly decoder = new TextDecoder('utf-8', { fatal: true });
  private readonly scanner = new JsonScanner(
    (path, value) => this.onValue(path, value.text, value.kind === 'string'),
    (path, kind) => this.onValue(path, kind === 'object' ? '[object Object]' : '', false, kind),
  );
  private started = false;
  private rootIsObject = false;
  private version: { text: string; isString: boolean } | undefined;
  private readonly external: Record<'buffers' | 'images', { uri: string; path: string } | undefined> = { buffers: undefined, images: undefined };

  /** False once the bytes still to come cannot change the verdict (a failure, or a GLB's binary chunk). */
  needsMore(): boolean {
    if (this.failure) return false;
    return this.kind !== 'glb' || this.seen < this.glb!.jsonEnd;
  }

  push(chunk: Uint8Array): void {
    const offset = this.seen;
    this.seen += chunk.length;
    if (this.failure) return;
    if (this.kind === 'unknown') {
      const head = new Uint8Array(this.head.length + Math.min(chunk.length, HEAD_BYTES - this.head.length));
      head.set(this.head);
      head.set(chunk.subarray(0, head.length - this.head.length), this.head.length);
      this.head = head;
      if (head.length < HEAD_BYTES) return;
      this.decide(head);
      if (this.failure) return;
      // Bytes of this chunk past the header go on to the JSON below.
      const consumed = HEAD_BYTES - offset;
      this.feed(chunk.subarray(Math.max(0, consumed)), HEAD_BYTES);
      return;
    }
    this.feed(chunk, offset);
  }

  finish(size: number): SceneCheck {
    if (size === 0) return fail('The scene file is empty.');
    if (this.failure) return this.failure;
    if (this.kind === 'unknown') {
      const view = new DataView(this.head.buffer, this.head.byteOffset, this.head.byteLength);
      if (this.head.length >= 4 && view.getUint32(0, true) === GLB_MAGIC) return fail(`The GLB file is truncated (${size} bytes, shorter than its header).`);
      this.kind = 'json';
      this.feedJson(this.head);
      if (this.failure) return this.failure;
    }
    if (this.glb) {
      if (this.glb.declared !== size) return fail(`The GLB header says the file is ${this.glb.declared} bytes, but ${size} bytes were uploaded (truncated or padded file).`);
    }
    const where = this.where();
    try {
      const rest = this.decoder.decode();
      if (rest) this.scanJson(rest);
      if (this.failure) return this.failure;
      if (!this.started && this.kind === 'json') return notGltf();
      this.scanner.end();
    } catch (error) {
      return fail(`${where} is not valid UTF-8 JSON (${error instanceof Error ? error.message : String(error)}).`);
    }
    if (!this.rootIsObject) return fail(`${where} is not a JSON object.`);
    const version = this.version;
    if (!version?.isString) return fail(`${where} has no asset.version; it is not a glTF 2.0 document.`);
    if (!/^2\.\d+$/.test(version.text)) return fail(`${where} has asset.version "${version.text.slice(0, 20)}"; only glTF 2.x can be published.`);
    const external = this.external.buffers ?? this.external.images;
    if (external) {
      return fail(`The scene refers to the external file "${external.uri.slice(0, 120)}" (${external.path}); a published scene must be self-contained. Export it as a .glb (binary glTF) or with embedded resources.`);
    }
    return { ok: true, format: this.kind === 'glb' ? 'glb' : 'gltf' };
  }

  private where(): string {
    return this.kind === 'glb' ? 'The GLB file’s JSON chunk' : 'The glTF file';
  }

  /** Reads the first HEAD_BYTES: a GLB header and its first chunk's header, or the start of a JSON text. */
  private decide(head: Uint8Array): void {
    const view = new DataView(head.buffer, head.byteOffset, head.byteLength);
    if (view.getUint32(0, true) !== GLB_MAGIC) {
      this.kind = 'json';
      this.feedJson(head);
      return;
    }
    this.kind = 'glb';
    const version = view.getUint32(4, true);
    if (version !== GLB_VERSION) return void (this.failure = fail(`The GLB file has container version ${version}; only glTF 2.0 (version 2) is supported.`));
    const declared = view.getUint32(8, true);
    const jsonLength = view.getUint32(12, true);
    this.glb = { declared, jsonEnd: HEAD_BYTES + jsonLength };
    if (view.getUint32(16, true) !== CHUNK_JSON) return void (this.failure = fail('The GLB file does not start with a JSON chunk.'));
    if (jsonLength === 0 || HEAD_BYTES + jsonLength > declared) return void (this.failure = fail('The GLB file’s JSON chunk runs past the end of the file.'));
  }

  /** Passes bytes at `offset` of the upload on to the JSON check (for a GLB, only its JSON chunk). */
  private feed(bytes: Uint8Array, offset: number): void {
    if (this.kind === 'json') return this.feedJson(bytes);
    const end = this.glb!.jsonEnd;
    if (offset >= end) return;
    this.feedJson(bytes.subarray(0, end - offset));
  }

  private feedJson(bytes: Uint8Array): void {
    if (bytes.length === 0 || this.failure) return;
    let text: string;
    try {
      text = this.decoder.decode(bytes, { stream: true });
    } catch (error) {
      this.failure = !this.started && this.kind === 'json' ? notGltf() : fail(`${this.where()} is not valid UTF-8 JSON (${error instanceof Error ? error.message : String(error)}).`);
      return;
    }
    this.scanJson(text);
  }

  private scanJson(text: string): void {
    if (!this.started) {
      const first = text.replace(UTF8_BOM, '').trimStart()[0];
      if (first === undefined) return;
      this.started = true;
      // A .gltf is recognised by its opening brace; anything else is some other kind of file.
      if (first !== '{' && this.kind === 'json') return void (this.failure = notGltf());
    }
    try {
      this.scanner.push(text);
    } catch (error) {
      this.failure = fail(`${this.where()} is not valid UTF-8 JSON (${error instanceof Error ? error.message : String(error)}).`);
    }
  }

  private onValue(path: JsonPath, text: string, isString: boolean, container?: 'object' | 'array'): void {
    if (path.length === 0) {
      this.rootIsObject = container === 'object';
      return;
    }
    if (path.length === 2 && path[0] === 'asset' && path[1] === 'version') this.version = { text, isString };
    const list = path[0];
    if (path.length === 3 && (list === 'buffers' || list === 'images') && typeof path[1] === 'number' && path[2] === 'uri') {
      if (this.external[list] === undefined && !(isString && /^data:/i.test(text))) this.external[list] = { uri: text, path: `${list}[${path[1]}].uri` };
    }
  }
}

function notGltf(): SceneCheck {
  return fail('The scene is neither a GLB (binary glTF) nor a glTF JSON file, nor a splat or point-cloud file (.ply, .spz, .splat, .ksplat, .sog, .pcd); only those can be published.', 'not-gltf');
}

