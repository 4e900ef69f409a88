import { describe, expect, test } from 'vitest';
import { GSC_HEADER, METRES_TO_GAIA_IU, parseGsc, writeGsc } from './gsc';
import { cameraForward, cameraUp, poseAt, sampleCount } from './pose';
import { at } from './testing/access';
import { lookAtSamples } from './testing/samples';

const FPS = 30;

describe('Gaia Sky .gsc', () => {
  const samples = lookAtSamples({ offset: [1.495978707e11, 0, 0], radius: 6.4e6, fps: FPS });

  test('rows: integer ms, metres → internal units (1 iu = 1e9 m), unit direction and up', () => {
    const text = writeGsc(samples, { fps: FPS });
    const lines = text.trimEnd().split('\n');
    expect(lines[0]).toBe('#fps 30');
    expect(lines[1]).toBe(GSC_HEADER);
    const parsed = parseGsc(text);
    if (!parsed.ok) throw new Error(parsed.message);
    expect(parsed.fps).toBe(FPS);
    expect(parsed.rows).toHaveLength(sampleCount(samples));
    parsed.rows.forEach((r, i) => {
      const p = poseAt(samples, i);
      expect(r.timeMs).toBe(Math.round(p.time * 1000));
      r.position.forEach((c, k) => expect(c).toBe(at(p.eye, k) * METRES_TO_GAIA_IU));
      expect(r.direction).toEqual(cameraForward(p.quaternion));
      expect(r.up).toEqual(cameraUp(p.quaternion));
      // The view direction points from the eye to the POI.
      const toPoi = p.poi.map((c, k) => c - at(p.eye, k));
      const n = Math.hypot(...toPoi);
      r.direction.forEach((c, k) => expect(c).toBeCloseTo(at(toPoi, k) / n, 9));
    });
    expect(at(parsed.rows, 0).position[0]).toBeCloseTo(149.6, 1); // 1 AU ≈ 149.6 iu
  });

  test('unit scale, origin and epoch options', () => {
    const parsed = parseGsc(writeGsc(samples, { fps: FPS, unitScale: 1e-3, originIu: [10, 20, 30], startEpochMs: 1_700_000_000_000 }));
    if (!parsed.ok) throw new Error(parsed.message);
    const p = poseAt(samples, 4);
    expect(at(parsed.rows, 4).timeMs).toBe(1_700_000_000_000 + Math.round(p.time * 1000));
    expect(at(parsed.rows, 4).position).toEqual([p.eye[0] * 1e-3 + 10, p.eye[1] * 1e-3 + 20, p.eye[2] * 1e-3 + 30]);
    expect(() => writeGsc(samples, { fps: FPS, unitScale: -1 })).toThrow(/unitScale/);
  });

  test('reader accepts white space like Gaia Sky, rejects bad rows with the line number', () => {
    expect(parseGsc('# c\n0 1 2 3 0 0 -1 0 1 0\n')).toEqual({
      ok: true, fps: undefined, rows: [{ timeMs: 0, position: [1, 2, 3], direction: [0, 0, -1], up: [0, 1, 0] }],
    });
    expect(parseGsc('0,1,2\n')).toEqual({ ok: false, message: 'line 1: expected 10 values, got 3' });
    expect(parseGsc('#fps 30\n0.5,1,2,3,0,0,-1,0,1,0')).toMatchObject({ ok: false, message: expect.stringMatching(/line 2: time_ms/) });
  });
});
