import { describe, expect, it } from 'vitest';
import { bytesToBase64 } from '../export/base64';
import { preflightGltf } from './preflight';
import { chosen, glbContainer, gltfContainer, pngHeader, triangleJson } from './testing';
import { MAX_BUFFERS, MAX_SCENE_OBJECTS } from './limits';

describe('preflightGltf: what opens', () => {
  it('passes a GLB triangle and plans no decoder', async () => {
    const plan = await preflightGltf(glbContainer(triangleJson()), 200, chosen());
    expect(plan.decoders.size).toBe(0);
    // The file (200) and GLTFLoader's copy of the buffer view (36).
    expect(plan.decodedBytes).toBe(236);
  });

  it('plans the decoders of the extensions a file uses', async () => {
    const json = triangleJson({ extensionsUsed: ['KHR_draco_mesh_compression', 'EXT_meshopt_compression', 'KHR_texture_basisu', 'KHR_mesh_quantization'] });
    const plan = await preflightGltf(glbContainer(json), 200, chosen());
    expect([...plan.decoders].sort()).toEqual(['draco', 'ktx2', 'meshopt']);
  });

  it('maps relative URIs to the chosen files and counts their bytes', async () => {
    const json = triangleJson({ buffers: [{ byteLength: 36, uri: 'tri%20angle.bin' }], images: [{ uri: 'tex.png' }] });
    const files = chosen({ 'tri%20angle.bin': new Uint8Array(36), 'tex.png': pngHeader(64, 32) });
    const plan = await preflightGltf(gltfContainer(json), 300, files);
    expect([...plan.files.keys()]).toEqual(['tri%20angle.bin', 'tex.png']);
    // file 300 + bin 36 + png 33 + view 36 + texture 64·32·4·4/3.
    expect(plan.decodedBytes).toBe(300 + 36 + 33 + 36 + Math.ceil((64 * 32 * 16) / 3));
  });

  it('reads an embedded data: buffer without fetching anything', async () => {
    const data = `data:application/octet-stream;base64,${bytesToBase64(new Uint8Array(36))}`;
    const plan = await preflightGltf(gltfContainer(triangleJson({ buffers: [{ byteLength: 36, uri: data }] })), 100, chosen());
    expect(plan.files.size).toBe(0);
  });
});

describe('preflightGltf: never the network', () => {
  it.each([
    ['https://hostile.invalid/buffer.bin'],
    ['http://127.0.0.1:9/x.bin'],
    ['//hostile.invalid/x.bin'],
    ['/api/scenes/secret'],
    ['blob:http://127.0.0.1/uuid'],
    ['file:///etc/passwd'],
  ])('refuses the buffer URI %s by name', async (uri) => {
    const json = triangleJson({ buffers: [{ byteLength: 36, uri }] });
    await expect(preflightGltf(gltfContainer(json), 100, chosen())).rejects.toThrow(`refers to "${uri}" (buffers[0]), outside the files you chose`);
  });

  it('refuses a remote image URI by name', async () => {
    const json = triangleJson({ images: [{ uri: 'https://hostile.invalid/texture.png' }] });
    await expect(preflightGltf(glbContainer(json), 100, chosen())).rejects.toThrow('"https://hostile.invalid/texture.png" (images[0])');
  });

  it('names every missing file', async () => {
    const json = triangleJson({ buffers: [{ byteLength: 36, uri: 'scene.bin' }], images: [{ uri: 'textures/wood.png' }] });
    await expect(preflightGltf(gltfContainer(json), 100, chosen())).rejects.toThrow('It needs "scene.bin" (buffers[0]), "textures/wood.png" (images[0]), which are not among the files you chose');
  });

  it('refuses a chosen .bin shorter than the buffer it stands for', async () => {
    const json = triangleJson({ buffers: [{ byteLength: 36, uri: 'scene.bin' }] });
    await expect(preflightGltf(gltfContainer(json), 100, chosen({ 'scene.bin': new Uint8Array(20) }))).rejects.toThrow('buffers[0] declares 36 bytes, but "scene.bin" has only 20');
  });
});

describe('preflightGltf: no bombs', () => {
  it('refuses an accessor of a billion elements without a buffer view, before allocating', async () => {
    const json = triangleJson({ accessors: [{ componentType: 5126, count: 1e9, type: 'VEC3' }] });
    await expect(preflightGltf(glbContainer(json), 100, chosen())).rejects.toThrow(/accessors\[0\] \(1,000,000,000 × 12 bytes\) without a buffer view, 11\.2 GiB\); the editor opens scenes of at most 2 GiB decoded/);
  });

  it('refuses an accessor that reads past its buffer view', async () => {
    const json = triangleJson({ accessors: [{ bufferView: 0, componentType: 5126, count: 4, type: 'VEC3' }] });
    await expect(preflightGltf(glbContainer(json), 100, chosen())).rejects.toThrow('accessors[0] (4 × 12 bytes) needs 48 bytes of bufferViews[0], which has 36');
  });

  it('refuses strided accessors and buffer views that run past their data', async () => {
    const strided = triangleJson({ bufferViews: [{ buffer: 0, byteLength: 36, byteStride: 16 }] });
    await expect(preflightGltf(glbContainer(strided), 100, chosen())).rejects.toThrow('needs 44 bytes of bufferViews[0]');
    const long = triangleJson({ bufferViews: [{ buffer: 0, byteOffset: 8, byteLength: 36 }] });
    await expect(preflightGltf(glbContainer(long), 100, chosen())).rejects.toThrow('bufferViews[0] (bytes 8–44) runs past the end of buffers[0] (36 bytes)');
  });

  it('refuses sparse accessors that are too large or larger than their base', async () => {
    const sparse = (count: number, sparseCount: number, valuesOffset = 0) => triangleJson({
      accessors: [{ componentType: 5126, count, type: 'VEC3', sparse: { count: sparseCount, indices: { bufferView: 0, componentType: 5121 }, values: { bufferView: 0, byteOffset: valuesOffset } } }],
    });
    await expect(preflightGltf(glbContainer(sparse(3, 3)), 100, chosen())).resolves.toMatchObject({ decodedBytes: 100 + 36 + 36 });
    await expect(preflightGltf(glbContainer(sparse(3, 4)), 100, chosen())).rejects.toThrow('sparse.count 4 is larger than the accessor');
    await expect(preflightGltf(glbContainer(sparse(2e8, 3)), 100, chosen())).rejects.toThrow('accessors[0] (200,000,000 × 12 bytes), sparse');
    await expect(preflightGltf(glbContainer(sparse(3, 3, 4)), 100, chosen())).rejects.toThrow('sparse.values needs 40 bytes of bufferViews[0], which has 36');
  });

  it('refuses meshopt streams that would decode to more than the limit', async () => {
    const json = triangleJson({
      extensionsUsed: ['EXT_meshopt_compression'],
      bufferViews: [{ buffer: 0, byteLength: 36, extensions: { EXT_meshopt_compression: { buffer: 0, byteLength: 36, byteStride: 12, count: 3e8, mode: 'ATTRIBUTES' } } }],
    });
    await expect(preflightGltf(glbContainer(json), 100, chosen())).rejects.toThrow('bufferViews[0] (meshopt: 300,000,000 × 12 bytes)');
  });

  it('budgets Draco output by the accessor counts the file declares', async () => {
    const json = triangleJson({
      extensionsUsed: ['KHR_draco_mesh_compression'],
      accessors: [{ componentType: 5126, count: 2e8, type: 'VEC3' }],
      meshes: [{ primitives: [{ attributes: { POSITION: 0 }, extensions: { KHR_draco_mesh_compression: { bufferView: 0, attributes: { POSITION: 0 } } } }] }],
    });
    await expect(preflightGltf(glbContainer(json), 100, chosen())).rejects.toThrow('accessors[0] (200,000,000 × 12 bytes), decoded by Draco');
  });

  it('refuses a texture too large to decode, from its header', async () => {
    const json = triangleJson({ images: [{ uri: 'huge.png' }] });
    await expect(preflightGltf(glbContainer(json), 100, chosen({ 'huge.png': pngHeader(60000, 60000) }))).rejects.toThrow('images[0] ("huge.png") is 60,000 × 60,000 pixels; the editor opens textures of at most 16,384 pixels a side');
    const embedded = triangleJson({ images: [{ uri: `data:image/png;base64,${bytesToBase64(pngHeader(16384, 16384))}` }, { uri: `data:image/png;base64,${bytesToBase64(pngHeader(16384, 16384))}` }] });
    await expect(preflightGltf(glbContainer(embedded), 100, chosen())).rejects.toThrow('Opening it would take 2.7 GiB of memory or more (the largest part: images[0] (embedded, 16384 × 16384 PNG, 1 GiB decoded), 1.3 GiB)');
  });

  it('limits buffer and image counts', async () => {
    const buffers = Array.from({ length: MAX_BUFFERS + 1 }, () => ({ byteLength: 1, uri: 'data:,x' }));
    await expect(preflightGltf(gltfContainer(triangleJson({ buffers })), 100, chosen())).rejects.toThrow('This file has 1,025 buffers; the editor opens at most 1,024');
  });

  it('refuses cycles, shared children and scene graphs that multiply into too many objects', async () => {
    await expect(preflightGltf(glbContainer(triangleJson({ nodes: [{ children: [1] }, { children: [0] }] })), 100, chosen())).rejects.toThrow('cycle');
    await expect(preflightGltf(glbContainer(triangleJson({ nodes: [{ children: [2] }, { children: [2] }, {}] })), 100, chosen())).rejects.toThrow('nodes[2] has two parents');
    // 1000 scenes × one node with a mesh of 1000 primitives: a 20 kB file, a million meshes.
    const primitives = Array.from({ length: 1000 }, () => ({ attributes: { POSITION: 0 } }));
    const scenes = Array.from({ length: 1000 }, () => ({ nodes: [0] }));
    await expect(preflightGltf(glbContainer(triangleJson({ meshes: [{ primitives }], scenes })), 100, chosen())).rejects.toThrow(`more than ${MAX_SCENE_OBJECTS.toLocaleString('en-US')} objects`);
  });

  it('budgets skeletons and GPU instances per mesh they are built for', async () => {
    const joints = Array.from({ length: 1000 }, (_v, i) => i + 1);
    const nodes = [{ mesh: 0, skin: 0 }, ...joints.map(() => ({}))];
    const scenes = Array.from({ length: 40 }, () => ({ nodes: [0] }));
    const primitives = Array.from({ length: 1000 }, () => ({ attributes: { POSITION: 0 } }));
    const json = triangleJson({ nodes, scenes, skins: [{ joints }], meshes: [{ primitives }] });
    await expect(preflightGltf(glbContainer(json), 100, chosen())).rejects.toThrow('nodes[0] (skeleton of 1,000 joints × 40,000 meshes)');
  });

  it('refuses a required extension it does not support, by name', async () => {
    const json = triangleJson({ extensionsUsed: ['KHR_gaussian_splatting'], extensionsRequired: ['KHR_gaussian_splatting'] });
    await expect(preflightGltf(glbContainer(json), 100, chosen())).rejects.toThrow('This file needs the glTF extension KHR_gaussian_splatting, which the editor does not support.');
  });
});
