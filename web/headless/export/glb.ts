/**
 * glTF 2.0 containers: the binary `.glb` (header + JSON chunk + BIN chunk, glTF 2.0 spec
 * §4.4) and the `.gltf` JSON with its buffer embedded as a base64 data URI.
 */
import { bytesToBase64 } from './base64';

const GLB_MAGIC = 0x46546c67; // "glTF"
const GLB_VERSION = 2;
const CHUNK_JSON = 0x4e4f534a; // "JSON"
const CHUNK_BIN = 0x004e4942; // "BIN\0"
const HEADER_BYTES = 12;
const CHUNK_HEADER_BYTES = 8;

/** The extension whose animation channels target JSON pointers (the FOV, gltf.ts). */
export const ANIMATION_POINTER_EXTENSION = 'KHR_animation_pointer';

/** A glTF JSON object whose `buffers[0]` is the binary payload (its `uri` is set by the writers). */
export type GltfJson = Record<string, unknown> & { buffers: { byteLength: number; uri?: string }[] };

function padded(length: number): number {
  return Math.ceil(length / 4) * 4;
}

/** `.glb` bytes: JSON chunk padded with spaces, BIN chunk padded with zeros, both 4-byte aligned. */
export function packGlb(json: GltfJson, bin: Uint8Array): Uint8Array {
  const body = { ...json, buffers: [{ byteLength: bin.byteLength }] };
  const jsonBytes = new TextEncoder().encode(JSON.stringify(body));
  const jsonLength = padded(jsonBytes.byteLength);
  const binLength = padded(bin.byteLength);
  const total = HEADER_BYTES + CHUNK_HEADER_BYTES + jsonLength + CHUNK_HEADER_BYTES + binLength;
  const out = new Uint8Array(total);
  const view = new DataView(out.buffer);
  view.setUint32(0, GLB_MAGIC, true);
  view.setUint32(4, GLB_VERSION, true);
  view.setUint32(8, total, true);
  view.setUint32(12, jsonLength, true);
  view.setUint32(16, CHUNK_JSON, true);
  out.fill(0x20, 20, 20 + jsonLength);
  out.set(jsonBytes, 20);
  const binAt = 20 + jsonLength;
  view.setUint32(binAt, binLength, true);
  view.setUint32(binAt + 4, CHUNK_BIN, true);
  out.set(bin, binAt + CHUNK_HEADER_BYTES);
  return out;
}

/** `.gltf` text with the buffer inlined as `data:application/octet-stream;base64,…`. */
export function packEmbeddedGltf(json: GltfJson, bin: Uint8Array): string {
  const body = {
    ...json,
    buffers: [{ byteLength: bin.byteLength, uri: `data:application/octet-stream;base64,${bytesToBase64(bin)}` }],
  };
  return JSON.stringify(body, null, 1) + '\n';
}
