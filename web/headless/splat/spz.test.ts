import { describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { gunzipSync } from 'fflate';
import { readSpzHeader, spzV4ToV3 } from './spz';

// Fixtures written by @playcanvas/splat-transform 3.7 (scripts/splats/makeFixtures.mjs).
const fixture = (name: string) => new Uint8Array(readFileSync(new URL(`../../../e2e/fixtures/splats/${name}`, import.meta.url)));

describe('SPZ', () => {
  it('reads the v4 header splat-transform writes (NGSP, not gzip)', () => {
    const h = readSpzHeader(fixture('ball.spz'));
    expect(h).toMatchObject({ version: 4, count: 3000, shDegree: 0, container: 'zstd' });
    expect(readSpzHeader(fixture('ball-sh3.spz'))).toMatchObject({ version: 4, count: 1500, shDegree: 3 });
  });

  it('reads the v3 header inside gzip', () => {
    expect(readSpzHeader(fixture('ball-v3.spz'))).toMatchObject({ version: 3, count: 3000, shDegree: 0, container: 'gzip' });
  });

  it('turns v4 into the v3 bytes splat-transform writes for the same splats', () => {
    const converted = gunzipSync(spzV4ToV3(fixture('ball.spz')));
    const reference = gunzipSync(fixture('ball-v3.spz'));
    expect(converted.length).toBe(reference.length);
    // The same quantised blocks after the header; the header differs only in what v3 reserves.
    expect(Buffer.from(converted.subarray(16)).equals(Buffer.from(reference.subarray(16)))).toBe(true);
    expect([...converted.subarray(0, 14)]).toEqual([...reference.subarray(0, 14)]);
    expect(readSpzHeader(spzV4ToV3(fixture('ball-sh3.spz')))).toMatchObject({ version: 3, count: 1500, shDegree: 3 });
  });

  it('tells a truncated file, v4 and v3', () => {
    const v4 = fixture('ball.spz');
    expect(() => readSpzHeader(v4.subarray(0, v4.length - 100))).toThrow(/ends early.*truncated/);
    expect(() => readSpzHeader(v4.subarray(0, 40))).toThrow(/truncated/);
    const v3 = fixture('ball-v3.spz');
    expect(() => readSpzHeader(v3.subarray(0, v3.length - 100))).toThrow(/truncated/);
  });

  it('refuses what is not SPZ', () => {
    expect(() => readSpzHeader(new TextEncoder().encode('ply\nformat ascii 1.0\n'))).toThrow(/not an SPZ file/);
  });
});
