/**
 * The pre-flight check on files real tools write (glTF-Transform with the Draco, meshopt and
 * Basis encoders, e2e/fixtures/gltf-fixtures.ts), read from disk as the editor reads them.
 */
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { writeGltfFixtures } from '../../../e2e/fixtures/gltf-fixtures';
import { bytesSource } from './byteSource';
import { chosenFileResolver, pickSceneFile } from './chosenFiles';
import { readGltfContainer } from './container';
import { preflightGltf } from './preflight';

let dir: string;

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'optflowcam-gltf-'));
  await writeGltfFixtures(dir);
});
afterAll(() => rmSync(dir, { recursive: true, force: true }));

/** Pre-flights the scene among `paths` (relative to the fixture folder), as the editor does. */
async function plan(paths: string[]) {
  const files = paths.map((path) => ({ path, bytes: new Uint8Array(readFileSync(join(dir, path))) }));
  const scene = pickSceneFile(files);
  const resolve = chosenFileResolver(files, scene);
  return preflightGltf(readGltfContainer(scene.bytes), scene.bytes.byteLength, {
    resolve: (uri) => {
      const f = resolve(uri);
      return f && { name: f.path, source: bytesSource(f.bytes) };
    },
  });
}

describe('pre-flight of files written by glTF-Transform', () => {
  it('plans exactly the decoder each compressed file needs', async () => {
    expect([...(await plan(['draco.glb'])).decoders]).toEqual(['draco']);
    expect([...(await plan(['meshopt.glb'])).decoders]).toEqual(['meshopt']);
    expect([...(await plan(['ktx2.glb'])).decoders]).toEqual(['ktx2']);
  });

  it('budgets a small file small: the 64 × 64 texture and a 561-vertex sphere stay under 100 kB', async () => {
    for (const file of ['draco.glb', 'meshopt.glb', 'ktx2.glb']) expect((await plan([file])).decodedBytes).toBeLessThan(100_000);
  });

  it('finds the .bin and the texture of a multi-file .gltf in a dropped folder and among flat chosen files', async () => {
    const dropped = await plan(['multi/scene.gltf', 'multi/scene.bin', 'multi/textures/checker.png']);
    expect([...dropped.files.entries()].map(([uri, f]) => [uri, f.name])).toEqual([['scene.bin', 'multi/scene.bin'], ['textures/checker.png', 'multi/textures/checker.png']]);
    await expect(plan(['multi/scene.gltf', 'multi/textures/checker.png'])).rejects.toThrow('It needs "scene.bin" (buffers[0])');
  });

  it('refuses the hostile fixtures', async () => {
    await expect(plan(['remote-buffer.gltf'])).rejects.toThrow('"https://hostile.invalid/buffer.bin" (buffers[0])');
    await expect(plan(['billion-accessor.glb'])).rejects.toThrow('accessors[3] (1,000,000,000 × 12 bytes) without a buffer view');
  });
});
