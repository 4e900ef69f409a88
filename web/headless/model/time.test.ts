import { describe, it, expect } from 'vitest';
import { createDocument } from './document';
import { clampTime, distinctTimeLabels, duration, frameCount, framesAt, frameToTime, playbackDuration, playbackRange, sampleTimes, stepFrame, timeRange, timeToFrame } from './time';
import { testDocument, testKey } from './testing';

describe('duration and frames', () => {
  it('measures last − first', () => {
    expect(duration(testDocument([testKey('a', 1), testKey('b', 4.5)]))).toBe(3.5);
    expect(duration(testDocument([testKey('a', 1)]))).toBe(0);
    expect(duration(createDocument())).toBe(0);
    expect(timeRange(createDocument())).toEqual([0, 0]);
  });
  it('counts frames inclusive of both ends', () => {
    expect(frameCount(testDocument([testKey('a', 0), testKey('b', 10)]))).toBe(301);
    expect(frameCount(testDocument([testKey('a', 0), testKey('b', 0.1)]))).toBe(4); // 0.1·30 = 3.0000000000000004
    expect(frameCount(testDocument([testKey('a', 0), testKey('b', 0.05)]))).toBe(2);
    expect(frameCount(testDocument([testKey('a', 2)]))).toBe(1);
    expect(frameCount(createDocument())).toBe(0);
  });
  it('playback: the path (a loop to its end) plus every hold; a loop stops one frame before its end', () => {
    const held = testDocument([testKey('a', 1, { hold: 0.5 }), testKey('b', 3), testKey('c', 4, { hold: 1 })]);
    expect(timeRange(held)).toEqual([1, 4]);
    expect(playbackDuration(held)).toBe(4.5);
    expect(playbackRange(held)).toEqual([1, 5.5]);
    expect(frameCount(held)).toBe(136); // 4.5 s at 30 fps, both ends
    const loop = { ...held, settings: { ...held.settings, loop: { closing: 2 } } };
    expect(timeRange(loop)).toEqual([1, 6]);
    expect(playbackRange(loop)).toEqual([1, 7.5]);
    expect(frameCount(loop)).toBe(195); // 6.5 s: frames 0 … 194, frame 195 is the first again
    expect(framesAt(loop, 30, 6.55)).toBe(197); // a longer playback (the speed limit's) rounds up
    expect(playbackRange(createDocument())).toEqual([0, 0]);
  });
  it('converts frames and times', () => {
    expect(timeToFrame(0.1, 30)).toBe(3);
    expect(timeToFrame(0.049, 30)).toBe(1);
    expect(frameToTime(45, 30)).toBe(1.5);
    expect(frameToTime(timeToFrame(1 / 24, 24), 24)).toBe(1 / 24);
  });
});

describe('stepFrame', () => {
  const range = [0, 10] as const;
  it('steps exactly from a frame boundary', () => {
    expect(stepFrame(0.1, 30, 1, range)).toBe(4 / 30);
    expect(stepFrame(0.1, 30, -1, range)).toBe(2 / 30);
    expect(stepFrame(1, 30, 30, range)).toBe(2);
  });
  it('from between frames, goes to the next boundary in the step direction', () => {
    expect(stepFrame(0.11, 30, 1, range)).toBe(4 / 30); // 0.11 s = frame 3.3
    expect(stepFrame(0.11, 30, -1, range)).toBe(3 / 30);
    expect(stepFrame(0.11, 30, 2, range)).toBe(5 / 30);
    expect(stepFrame(0.11, 30, -2, range)).toBe(2 / 30);
  });
  it('is exact after many steps (no drift)', () => {
    let t = 0;
    for (let i = 0; i < 299; i++) t = stepFrame(t, 30, 1, range);
    expect(t).toBe(299 / 30);
    expect(timeToFrame(t, 30)).toBe(299);
  });
  it('clamps to the range', () => {
    expect(stepFrame(9.99, 30, 5, range)).toBe(10);
    expect(stepFrame(0.02, 30, -3, [0.01, 5])).toBe(0.01);
    expect(stepFrame(3, 30, 0, [0, 2])).toBe(2);
  });
});

describe('clampTime', () => {
  it('limits to the range and maps NaN to the start', () => {
    expect(clampTime(-1, [0, 3])).toBe(0);
    expect(clampTime(4, [0, 3])).toBe(3);
    expect(clampTime(1.5, [0, 3])).toBe(1.5);
    expect(clampTime(NaN, [1, 3])).toBe(1);
  });
});

describe('sampleTimes', () => {
  it('spaces samples equally from first to last, both exact', () => {
    const doc = testDocument([testKey('a', 0.1), testKey('b', 0.7), testKey('c', 1.3)]);
    const t = sampleTimes(doc, 4);
    expect(t).toBeInstanceOf(Float64Array);
    expect(Array.from(t)).toEqual([0.1, 0.1 + 0.4, 0.1 + 0.8, 1.3].map((v, i) => (i === 3 ? v : expect.closeTo(v, 14))));
    expect(t[0]).toBe(0.1);
    expect(t[3]).toBe(1.3);
  });
  it('handles small counts and documents', () => {
    expect(Array.from(sampleTimes(testDocument(), 1))).toEqual([0]);
    expect(sampleTimes(testDocument(), 0).length).toBe(0);
    expect(sampleTimes(createDocument(), 5).length).toBe(0);
    expect(Array.from(sampleTimes(testDocument([testKey('a', 3)]), 2))).toEqual([3, 3]);
  });
  it('refuses a bad count', () => {
    expect(() => sampleTimes(testDocument(), -1)).toThrow(RangeError);
    expect(() => sampleTimes(testDocument(), 2.5)).toThrow(/whole number/);
  });
});

describe('distinctTimeLabels', () => {
  it('two decimals when they tell the keyframes apart', () => {
    expect(distinctTimeLabels([0, 4, 8, 11.5])).toEqual(['0.00 s', '4.00 s', '8.00 s', '11.50 s']);
  });
  it('keyframes closer than 0.01 s get the decimals that separate them, both alike', () => {
    expect(distinctTimeLabels([0, 1e-5, 1])).toEqual(['0.00000 s', '0.00001 s', '1.00 s']);
    expect(distinctTimeLabels([2, 2.004, 2.5])).toEqual(['2.000 s', '2.004 s', '2.50 s']);
  });
  it('at most nine decimals, and equal times stay equal', () => {
    expect(distinctTimeLabels([1, 1 + 1e-12])).toEqual(['1.000000000 s', '1.000000000 s']);
    expect(distinctTimeLabels([3, 3])).toEqual(['3.00 s', '3.00 s']);
    expect(distinctTimeLabels([])).toEqual([]);
  });
});
