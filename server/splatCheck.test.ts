import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { checkScene } from './sceneCheck';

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
