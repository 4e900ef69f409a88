import { describe, expect, it } from 'vitest';
import { SAMPLE, SAMPLE_STRIDE } from '../core/index';
import { eyeOf, type DocumentSettings, type Keyframe, type Method, type Timing } from '../model/document';
import { easedEnds, looking, testKey } from '../model/testing';
import { inverseSmootherstep, smootherstep, smootherstepSlope } from './ease';
import { buildTimeWarp, evenTimes, samplePlayback, type TimeWarp } from './timing';
import { fig10Keys, loadTestCore, sceneDocument, testSettings } from './testing';

const core = loadTestCore();

/** A three-key path with a zoom and a turn, 0–6 s. */
const turnKeys: Keyframe[] = [
  testKey('a', 0, looking([0, 1, 5], [0, 0, 0])),
  testKey('b', 2, { ...looking([3, 0.5, 0.2], [2.8, 0.4, 0]), fov: 35 }),
  testKey('c', 6, looking([40, 30, 60], [0, 0, 0])),
];

interface Case { name: string; keys: Keyframe[]; method: Method }
const cases: Case[] = [
  { name: 'three keys, OptFlowCam', keys: turnKeys, method: 'optflowcam' },
  { name: 'three keys, linear', keys: turnKeys, method: 'linear' },
  { name: 'Fig. 10, OptFlowCam', keys: fig10Keys(), method: 'optflowcam' },
  { name: 'Fig. 10, transformation', keys: fig10Keys(), method: 'transformation' },
  { name: 'deep zoom, OptFlowCam', keys: sceneDocument('deep-zoom').keyframes, method: 'optflowcam' },
  { name: 'solar, OptFlowCam', keys: sceneDocument('solar').keyframes, method: 'optflowcam' },
  { name: 'solar, Euclidean Catmull-Rom', keys: sceneDocument('solar').keyframes, method: 'euclidean-catmull-rom' },
];

const PLAYBACK_STEPS = 2000;
/** Half-width of the speed measurement, as a fraction of one playback step… */
const DIFFERENCE_FRACTION = 0.2;
/** …made smaller where that would span more than this fraction of the path's duration. */
const MAX_PATH_SPAN = 1 / 8192;

/**
 * Perceived speed at `count` equal playback steps, per playback second, measured
 * by finite differences of samples at u − h, u, u + h around each step: the
 * length of the two chords / 2h. h is DIFFERENCE_FRACTION of a step, smaller
 * where the path is slow in path time so the stencil spans at most MAX_PATH_SPAN
 * of the path: a chord across a long, bent stretch is shorter than the path,
 * whatever the timing. (A much smaller h would measure rounding instead: at the
 * deep zoom one step moves the POI by ~1e-13 at coordinates ~0.5.) Stencils that
 * straddle a keyframe, where the linear method's path has a corner, give NaN.
 */
function playbackSpeeds(keys: Keyframe[], settings: DocumentSettings, warp: TimeWarp, count = PLAYBACK_STEPS + 1): { us: Float64Array; speeds: Float64Array } {
  const us = evenTimes(warp.start, warp.end, count);
  const duration = warp.end - warp.start;
  const h0 = (DIFFERENCE_FRACTION * duration) / (count - 1);
  const h = us.map((u) => {
    const span = warp.pathTime(u + h0) - warp.pathTime(u - h0);
    return span > MAX_PATH_SPAN * duration ? (h0 * MAX_PATH_SPAN * duration) / span : h0;
  });
  // Per step: u − h, u, u, u + h. The core's difference at the first u spans (u − h, u), at the second (u, u + h).
  const stencils = new Float64Array(4 * count);
  us.forEach((u, i) => stencils.set([u - h[i]!, u, u, u + h[i]!], 4 * i));
  // samplePlayback clamps u ± h to the path's ends; the first and last steps are ignored below.
  const all = core.imageFlowSpeed(samplePlayback(core, keys, settings, warp, stencils));
  const pathTimes = warp.pathTimes(stencils);
  const straddles = (i: number) => keys.some((k) => k.time > pathTimes[4 * i]! && k.time < pathTimes[4 * i + 3]! && k.time !== pathTimes[4 * i + 1]);
  return { us, speeds: us.map((_, i) => (straddles(i) ? NaN : 0.5 * (all[4 * i + 1]! + all[4 * i + 2]!))) };
}

/** Min, max and mean of values[from..to), NaN entries skipped. */
function relativeSpread(values: ArrayLike<number>, from: number, to: number): { min: number; max: number; mean: number } {
  let min = Infinity;
  let max = 0;
  let sum = 0;
  let count = 0;
  for (let i = from; i < to; i++) {
    const v = values[i]!;
    if (Number.isNaN(v)) continue;
    min = Math.min(min, v);
    max = Math.max(max, v);
    sum += v;
    count++;
  }
  return { min, max, mean: sum / count };
}

function camera(samples: Float64Array, i: number): { eye: number[]; poi: number[] } {
  const o = i * SAMPLE_STRIDE;
  return { eye: Array.from(samples.subarray(o + SAMPLE.eye, o + SAMPLE.eye + 3)), poi: Array.from(samples.subarray(o + SAMPLE.poi, o + SAMPLE.poi + 3)) };
}

const distance = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);

describe('ease', () => {
  it('smootherstep is exact at the ends, symmetric, increasing, and inverted to within rounding', () => {
    expect([smootherstep(0), smootherstep(1), smootherstep(-3), smootherstep(2)]).toEqual([0, 1, 0, 1]);
    let previous = 0;
    for (let i = 1; i <= 1000; i++) {
      const x = i / 1000;
      const y = smootherstep(x);
      expect(y, `increasing at ${x}`).toBeGreaterThan(previous);
      expect(smootherstep(1 - x) + y).toBeCloseTo(1, 14);
      expect(Math.abs(smootherstep(inverseSmootherstep(y)) - y), `inverse at ${x}`).toBeLessThanOrEqual(16 * Number.EPSILON);
      previous = y;
    }
    expect(smootherstepSlope(0.5)).toBeCloseTo(1.875, 14);
  });
});

describe('buildTimeWarp: keyframe timing without easing', () => {
  it('is the exact identity', () => {
    const warp = buildTimeWarp(core, turnKeys, testSettings());
    expect(warp.identity).toBe(true);
    for (const u of [0, 0.1, 1 / 3, 2, 5.999999, 6]) expect(warp.pathTime(u)).toBe(u);
    const us = new Float64Array([0, 0.3, 4.4, 6]);
    const ts = warp.pathTimes(us);
    expect(Array.from(ts)).toEqual(Array.from(us));
    expect(ts).not.toBe(us);
    expect(turnKeys.map((_, i) => warp.playbackTimeOfKey(i))).toEqual([0, 2, 6]);
  });
  it('refuses a keyframe index out of range', () => {
    const warp = buildTimeWarp(core, turnKeys, testSettings());
    expect(() => warp.playbackTimeOfKey(3)).toThrow(/index 3 is out of range; there are 3 keyframes/);
  });
});

describe('buildTimeWarp: constant perceived speed', () => {
  it.each(cases)('$name: the speed is constant within 1% and equals length / duration', ({ keys, method }) => {
    const settings = testSettings({ method }, { mode: 'constant-speed' });
    const warp = buildTimeWarp(core, keys, settings);
    const { speeds } = playbackSpeeds(keys, settings, warp);
    const { min, max, mean } = relativeSpread(speeds, 1, speeds.length - 1);
    const expected = warp.metricLength / (warp.end - warp.start);
    const before = relativeSpread(playbackSpeeds(keys, testSettings({ method }), buildTimeWarp(core, keys, testSettings({ method }))).speeds, 1, PLAYBACK_STEPS);
    console.log(`${method} ${keys.length} keys: speed max/min ${(max / min).toFixed(5)} after retiming (was ${(before.max / before.min).toPrecision(4)}); mean/expected ${(mean / expected).toFixed(5)}`);
    expect(max / mean - 1, `max ${max} vs mean ${mean}`).toBeLessThan(0.01);
    expect(1 - min / mean, `min ${min} vs mean ${mean}`).toBeLessThan(0.01);
    expect(Math.abs(mean / expected - 1), `mean ${mean} vs length/duration ${expected}`).toBeLessThan(0.01);
  });

  it.each(cases)('$name: keyframes are hit at their new playback times, both ends exact, monotonic', ({ keys, method }) => {
    const settings = testSettings({ method }, { mode: 'constant-speed' });
    const warp = buildTimeWarp(core, keys, settings);
    const landed = keys.map((_, i) => warp.playbackTimeOfKey(i));
    expect(landed[0]).toBe(keys[0]!.time);
    expect(landed[landed.length - 1]).toBe(keys[keys.length - 1]!.time);
    expect(warp.pathTime(warp.start)).toBe(warp.start);
    expect(warp.pathTime(warp.end)).toBe(warp.end);
    const samples = samplePlayback(core, keys, settings, warp, Float64Array.from(landed));
    keys.forEach((k, i) => {
      const scale = distance(eyeOf(k), k.poi); // the view's own scale, so the check means the same at every zoom
      const { eye, poi } = camera(samples, i);
      expect(distance(eye, eyeOf(k)) / scale, `key ${i} eye at playback ${landed[i]} s`).toBeLessThan(1e-9);
      expect(distance(poi, k.poi) / scale, `key ${i} poi`).toBeLessThan(1e-9);
    });
    const ts = warp.pathTimes(evenTimes(warp.start, warp.end, 20001));
    for (let i = 1; i < ts.length; i++) expect(ts[i]! >= ts[i - 1]!, `monotonic at ${i}: ${ts[i - 1]} then ${ts[i]}`).toBe(true);
    for (let i = 1; i < landed.length; i++) expect(landed[i]!).toBeGreaterThan(landed[i - 1]!);
  });

  it('survives a zero-speed stretch (two identical consecutive keyframes) without NaN', () => {
    const still = looking([0, 1, 5], [0, 0, 0]);
    const keys = [testKey('a', 0, still), testKey('b', 2, still), testKey('c', 5, looking([6, 2, 1], [5, 0, 0]))];
    const settings = testSettings({ method: 'linear' }, { mode: 'constant-speed' });
    const warp = buildTimeWarp(core, keys, settings);
    const ts = warp.pathTimes(evenTimes(0, 5, 5001));
    expect(ts.every(Number.isFinite)).toBe(true);
    for (let i = 1; i < ts.length; i++) expect(ts[i]! >= ts[i - 1]!).toBe(true);
    // Standing still takes no playback time: a and b land together at the start.
    expect([warp.playbackTimeOfKey(0), warp.playbackTimeOfKey(1), warp.playbackTimeOfKey(2)]).toEqual([0, 0, 5]);
    expect(warp.pathTime(0)).toBe(0);
    expect(warp.pathTime(1e-9)).toBeGreaterThanOrEqual(2);
    const samples = samplePlayback(core, keys, settings, warp, new Float64Array([warp.playbackTimeOfKey(1)]));
    camera(samples, 0).eye.forEach((c, i) => expect(c).toBeCloseTo(eyeOf(still)[i]!, 12));
    const { speeds } = playbackSpeeds(keys, settings, warp);
    const { min, max } = relativeSpread(speeds, 1, speeds.length - 1);
    expect(max / min).toBeLessThan(1.01);
  });

  it('falls back to keyframe timing for a path that does not move, and for a single keyframe', () => {
    const keys = [testKey('a', 0), testKey('b', 3, { eyeOffset: [0, 1, 5] })];
    const still = buildTimeWarp(core, keys, testSettings({}, { mode: 'constant-speed' }));
    expect(still.timing).toEqual({ mode: 'keyframes' });
    expect(still.pathTime(1.5)).toBe(1.5);
    const one = buildTimeWarp(core, easedEnds([testKey('a', 4)]), testSettings({}, { mode: 'constant-speed' }));
    expect([one.start, one.end, one.pathTime(4), one.playbackTimeOfKey(0)]).toEqual([4, 4, 4, 4]);
  });
});

describe('buildTimeWarp: ease in/out (the first key eases out, the last in)', () => {
  const timings: Timing[] = [{ mode: 'keyframes' }, { mode: 'constant-speed' }];
  const easedKeys = easedEnds(turnKeys);

  it.each(timings)('$mode + in-out: only the timing changes, never the path', (timing) => {
    const settings = testSettings({}, timing);
    const warp = buildTimeWarp(core, easedKeys, settings);
    const easedCount = 121;
    const eased = samplePlayback(core, easedKeys, settings, warp, evenTimes(0, 6, easedCount));
    const denseCount = 20001;
    const dense = core.sampleUniform(turnKeys, settings, denseCount);
    const eyeGap = (a: Float64Array, i: number, b: Float64Array, j: number) =>
      Math.hypot(a[i * SAMPLE_STRIDE + 1]! - b[j * SAMPLE_STRIDE + 1]!, a[i * SAMPLE_STRIDE + 2]! - b[j * SAMPLE_STRIDE + 2]!, a[i * SAMPLE_STRIDE + 3]! - b[j * SAMPLE_STRIDE + 3]!);
    let maxStep = 0;
    for (let j = 1; j < denseCount; j++) maxStep = Math.max(maxStep, eyeGap(dense, j, dense, j - 1));
    for (let i = 0; i < easedCount; i++) {
      let nearest = Infinity;
      for (let j = 0; j < denseCount; j++) nearest = Math.min(nearest, eyeGap(eased, i, dense, j));
      expect(nearest, `eased sample ${i} lies on the unwarped path (dense step ${maxStep})`).toBeLessThanOrEqual(maxStep);
    }
    // …and it is not the unwarped timing: at 0.1 s the eased camera is still near the start.
    const atTenth = 0.1 / 6;
    expect(eyeGap(eased, Math.round(atTenth * (easedCount - 1)), dense, Math.round(atTenth * (denseCount - 1)))).toBeGreaterThan(10 * maxStep);
  });

  it('keyframes + in-out is smootherstep of the normalised time, ends exact, keys hit', () => {
    const warp = buildTimeWarp(core, easedKeys, testSettings());
    for (const x of [0.1, 0.25, 0.5, 0.9]) expect(warp.pathTime(6 * x)).toBeCloseTo(6 * smootherstep(x), 12);
    expect([warp.pathTime(0), warp.pathTime(6), warp.pathTime(-1), warp.pathTime(7)]).toEqual([0, 6, 0, 6]);
    turnKeys.forEach((k, i) => expect(warp.pathTime(warp.playbackTimeOfKey(i))).toBeCloseTo(k.time, 12));
  });

  it('constant speed + in-out: the speed follows the ease slope, L/duration · e′(x)', () => {
    const settings = testSettings({}, { mode: 'constant-speed' });
    const warp = buildTimeWarp(core, easedKeys, settings);
    const { us, speeds } = playbackSpeeds(easedKeys, settings, warp);
    const cruise = warp.metricLength / 6;
    let worst = 0;
    for (let i = 0; i < us.length; i++) {
      const x = us[i]! / 6;
      if (x < 0.05 || x > 0.95 || Number.isNaN(speeds[i]!)) continue; // the ease slope vanishes at the ends; NaN: across a keyframe
      worst = Math.max(worst, Math.abs(speeds[i]! / (cruise * smootherstepSlope(x)) - 1));
    }
    expect(worst).toBeLessThan(0.01);
  });
});
