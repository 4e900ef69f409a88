import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { inspectSplatOrPointFile, isSplatOrPointFileName } from './sceneFormat';
import { MAX_SPLATS } from './limits';

const fixture = (name: string) => new Uint8Array(readFileSync(new URL(`../../../e2e/fixtures/splats/${name}`, import.meta.url)));

describe('inspectSplatOrPointFile', () => {
  it('recognises every fixture format by content', () => {
    expect(inspectSplatOrPointFile('ball.ply', fixture('ball.ply'))).toEqual({ kind: 'splat', format: 'ply', count: 3000, shDegree: 0 });
    expect(inspectSplatOrPointFile('ball-sh3.ply', fixture('ball-sh3.ply'))).toMatchObject({ format: 'ply', shDegree: 3 });
    expect(inspectSplatOrPointFile('ball.compressed.ply', fixture('ball.compressed.ply'))).toMatchObject({ kind: 'splat', format: 'compressed-ply', count: 3000 });
    expect(inspectSplatOrPointFile('ball.spz', fixture('ball.spz'))).toMatchObject({ format: 'spz', spzVersion: 4, count: 3000 });
    expect(inspectSplatOrPointFile('ball.sog', fixture('ball.sog'))).toMatchObject({ format: 'sog', count: 3000 });
    expect(inspectSplatOrPointFile('ball.splat', fixture('ball.splat'))).toMatchObject({ format: 'splat', count: 3000 });
  });

  it('a plain x/y/z .ply is a point cloud', () => {
    const ply = new TextEncoder().encode('ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nend_header\n0 0 0 1\n1 1 1 2\n');
    expect(inspectSplatOrPointFile('scan.ply', ply)).toEqual({ kind: 'points', format: 'ply' });
  });

  it('names the content of a file with the wrong extension', () => {
    expect(() => inspectSplatOrPointFile('capture.spz', fixture('ball.ply'))).toThrow('It is named .spz but its content is a PLY file');
    expect(() => inspectSplatOrPointFile('capture.ply', fixture('ball.spz'))).toThrow(/named \.ply but its content is an SPZ file/);
    expect(() => inspectSplatOrPointFile('capture.splat', fixture('ball.sog'))).toThrow(/named \.splat but its content is a zip archive/);
  });

  it('tells a truncated .ply, .splat and .sog', () => {
    const ply = fixture('ball.ply');
    expect(() => inspectSplatOrPointFile('ball.ply', ply.subarray(0, ply.length - 10))).toThrow(/ends early: its header's 3,000 splats needs 204,471 bytes but the file has 204,461/);
    const splat = fixture('ball.splat');
    expect(() => inspectSplatOrPointFile('ball.splat', splat.subarray(0, splat.length - 10))).toThrow(/not a whole number of 32-byte splats/);
    const sog = fixture('ball.sog');
    expect(() => inspectSplatOrPointFile('ball.sog', sog.subarray(0, sog.length - 30))).toThrow(/truncated \.sog/);
  });

  it('names the splat-count limit', () => {
    const header = new TextEncoder().encode(`ply\nformat binary_little_endian 1.0\nelement vertex ${MAX_SPLATS + 1}\nproperty float x\nproperty float y\nproperty float z\nproperty float f_dc_0\nproperty float opacity\nproperty float scale_0\nproperty float rot_0\nend_header\n`);
    const big = new Uint8Array(header.length + 28 * (MAX_SPLATS + 1));
    big.set(header);
    expect(() => inspectSplatOrPointFile('big.ply', big)).toThrow('It holds 10,000,001 splats; the editor opens at most 10,000,000 splats.');
  });

  it('knows the names to read whole', () => {
    expect(['a.spz', 'b.PLY', 'c.compressed.ply', 'd.sog', 'e.splat', 'f.ksplat', 'g.pcd'].every(isSplatOrPointFileName)).toBe(true);
    expect(isSplatOrPointFileName('scene.glb')).toBe(false);
  });
});
