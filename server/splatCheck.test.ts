import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createHash } from 'node:crypto';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { checkScene } from './sceneCheck';
import { checkSplatScene, UploadEnds } from './splatCheck';
import { defaultConfig } from './config';
import { openBackends } from './backends';
import { ShotService } from './shotService';

// The splat fixtures written by @playcanvas/splat-transform and our .ply/.splat writers (e2e/fixtures/splats).
const fixture = (name: string) => new Uint8Array(readFileSync(new URL(`../e2e/fixtures/splats/${name}`, import.meta.url)));
const check = (bytes: Uint8Array) => checkScene(async (offset, length) => bytes.subarray(offset, offset + length), bytes.length);

describe('checkScene: splat and point-cloud uploads', () => {
  it('accepts every splat format by content', async () => {
    expect(await check(fixture('ball.ply'))).toEqual({ ok: true, format: 'ply' });
    expect(await check(fixture('ball.compressed.ply'))).toEqual({ ok: true, format: 'ply' });
    expect(await check(fixture('ball.spz'))).toEqual({ ok: true, format: 'spz' });
    expect(await check(fixture('ball-v3.spz'))).toEqual({ ok: true, format: 'spz' });
    expect(await check(fixture('ball.sog'))).toEqual({ ok: true, format: 'sog' });
    expect(await check(fixture('ball.splat'))).toEqual({ ok: true, format: 'splat' });
    const pcd = new TextEncoder().encode('# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n0 0 0\n');
    expect(await check(pcd)).toEqual({ ok: true, format: 'pcd' });
  });

  it('refuses truncated splat files with a message', async () => {
    const ply = fixture('ball.ply');
    expect(await check(ply.subarray(0, ply.length - 100))).toMatchObject({ ok: false, reason: 'invalid', message: expect.stringMatching(/ends early/) });
    const spz = fixture('ball.spz');
    expect(await check(spz.subarray(0, spz.length - 100))).toMatchObject({ ok: false, reason: 'invalid', message: expect.stringMatching(/truncated/) });
    const v3 = fixture('ball-v3.spz');
    expect(await check(v3.subarray(0, v3.length - 100))).toMatchObject({ ok: false, reason: 'invalid' });
  });

  it('still calls other files not a scene', async () => {
    expect(await check(new TextEncoder().encode('hello, world'))).toMatchObject({ ok: false, reason: 'not-gltf', message: expect.stringMatching(/splat or point-cloud file/) });
  });
});

describe('UploadEnds: the splat check on an upload as it streams past', () => {
  const streamed = (bytes: Uint8Array, chunk: number) => {
    const ends = new UploadEnds();
    for (let at = 0; at < bytes.length; at += chunk) ends.push(bytes.subarray(at, at + chunk));
    return checkSplatScene(ends.read, bytes.length);
  };
  it.each(['ball.ply', 'ball.compressed.ply', 'ball.spz', 'ball-v3.spz', 'ball.sog', 'ball.splat'])('%s gets the verdict of the whole file, in small and large chunks', async (name) => {
    const bytes = fixture(name);
    const whole = await checkSplatScene(async (offset, length) => bytes.subarray(offset, offset + length), bytes.length);
    expect(whole).toMatchObject({ ok: true });
    for (const chunk of [7, 4096, 1 << 20]) expect(await streamed(bytes, chunk), `${name} in chunks of ${chunk}`).toEqual(whole);
  });
  it('a truncated .spz is refused from its ends too', async () => {
    const spz = fixture('ball.spz');
    expect(await streamed(spz.subarray(0, spz.length - 100), 4096)).toMatchObject({ ok: false, reason: 'invalid' });
  });
});

describe('ShotService.putScene: splat and point-cloud uploads', () => {
  it('stores an SPZ v4 upload as format spz (the streaming glTF check alone called it not a scene)', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'optflowcam-splat-put-'));
    const config = defaultConfig(dir);
    config.dataDir = join(dir, 'data');
    const backends = await openBackends(config);
    try {
      const service = new ShotService(backends.blobs, backends.index, config.limits, 0);
      const bytes = fixture('ball.spz');
      const sha = createHash('sha256').update(bytes).digest('hex');
      const pieces = [bytes.subarray(0, 1000), bytes.subarray(1000)];
      expect(await service.putScene(sha, pieces, bytes.length)).toEqual({ created: true, bytes: bytes.length, format: 'spz' });
      const cut = bytes.subarray(0, bytes.length - 100);
      await expect(service.putScene(createHash('sha256').update(cut).digest('hex'), [cut], cut.length)).rejects.toMatchObject({ status: 422 });
    } finally {
      await backends.close();
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
