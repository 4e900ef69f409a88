import { describe, expect, it } from 'vitest';
import { closingFromSpacing, keepLoopEnd, roundToWholeLoop, setLoop, setTimesKeepingLoop } from './loop';
import { testDocument, testKey, versionOneDocument } from './testing';
import { duration, frameCount, pathEnd, timeRange } from './time';
import { parseDocument } from './document';
import { scaleDuration, setSegmentDuration, spaceEvenly } from './edit';

describe('loop paths (settings.loop)', () => {
  it('a loop ends one closing segment after the last keyframe; its frames stop before the end', () => {
    const doc = setLoop(testDocument(), 1);
    expect(pathEnd(doc.keyframes, doc.settings)).toBe(6);
    expect(timeRange(doc)).toEqual([0, 6]);
    expect(duration(doc)).toBe(6);
    // 6 s at 30 fps: frames 0 … 179; frame 180 would be the first again.
    expect(frameCount(doc)).toBe(180);
    expect(frameCount(testDocument())).toBe(151);
  });

  it('validates: a version-2 document without loop stays open; a bad closing is named', () => {
    const open = parseDocument(JSON.parse(JSON.stringify(testDocument())));
    expect(open.ok && open.document.settings.loop).toBe(undefined);
    const looped = parseDocument(JSON.parse(JSON.stringify(setLoop(testDocument(), 1.5))));
    expect(looped.ok && looped.document.settings.loop).toEqual({ closing: 1.5 });
    const bad = parseDocument({ ...JSON.parse(JSON.stringify(testDocument())), settings: { ...testDocument().settings, loop: { closing: -1 } } });
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.issues.map((i) => i.path)).toEqual(['settings.loop.closing']);
  });

  it('migrates: a version-1 document with a loop keeps it, one without stays open', () => {
    const v1 = versionOneDocument([{ time: 0, eye: [0, 1, 5], poi: [0, 0, 0] }, { time: 2, eye: [3, 1, 4], poi: [0, 0, 0] }]);
    const withLoop = { ...v1, settings: { ...(v1.settings as object), loop: { closing: 2 } } };
    const migrated = parseDocument(withLoop);
    expect(migrated.ok && migrated.migratedFrom).toBe(1);
    expect(migrated.ok && migrated.document.settings.loop).toEqual({ closing: 2 });
    const open = parseDocument(v1);
    expect(open.ok && open.document.settings.loop).toBeUndefined();
  });

  it('the default closing follows the spacing ratio and rounds the loop to whole frames', () => {
    const doc = testDocument();
    // Uniform spacing (or no core): the mean segment, 2.5 s; 7.5 s = 225 frames at 30 fps.
    expect(closingFromSpacing(doc.keyframes, null, 30)).toBeCloseTo(2.5, 12);
    // Spaced times 0, 1, 2, 4 (loop end): closing ÷ open span = 2 ÷ 2 → 5 s.
    expect(closingFromSpacing(doc.keyframes, [0, 1, 2, 4], 30)).toBeCloseTo(5, 12);
    const c = roundToWholeLoop(doc.keyframes, 1.01, 30);
    expect(Math.abs((5 + c) * 30 - Math.round((5 + c) * 30))).toBeLessThan(1e-9);
    expect(Math.abs(c - 1.01)).toBeLessThanOrEqual(0.5 / 30);
  });

  it('redistributed times keep the loop end; inserted keyframes after the last keep it too', () => {
    const doc = setLoop(testDocument(), 1);
    const next = setTimesKeepingLoop(doc, [0, 1, 3, 6]);
    expect(next.keyframes.map((k) => k.time)).toEqual([0, 1, 3]);
    expect(next.settings.loop).toEqual({ closing: 3 });
    const grown = { ...doc, keyframes: [...doc.keyframes, testKey('k9', 5.5)] };
    expect(keepLoopEnd(doc, grown).settings.loop).toEqual({ closing: 0.5 });
    expect(keepLoopEnd(testDocument(), grown)).toBe(grown);
  });

  it('scaling the duration of a loop scales its closing segment', () => {
    const doc = scaleDuration(setLoop(testDocument(), 1), 12);
    expect(doc.keyframes.map((k) => k.time)).toEqual([0, 4, 10]);
    expect(doc.settings.loop!.closing).toBeCloseTo(2, 12);
    expect(duration(doc)).toBeCloseTo(12, 12);
  });
});

describe('timing edits on a loop', () => {
  const loop = setLoop(testDocument(), 1); // keys at 0, 2, 5; loop end 6

  it('Seconds per transition spaces the closing segment too; an open path keeps no loop', () => {
    const spaced = spaceEvenly(loop, 1.5);
    expect(spaced.keyframes.map((k) => k.time)).toEqual([0, 1.5, 3]);
    expect(spaced.settings.loop).toEqual({ closing: 1.5 });
    expect(pathEnd(spaced.keyframes, spaced.settings)).toBe(4.5);
    expect(spaceEvenly(testDocument(), 1.5).settings.loop).toBeUndefined();
    // Already evenly spaced: the closing segment alone changes.
    const closingOnly = spaceEvenly(setLoop(spaced, 3), 1.5);
    expect(closingOnly.settings.loop).toEqual({ closing: 1.5 });
    expect(closingOnly.keyframes).toEqual(spaced.keyframes);
  });

  it("the last keyframe's segment is the closing one; an inner one moves the loop end with the later keys", () => {
    const closed = setSegmentDuration(loop, 'k3', 2.5);
    expect(closed.settings.loop).toEqual({ closing: 2.5 });
    expect(closed.keyframes).toEqual(loop.keyframes);
    const open = testDocument();
    expect(setSegmentDuration(open, 'k3', 2.5)).toBe(open); // an open path's last keyframe has no segment
    const inner = setSegmentDuration(loop, 'k1', 3);
    expect(inner.keyframes.map((k) => k.time)).toEqual([0, 3, 6]);
    expect(pathEnd(inner.keyframes, inner.settings)).toBe(7);
    expect(setSegmentDuration(loop, 'k3', 2e6)).toBe(loop);
  });
});
