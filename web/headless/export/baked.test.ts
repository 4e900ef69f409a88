import { describe, expect, test } from 'vitest';
import { bakeSamples, CSV_COLUMNS, parseBakedCsv, parseBakedJson, writeBakedCsv, writeBakedJson } from './baked';
import { cameraForward, degrees, poseAt, sampleCount } from './pose';
import { at } from './testing/access';
import { lookAtSamples } from './testing/samples';

const FPS = 30;

describe('baked cameras', () => {
  const samples = lookAtSamples({ offset: [1.495978707e11, -3.3e-7, 42], fps: FPS });

  test('frames carry the sample exactly; up is the camera +Y, orthogonal to the view', () => {
    const frames = bakeSamples(samples, FPS);
    expect(frames).toHaveLength(sampleCount(samples));
    frames.forEach((f, i) => {
      const p = poseAt(samples, i);
      expect(f.frame).toBe(Math.round(p.time * FPS));
      expect([f.time, ...f.eye, ...f.poi, ...f.quaternion]).toEqual([p.time, ...p.eye, ...p.poi, ...p.quaternion]);
      expect(f.vfovDeg).toBe(degrees(p.vfovRad));
      const fwd = cameraForward(p.quaternion);
      expect(Math.abs(f.up[0] * fwd[0] + f.up[1] * fwd[1] + f.up[2] * fwd[2])).toBeLessThan(1e-12);
      expect(Math.hypot(...f.up)).toBeCloseTo(1, 12);
      expect(f.up[1], `frame ${i} up should point roughly +Y for this path`).toBeGreaterThan(0.5);
    });
    expect(at(frames, 0).frame).toBe(15); // the test path starts at t = 0.5 s
  });

  test('JSON round trip is bit-exact', () => {
    const parsed = parseBakedJson(writeBakedJson(samples, FPS));
    if (!parsed.ok) throw new Error(parsed.message);
    expect(parsed.path.fps).toBe(FPS);
    expect(parsed.path.frames).toEqual(bakeSamples(samples, FPS));
  });

  test('CSV: header row, dot decimals, bit-exact round trip', () => {
    const text = writeBakedCsv(samples, FPS);
    const lines = text.trimEnd().split('\n');
    expect(lines[0]).toBe(CSV_COLUMNS.join(','));
    expect(lines).toHaveLength(sampleCount(samples) + 1);
    expect(at(lines, 1, 'line').split(',')).toHaveLength(16);
    const parsed = parseBakedCsv(text);
    if (!parsed.ok) throw new Error(parsed.message);
    expect(parsed.frames).toEqual(bakeSamples(samples, FPS));
  });

  test('bad input gets messages naming the place', () => {
    expect(parseBakedCsv('')).toEqual({ ok: false, message: 'CSV is empty' });
    expect(parseBakedCsv('a,b\n1,2')).toMatchObject({ ok: false, message: expect.stringMatching(/header/) });
    const header = CSV_COLUMNS.join(',');
    expect(parseBakedCsv(`${header}\n1,2,3`)).toMatchObject({ ok: false, message: expect.stringMatching(/row 1: expected 16/) });
    const row = Array(16).fill('1');
    row[3] = '1x';
    expect(parseBakedCsv(`${header}\n${row.join(',')}`)).toMatchObject({ ok: false, message: expect.stringMatching(/column eye_y/) });
    expect(parseBakedJson('{')).toMatchObject({ ok: false, message: expect.stringMatching(/not JSON/) });
    expect(parseBakedJson('null')).toMatchObject({ ok: false, message: expect.stringMatching(/format/) });
    const doc = JSON.parse(writeBakedJson(samples, FPS));
    doc.frames[2].up = [0, 1];
    expect(parseBakedJson(JSON.stringify(doc))).toEqual({ ok: false, message: 'frames[2].up must be 3 finite numbers' });
    expect(() => bakeSamples(samples, 0)).toThrow(/fps/);
  });
});
