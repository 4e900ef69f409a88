/**
 * Holds, per-keyframe eases and the speed limit (timing.ts, speedLimit.ts): the warp is
 * monotone, a hold keeps every component of the camera constant, the limit is never
 * exceeded (sampled at 8× the frame rate), eases arrive and leave at rest, and none of it
 * moves the path.
 */
import { describe, expect, it } from 'vitest';
import { SAMPLE_STRIDE } from '../core/index';
import type { Keyframe, Method, Timing } from '../model/document';
import { looking, testKey } from '../model/testing';
import { buildTimeWarp, evenTimes, samplePlayback } from './timing';
import { SPEED_LIMIT_HEADROOM } from './speedLimit';
import { loadTestCore, sceneDocument, testSettings } from './testing';

const core = loadTestCore();

/** Four keys with a zoom and a turn, 0–8 s. */
const tour: Keyframe[] = [
  testKey('a', 0, looking([0, 1, 5], [0, 0, 0])),
  testKey('b', 2, { ...looking([3, 0.5, 0.2], [2.8, 0.4, 0]), fov: 35 }),
  testKey('c', 5, looking([40, 30, 60], [0, 0, 0])),
  testKey('d', 8, looking([-2, 3, 1], [-1, 0, 0])),
];

/** `keys` with holds, eases and strengths spread over them. */
function shaped(keys: readonly Keyframe[]): Keyframe[] {
  return keys.map((k, i) => {
    if (i === 0) return { ...k, hold: 0.5, easeOut: 0.6 };
    if (i === 1) return { ...k, hold: 1.25, easeIn: 1 };
    if (i === keys.length - 1) return { ...k, easeIn: 0.4, hold: 0.75 };
    return { ...k, easeOut: 0.3 };
  });
}

const paths: { name: string; keys: Keyframe[]; method: Method }[] = [
  { name: 'tour, OptFlowCam', keys: tour, method: 'optflowcam' },
  { name: 'tour, linear', keys: tour, method: 'linear' },
  { name: 'solar, OptFlowCam', keys: sceneDocument('solar').keyframes, method: 'optflowcam' },
  { name: 'deep zoom, OptFlowCam', keys: sceneDocument('deep-zoom').keyframes, method: 'optflowcam' },
];
const timings: Timing[] = [{ mode: 'keyframes' }, { mode: 'constant-speed' }];
const cases = paths.flatMap((p) => timings.map((t) => ({ ...p, timing: t, label: `${p.name}, ${t.mode}` })));

const OVERSAMPLING = 8;

/** Perceived speed per playback second at 8× the frame rate (the core's central differences). */
function speedsAt8x(keys: Keyframe[], method: Method, timing: Timing): { us: Float64Array; speeds: Float64Array; warp: ReturnType<typeof buildTimeWarp> } {
  const settings = testSettings({ method }, timing);
  const warp = buildTimeWarp(core, keys, settings);
  const count = Math.ceil((warp.end - warp.start) * settings.fps * OVERSAMPLING) + 1;
  const us = evenTimes(warp.start, warp.end, count);
  return { us, speeds: core.imageFlowSpeed(samplePlayback(core, keys, settings, warp, us)), warp };
}

describe('holds and eases', () => {
  it.each(cases)('$label: monotone, holds shift later keys, the ends exact', ({ keys, method, timing }) => {
    const k = shaped(keys);
    const settings = testSettings({ method }, timing);
    const warp = buildTimeWarp(core, k, settings);
    const holds = k.reduce((s, x) => s + (x.hold ?? 0), 0);
    const plain = buildTimeWarp(core, keys, settings);
    expect(warp.end - warp.start).toBeCloseTo(plain.end - plain.start + holds, 9);
    const ts = warp.pathTimes(evenTimes(warp.start - 1, warp.end + 1, 40001));
    for (let i = 1; i < ts.length; i++) expect(ts[i]! >= ts[i - 1]!, `monotone at ${i}: ${ts[i - 1]} then ${ts[i]}`).toBe(true);
    expect(warp.pathTime(warp.start)).toBe(k[0]!.time);
    expect(warp.pathTime(warp.end)).toBe(k[k.length - 1]!.time);
    for (let i = 1; i < k.length; i++) expect(warp.playbackTimeOfKey(i)).toBeGreaterThanOrEqual(warp.leaveTimeOfKey(i - 1));
    k.forEach((key, i) => expect(warp.pathTime(warp.playbackTimeOfKey(i)), `arrival at ${i}`).toBeCloseTo(key.time, 9));
  });

  it.each(cases)('$label: a hold keeps every component of the camera constant', ({ keys, method, timing }) => {
    const k = shaped(keys);
    const settings = testSettings({ method }, timing);
    const warp = buildTimeWarp(core, k, settings);
    k.forEach((key, i) => {
      if (!key.hold) return;
      const [a, b] = [warp.playbackTimeOfKey(i), warp.leaveTimeOfKey(i)];
      expect(b - a).toBeCloseTo(key.hold, 12);
      const us = evenTimes(a, b, 101);
      const samples = samplePlayback(core, k, settings, warp, us);
      for (let j = 1; j < us.length; j++) {
        for (let c = 1; c < SAMPLE_STRIDE; c++) {
          expect(samples[j * SAMPLE_STRIDE + c], `key ${i}, step ${j}, component ${c}`).toBe(samples[c]);
        }
      }
    });
  });

  it('keyframe timing with holds only: each key arrives at its time plus the holds before it', () => {
    const k = tour.map((key, i) => (i === 1 ? { ...key, hold: 1.5 } : i === 2 ? { ...key, hold: 0.25 } : key));
    const warp = buildTimeWarp(null, k, testSettings());
    expect(k.map((_, i) => warp.playbackTimeOfKey(i))).toEqual([0, 2, 6.5, 9.75]);
    expect(warp.end).toBe(9.75);
    expect(warp.pathTime(3)).toBe(2);
    expect(warp.pathTime(4.5)).toBeCloseTo(3, 12); // b leaves at 3.5 s, then 1 s into the run from b (2 s) to c (5 s)
    expect(k.map((_, i) => warp.retimable(i))).toEqual([true, true, true, true]);
  });

  it('an ease in arrives at rest and an ease out leaves from rest, at an inner keyframe too', () => {
    const k = tour.map((key, i) => (i === 2 ? { ...key, easeIn: 1, easeOut: 0.5 } : key));
    const settings = testSettings();
    const { us, speeds, warp } = speedsAt8x(k, 'optflowcam', settings.timing);
    const arrive = warp.playbackTimeOfKey(2);
    const near = (u: number) => speeds[Math.round(((u - warp.start) / (warp.end - warp.start)) * (us.length - 1))]!;
    const cruise = Math.max(...speeds);
    expect(near(arrive - 0.02) / cruise).toBeLessThan(0.01);
    expect(near(arrive + 0.02) / cruise).toBeLessThan(0.01);
    expect(near(arrive - 2.5) / cruise).toBeGreaterThan(0.05); // mid-run: the full-strength ease in slows the whole approach
    // The eased key's neighbours are rest points of their runs, so they still arrive on time.
    expect(warp.playbackTimeOfKey(2)).toBe(5);
    expect(warp.retimable(1)).toBe(false);
    expect(warp.retimable(2)).toBe(true);
  });

  it('never changes the path: every shaped sample lies on the unwarped path', () => {
    const k = shaped(tour);
    const settings = testSettings({}, { mode: 'constant-speed', maxSpeed: 0.4 });
    const warp = buildTimeWarp(core, k, settings);
    const shapedSamples = samplePlayback(core, k, settings, warp, evenTimes(warp.start, warp.end, 200));
    const dense = core.sampleUniform(tour, settings, 40001);
    const eye = (s: Float64Array, i: number) => [s[i * SAMPLE_STRIDE + 1]!, s[i * SAMPLE_STRIDE + 2]!, s[i * SAMPLE_STRIDE + 3]!];
    let step = 0;
    for (let j = 1; j < 40001; j++) step = Math.max(step, Math.hypot(...eye(dense, j).map((c, n) => c - eye(dense, j - 1)[n]!)));
    for (let i = 0; i < 200; i++) {
      let nearest = Infinity;
      const e = eye(shapedSamples, i);
      for (let j = 0; j < 40001; j++) nearest = Math.min(nearest, Math.hypot(...eye(dense, j).map((c, n) => c - e[n]!)));
      expect(nearest, `sample ${i}`).toBeLessThanOrEqual(step);
    }
  });
});

describe('the speed limit', () => {
  it.each(cases)('$label: never exceeded at 8× the frame rate, binds where the path was faster, the shot gets longer', ({ keys, method, timing }) => {
    for (const k of [keys, shaped(keys)]) {
      const free = speedsAt8x(k, method, timing);
      const peak = Math.max(...free.speeds);
      const maxSpeed = 0.5 * peak;
      const limited = speedsAt8x(k, method, { ...timing, maxSpeed });
      const worst = Math.max(...limited.speeds);
      const { limit } = limited.warp;
      console.log(`${method} ${timing.mode}${k === keys ? '' : ' shaped'}: peak ${peak.toPrecision(4)}, limit ${maxSpeed.toPrecision(4)}, max after ${(worst / maxSpeed).toFixed(4)}× the limit, ${limit!.extension.toFixed(3)} s longer (of ${(free.warp.end - free.warp.start).toFixed(2)} s)`);
      expect(worst, `max ${worst} vs limit ${maxSpeed}`).toBeLessThanOrEqual(maxSpeed);
      // Where it binds the speed is near the limit (not needlessly slow).
      expect(worst).toBeGreaterThan(0.97 * SPEED_LIMIT_HEADROOM * maxSpeed);
      expect(limit!.extension).toBeGreaterThan(0);
      expect(limited.warp.end - limited.warp.start).toBeCloseTo(free.warp.end - free.warp.start + limit!.extension, 9);
      expect(limit!.bound.length).toBeGreaterThan(0);
      const ts = limited.warp.pathTimes(limited.us);
      for (let i = 1; i < ts.length; i++) expect(ts[i]! >= ts[i - 1]!).toBe(true);
    }
  });

  it('a limit above the path\'s peak speed changes nothing', () => {
    const free = speedsAt8x(tour, 'optflowcam', { mode: 'keyframes' });
    const high = buildTimeWarp(core, tour, testSettings({}, { maxSpeed: 10 * Math.max(...free.speeds) }));
    expect(high.limit).toEqual({ maxSpeed: 10 * Math.max(...free.speeds), extension: 0, bound: [] });
    expect(high.end).toBe(free.warp.end);
    for (const u of [0.3, 2.5, 7.9]) expect(high.pathTime(u)).toBeCloseTo(u, 12);
  });
});
