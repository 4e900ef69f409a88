/**
 * The path handle through the facade: the same samples and gaps as the
 * one-shot calls, in-place edits equal to a new path, the change range, freeing.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_SETTINGS, type Keyframe, type Settings } from '../model/document';
import { looking, testKey } from '../model/testing';
import { CoreError, loadCoreSync, SAMPLE_STRIDE, type Core } from './index';

let core: Core;
beforeAll(() => {
  core = loadCoreSync(readFileSync(join(__dirname, '..', '..', '..', 'web', 'headless', 'core', 'pkg', 'optflowcam_core_bg.wasm')));
});

const settings: Settings = { ...DEFAULT_SETTINGS };

/** What `f` throws (undefined when it throws nothing, which the caller's expect then rejects). */
function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  return undefined;
}

/** A tour with turns and zooms, one keyframe per 1.5 s. */
function tour(n: number): Keyframe[] {
  return Array.from({ length: n }, (_, i) => {
    const a = i * 1.3;
    const r = 3 + 2 * Math.sin(i * 0.9);
    return testKey(`k${i}`, 1.5 * i, { ...looking([r * Math.cos(a), 1 + 0.3 * i, r * Math.sin(a)], [Math.cos(a * 0.5), 0, Math.sin(a * 0.7)]), fov: 40 + (i % 3) * 5 });
  });
}

describe('CorePath', () => {
  it('samples and finds gaps as the one-shot calls do', () => {
    const keys = tour(12);
    for (const method of ['optflowcam', 'linear', 'transformation', 'euclidean-catmull-rom'] as const) {
      const s = { ...settings, method };
      const path = core.path(keys, s);
      expect(path.keyCount).toBe(12);
      expect(path.sampleUniform(500)).toEqual(core.sampleUniform(keys, s, 500));
      const times = Float64Array.from({ length: 77 }, (_, i) => 0.21 * i);
      expect(path.sampleAt(times)).toEqual(core.samplePath(keys, s, times));
      expect(path.speedsAt(times)).toEqual(core.imageFlowSpeed(core.samplePath(keys, s, times)));
      path.free();
    }
    const path = core.path(keys, settings);
    expect(path.gaps()).toEqual(core.findGaps(keys, settings));
    expect(path.fixGaps()).toEqual(core.fixGaps(keys, settings));
    expect(path.redistributeTimes('centripetal')).toEqual(core.redistributeTimes(keys, settings, 'centripetal'));
    // A part of the uniform grid is that part of the whole: the same times, and the
    // values to rounding (the level-1 stepping starts at another sample).
    const whole = path.sampleUniform(400);
    const part = path.sampleUniform(400, 100, 180);
    const same = whole.subarray(100 * SAMPLE_STRIDE, 181 * SAMPLE_STRIDE);
    expect(part.length).toBe(same.length);
    for (let i = 0; i < part.length; i++) expect(Math.abs(part[i]! - same[i]!)).toBeLessThanOrEqual(1e-12 * Math.max(1, Math.abs(same[i]!)));
    for (let i = 0; i < part.length; i += SAMPLE_STRIDE) expect(part[i]).toBe(same[i]);
    path.free();
  });

  it('edits one keyframe in place: the same path as building it anew, changed only around the keyframe', () => {
    const keys = tour(30);
    const path = core.path(keys, settings);
    path.gaps();
    const before = path.sampleUniform(3000);
    const moved: Keyframe = { ...keys[14]!, eyeOffset: [keys[14]!.eyeOffset[0] + 0.7, keys[14]!.eyeOffset[1] - 0.2, keys[14]!.eyeOffset[2] + 0.4] };
    const edited = keys.map((k, i) => (i === 14 ? moved : k));
    const change = path.replaceKey(14, moved);
    expect(change).toEqual({ start: keys[12]!.time, end: keys[16]!.time, everything: false });
    const after = path.sampleUniform(3000);
    const fresh = core.path(edited, settings);
    expect(after).toEqual(fresh.sampleUniform(3000));
    expect(path.gaps()).toEqual(fresh.gaps());
    for (let i = 0; i < 3000; i++) {
      const t = before[i * SAMPLE_STRIDE]!;
      if (t < change.start || t > change.end) expect(after.subarray(i * SAMPLE_STRIDE, (i + 1) * SAMPLE_STRIDE)).toEqual(before.subarray(i * SAMPLE_STRIDE, (i + 1) * SAMPLE_STRIDE));
    }
    fresh.free();
    // Insert and remove.
    const inserted = testKey('new', 0.5 * (keys[3]!.time + keys[4]!.time), looking([2, 3, 4], [0, 0.5, 0]));
    path.insertKey(4, inserted);
    const withInsert = [...edited.slice(0, 4), inserted, ...edited.slice(4)];
    expect(path.sampleUniform(1000)).toEqual(core.sampleUniform(withInsert, settings, 1000));
    path.removeKey(20);
    const withRemove = withInsert.filter((_, i) => i !== 20);
    expect(path.sampleUniform(1000)).toEqual(core.sampleUniform(withRemove, settings, 1000));
    expect(path.gaps()).toEqual(core.findGaps(withRemove, settings));
    path.free();
  });

  it('refuses bad edits with a CoreError naming the keyframes and stays as it was', () => {
    const keys = tour(5);
    const path = core.path(keys, settings);
    const before = path.sampleUniform(100);
    const e = thrown(() => path.replaceKey(2, { ...keys[2]!, time: keys[3]!.time }));
    expect(e).toBeInstanceOf(CoreError);
    expect((e as CoreError).keyframes).toEqual([2, 3]);
    expect((e as CoreError).message).toMatch(/keyframe 3: time 4\.5 s is not before keyframe 4's/);
    expect(() => path.replaceKey(1, { ...keys[1]!, eyeOffset: [0, 0, 0] })).toThrow(/keyframe 2: the POI is at the eye/);
    expect(() => path.replaceKey(9, keys[1]!)).toThrow(/out of range/);
    expect(path.sampleUniform(100)).toEqual(before);
    const two = core.path(keys.slice(0, 2), settings);
    expect(() => two.removeKey(0)).toThrow(/at least 2 keyframes/);
    two.free();
    path.free();
  });

  it('is unusable after free, and freeing twice is harmless', () => {
    const path = core.path(tour(3), settings);
    path.free();
    path.free();
    expect(path.freed).toBe(true);
    expect(() => path.sampleUniform(10)).toThrow(/freed/);
  });

  it('measures the arc length in one call (nodes at every keyframe, lengths add up)', () => {
    const keys = tour(6);
    const path = core.path(keys, settings);
    const table = path.arcLengthTable();
    for (const k of keys) expect(Array.from(table.times)).toContain(k.time);
    expect(table.lengths[0]).toBe(0);
    expect(table.total).toBe(table.lengths[table.lengths.length - 1]);
    expect(table.chordSpeeds.length).toBe(table.times.length - 1);
    let sum = 0;
    for (let j = 0; j < table.chordSpeeds.length; j++) sum += table.chordSpeeds[j]! * (table.times[j + 1]! - table.times[j]!);
    expect(table.total).toBeCloseTo(sum, 12);
    path.free();
  });
});
