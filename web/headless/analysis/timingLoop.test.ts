/**
 * Timing on a loop (settings.loop, timing.ts): the run-based warp has one more rest point,
 * the closing point at the loop end (keyframe 0 again, with keyframe 0's ease-in), while
 * keyframe 0's hold and ease-out act at the start. Monotone, the hold keeps the camera
 * constant, both ends exact, the seam continuous; a loop without holds or eases is the
 * identity over [first key, loop end].
 */
import { describe, expect, it } from 'vitest';
import { SAMPLE_STRIDE } from '../core/index';
import type { DocumentSettings, Keyframe, Timing } from '../model/document';
import { looking, testDocument, testKey } from '../model/testing';
import { framesAt, pathEnd } from '../model/time';
import { smootherstep } from './ease';
import { buildTimeWarp, evenTimes, isIdentityTiming, samplePlayback } from './timing';
import { loadTestCore, testSettings } from './testing';

const core = loadTestCore();

/** Three keys around a point, 0–4 s, closed back to the first in 2 s (loop end 6 s). */
const ring: Keyframe[] = [
  testKey('a', 0, looking([0, 1, 5], [0, 0, 0])),
  testKey('b', 2, { ...looking([4, 1.5, -2], [0, 0, 0]), fov: 40 }),
  testKey('c', 4, looking([-4, 0.5, -2], [0, 0, 0])),
];
const CLOSING = 2;
const LOOP_END = 6;

function loopSettings(timing: Partial<Timing> = {}): DocumentSettings {
  return { ...testSettings({}, timing), loop: { closing: CLOSING } };
}

/** Key 0 holds 1.5 s at the start and eases out; the seam is reached eased in. */
function heldRing(easeIn = 0.8): Keyframe[] {
  return ring.map((k, i) => (i === 0 ? { ...k, hold: 1.5, easeOut: 0.5, easeIn } : k));
}

const camera = (samples: Float64Array, i: number) => Array.from(samples.subarray(i * SAMPLE_STRIDE + 1, (i + 1) * SAMPLE_STRIDE));

describe('timing on a loop', () => {
  it('without holds or eases: the exact identity over [first key, loop end]', () => {
    const settings = loopSettings();
    expect(isIdentityTiming(ring, settings)).toBe(true);
    const warp = buildTimeWarp(null, ring, settings);
    expect(warp.identity).toBe(true);
    expect([warp.start, warp.end, warp.pathEnd]).toEqual([0, LOOP_END, LOOP_END]);
    for (const u of [0, 0.1, 3.3, 5.999, 6]) expect(warp.pathTime(u)).toBe(u);
  });

  it("key 0's ease-in counts only on a loop; an open path's last ease-out never counts", () => {
    const eased = ring.map((k, i) => (i === 0 ? { ...k, easeIn: 1 } : i === 2 ? { ...k, easeOut: 1 } : k));
    expect(isIdentityTiming(eased, testSettings())).toBe(true);
    expect(isIdentityTiming(eased, loopSettings())).toBe(false);
  });

  it('the version-2 global ease (key 0 eases out and in) is smootherstep over the whole loop, bit for bit', () => {
    const keys = ring.map((k, i) => (i === 0 ? { ...k, easeOut: 1, easeIn: 1 } : k));
    const warp = buildTimeWarp(null, keys, loopSettings());
    expect([warp.start, warp.end]).toEqual([0, LOOP_END]);
    for (const u of evenTimes(0, LOOP_END, 97)) expect(warp.pathTime(u)).toBe(u >= LOOP_END ? LOOP_END : LOOP_END * smootherstep(u / LOOP_END));
  });

  it.each<Timing['mode']>(['keyframes', 'constant-speed'])('%s: hold on key 0 and an ease-in at the seam: monotone, ends exact, hold constant, seam continuous', (mode) => {
    const keys = heldRing();
    const settings = loopSettings({ mode });
    const warp = buildTimeWarp(core, keys, settings);
    // Playback: the hold at the start, then the loop to its end.
    expect(warp.start).toBe(0);
    expect(warp.end).toBeCloseTo(LOOP_END + 1.5, 12);
    expect(warp.pathEnd).toBe(LOOP_END);
    expect(warp.pathTime(warp.start)).toBe(0);
    expect(warp.pathTime(warp.end)).toBe(LOOP_END);
    expect(warp.pathTime(warp.end + 1)).toBe(LOOP_END);
    expect(warp.playbackTimeOfKey(0)).toBe(0);
    expect(warp.leaveTimeOfKey(0)).toBe(1.5);
    const ts = warp.pathTimes(evenTimes(warp.start - 1, warp.end + 1, 20001));
    for (let i = 1; i < ts.length; i++) expect(ts[i]! >= ts[i - 1]!, `monotone at ${i}`).toBe(true);
    keys.forEach((k, i) => expect(warp.pathTime(warp.playbackTimeOfKey(i)), `arrival at ${i}`).toBeCloseTo(k.time, 9));

    // The hold: every component of the camera constant for 1.5 s.
    const held = samplePlayback(core, keys, settings, warp, evenTimes(0, 1.5, 61));
    for (let j = 1; j < 61; j++) expect(camera(held, j), `held step ${j}`).toEqual(camera(held, 0));

    // The seam: the loop end is keyframe 0 again, reached at rest (ease in) and left at rest (ease out).
    const dt = 1e-3;
    const around = samplePlayback(core, keys, settings, warp, Float64Array.from([warp.end - 2 * dt, warp.end - dt, warp.end, 0, 1.5, 1.5 + dt, 1.5 + 2 * dt]));
    const end = camera(around, 2);
    camera(around, 3).forEach((c, n) => expect(end[n]!, `component ${n} at the loop end`).toBeCloseTo(c, 9));
    const speeds = core.imageFlowSpeed(around);
    const cruise = Math.max(...core.imageFlowSpeed(samplePlayback(core, keys, settings, warp, evenTimes(1.5, warp.end, 400))));
    expect(speeds[1]! / cruise, 'arriving at the seam').toBeLessThan(0.02);
    expect(speeds[5]! / cruise, 'leaving key 0 after its hold').toBeLessThan(0.02);
  });

  it('without an ease-in the seam is crossed at speed; frames stop one step before the loop end', () => {
    const keys = heldRing(0);
    const settings = loopSettings();
    const warp = buildTimeWarp(null, keys, settings);
    expect(warp.end).toBe(LOOP_END + 1.5);
    // Key 0 rests (hold, ease-out); b and c are inside the one run to the loop end, which is not eased.
    expect(warp.retimable(1)).toBe(false);
    const doc = { ...testDocument(keys), settings };
    expect(pathEnd(doc.keyframes, doc.settings)).toBe(LOOP_END);
    // 7.5 s at 30 fps: frames 0 … 224; frame 225 (7.5 s) would show key 0 again.
    expect(framesAt(doc, 30)).toBe(225);
    expect(framesAt(doc, 30, warp.end - warp.start)).toBe(225);
  });

  it.each<Timing['mode']>(['keyframes', 'constant-speed'])('%s with a speed limit on the held, eased loop: never exceeded at 8× the frame rate, the closing segment too', (mode) => {
    const keys = heldRing();
    const free = buildTimeWarp(core, keys, loopSettings({ mode }));
    const at8x = (warp: typeof free, settings: DocumentSettings) => {
      const us = evenTimes(warp.start, warp.end, Math.ceil((warp.end - warp.start) * 30 * 8) + 1);
      return { us, speeds: core.imageFlowSpeed(samplePlayback(core, keys, settings, warp, us)) };
    };
    const maxSpeed = 0.5 * Math.max(...at8x(free, loopSettings({ mode })).speeds);
    const settings = loopSettings({ mode, maxSpeed });
    const warp = buildTimeWarp(core, keys, settings);
    const { us, speeds } = at8x(warp, settings);
    expect(Math.max(...speeds)).toBeLessThanOrEqual(maxSpeed);
    expect(warp.limit!.extension).toBeGreaterThan(0);
    expect(warp.end).toBeCloseTo(free.end + warp.limit!.extension, 9);
    expect(warp.pathTime(warp.end)).toBe(LOOP_END);
    // The closing segment (path times past the last keyframe) is played, slower where it was fast.
    const ts = warp.pathTimes(us);
    for (let i = 1; i < ts.length; i++) expect(ts[i]! >= ts[i - 1]!).toBe(true);
    expect(ts.some((t) => t > 4 && t < LOOP_END)).toBe(true);
    // Still held at the start.
    expect(warp.leaveTimeOfKey(0)).toBe(1.5);
  });
});
