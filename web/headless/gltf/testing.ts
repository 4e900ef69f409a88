/** Test fixtures for web/headless/gltf: small glTF JSON documents and image headers built in code. */
import { bytesSource } from './byteSource';
import type { GltfContainer } from './container';
import type { ResolvedFile, SceneFiles } from './preflight';

/** A one-triangle glTF JSON whose buffer is `buffers[0]` (36 bytes of positions), with `extra` merged in. */
export function triangleJson(extra: Record<string, unknown> = {}): Record<string, unknown> {
  return {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3' }],
    bufferViews: [{ buffer: 0, byteLength: 36 }],
    buffers: [{ byteLength: 36 }],
    ...extra,
  };
}

/** As a GLB container with a 36-byte BIN chunk. */
export function glbContainer(json: Record<string, unknown>, binBytes = 36): GltfContainer {
  return { format: 'glb', json, bin: new Uint8Array(binBytes) };
}

export function gltfContainer(json: Record<string, unknown>): GltfContainer {
  return { format: 'gltf', json, bin: null };
}

/** Chosen files by exact URI, each of the given bytes. */
export function chosen(files: Record<string, Uint8Array> = {}): SceneFiles<ResolvedFile> {
  return { resolve: (uri) => (files[uri] ? { name: uri, source: bytesSource(files[uri]!) } : undefined) };
}

/** The first 24 bytes of a PNG of the given size (signature and IHDR). */
export function pngHeader(width: number, height: number): Uint8Array {
  const bytes = new Uint8Array(33);
  bytes.set([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 0x49, 0x48, 0x44, 0x52]);
  const view = new DataView(bytes.buffer);
  view.setUint32(16, width);
  view.setUint32(20, height);
  bytes.set([8, 6, 0, 0, 0], 24);
  return bytes;
}
