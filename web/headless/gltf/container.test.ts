import { describe, expect, it } from 'vitest';
import { packGlb } from '../export/glb';
import { readGltfContainer } from './container';

const text = (s: string) => new TextEncoder().encode(s);

describe('readGltfContainer', () => {
  it('splits a GLB into its JSON and a view of its BIN chunk', () => {
    const glb = packGlb({ asset: { version: '2.0' }, buffers: [{ byteLength: 5 }] }, new Uint8Array([1, 2, 3, 4, 5]));
    const container = readGltfContainer(glb);
    expect(container.format).toBe('glb');
    expect(container.json.asset).toEqual({ version: '2.0' });
    expect([...container.bin!.subarray(0, 5)]).toEqual([1, 2, 3, 4, 5]);
    expect(container.bin!.buffer).toBe(glb.buffer);
  });

  it('reads .gltf JSON, with or without a byte-order mark', () => {
    expect(readGltfContainer(text('\ufeff  {"asset":{"version":"2.0"}}'), )).toMatchObject({ format: 'gltf', bin: null });
  });

  it('refuses truncated GLBs, broken JSON and other files', () => {
    const glb = packGlb({ asset: { version: '2.0' }, buffers: [{ byteLength: 4 }] }, new Uint8Array(4));
    expect(() => readGltfContainer(glb.subarray(0, glb.length - 4))).toThrow('The GLB is truncated: its header says');
    expect(() => readGltfContainer(text('{"asset": '))).toThrow('Its JSON is not valid glTF JSON');
    expect(() => readGltfContainer(text('[1, 2]'))).toThrow('neither a binary glTF');
    expect(() => readGltfContainer(text('PK\u0003\u0004zip'))).toThrow('It is neither a binary glTF (.glb) nor glTF JSON');
  });
});
