import { describe, expect, test } from 'vitest';
import { READ_WINDOW, SceneInspector, checkScene, type SceneCheck } from './sceneCheck';
import { makeGlb } from './testing';

function check(bytes: Uint8Array): Promise<SceneCheck> {
  return checkScene(async (offset, length) => bytes.subarray(offset, offset + length), bytes.length);
}
const text = (value: unknown) => new TextEncoder().encode(typeof value === 'string' ? value : JSON.stringify(value));

describe('checkScene', () => {
  test('accepts GLB and glTF JSON 2.x (with a BOM, with data: URIs)', async () => {
    expect(await check(makeGlb())).toEqual({ ok: true, format: 'glb' });
    expect(await check(makeGlb({ asset: { version: '2.1' } }, new Uint8Array(16)))).toEqual({ ok: true, format: 'glb' });
    expect(await check(text({ asset: { version: '2.0' } }))).toEqual({ ok: true, format: 'gltf' });
    expect(await check(text(`\ufeff  ${JSON.stringify({ asset: { version: '2.0' }, images: [{ uri: 'data:image/png;base64,AA==' }] })}`))).toEqual({ ok: true, format: 'gltf' });
  });

  test('tells other files from broken glTF', async () => {
    expect(await check(new Uint8Array(0))).toMatchObject({ ok: false, message: 'The scene file is empty.' });
    expect(await check(text('PK\u0003\u0004 a zip'))).toMatchObject({ ok: false, reason: 'not-gltf' });
    expect(await check(text('[1, 2]'))).toMatchObject({ ok: false, reason: 'not-gltf' });
    expect(await check(text('{"asset": '))).toMatchObject({ ok: false, reason: 'invalid', message: expect.stringContaining('not valid UTF-8 JSON') });
    expect(await check(text({ scenes: [] }))).toMatchObject({ ok: false, reason: 'invalid', message: expect.stringContaining('no asset.version') });
    expect(await check(text({ asset: { version: '3.0' } }))).toMatchObject({ ok: false, message: expect.stringContaining('asset.version "3.0"') });
  });

  test('checks the GLB header: version, declared length, JSON chunk', async () => {
    const glb = makeGlb();
    const version1 = Buffer.from(glb);
    version1.writeUInt32LE(1, 4);
    expect(await check(version1)).toMatchObject({ ok: false, message: expect.stringContaining('container version 1') });
    const padded = Buffer.concat([glb, Buffer.alloc(4)]);
    expect(await check(padded)).toMatchObject({ ok: false, message: expect.stringContaining(`says the file is ${glb.length} bytes, but ${padded.length}`) });
    const wrongChunk = Buffer.from(glb);
    wrongChunk.writeUInt32LE(0x004e4942, 16);
    expect(await check(wrongChunk)).toMatchObject({ ok: false, message: 'The GLB file does not start with a JSON chunk.' });
    const longChunk = Buffer.from(glb);
    longChunk.writeUInt32LE(glb.length, 12);
    expect(await check(longChunk)).toMatchObject({ ok: false, message: expect.stringContaining('runs past the end') });
    expect(await check(glb.subarray(0, 16))).toMatchObject({ ok: false, message: expect.stringContaining('truncated') });
  });

  test('refuses external buffer and image URIs, naming the first', async () => {
    const result = await check(makeGlb({ buffers: [{ byteLength: 4, uri: 'data:,AAAA' }, { byteLength: 4, uri: '../../etc/passwd' }] }));
    expect(result).toMatchObject({ ok: false, message: expect.stringContaining('"../../etc/passwd" (buffers[1].uri)') });
    expect(await check(text({ asset: { version: '2.0' }, images: [{ uri: 42 }] }))).toMatchObject({ ok: false, message: expect.stringContaining('(images[0].uri)') });
  });
});

describe('checkScene memory', () => {
  test('a .gltf with a large data: buffer is checked in windows of at most READ_WINDOW bytes (the probe sent 48 MiB)', async () => {
    const payload = 'A'.repeat(8 * 1024 * 1024);
    const bytes = text(`{"asset":{"version":"2.0"},"buffers":[{"byteLength":4,"uri":"data:application/octet-stream;base64,${payload}"}],"images":[{"uri":"wood.png"}]}`);
    let largest = 0;
    const result = await checkScene(async (offset, length) => {
      largest = Math.max(largest, length);
      return bytes.subarray(offset, offset + length);
    }, bytes.length);
    expect(result).toMatchObject({ ok: false, message: expect.stringContaining('"wood.png" (images[0].uri)') });
    expect(largest).toBeLessThanOrEqual(READ_WINDOW);
  });

  test('the inspector fed chunk by chunk gives the same verdicts as whole reads', async () => {
    const samples = [makeGlb(), makeGlb({ images: [{ uri: 'a.png' }] }, new Uint8Array(40)), text({ asset: { version: '2.0' } }), text('{"asset": '), text('[1]'), makeGlb().subarray(0, 16)];
    for (const bytes of samples) {
      const inspector = new SceneInspector();
      for (let i = 0; i < bytes.length; i += 3) inspector.push(bytes.subarray(i, i + 3));
      expect(inspector.finish(bytes.length)).toEqual(await check(bytes));
    }
  });
});
