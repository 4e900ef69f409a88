import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { loadCoreSync, SAMPLE_STRIDE } from '../core/index';
import { eyeOf } from '../model/document';
import { testDocument } from '../model/testing';
import { orbitShot } from './orbitShot';
import { appendPaced, appendTour, framingView, meanSpeed } from './flyTo';
import type { CameraDocument, Vec3 } from '../model/schema';

const core = loadCoreSync(readFileSync(join(__dirname, '..', 'core', 'pkg', 'optflowcam_core_bg.wasm')));
const empty: CameraDocument = { ...testDocument(), keyframes: [] };
const center: Vec3 = [1, 0.5, -2];
const base = { center, eye: [1, 2.5, 3] as Vec3, turns: 1, direction: 1 as const, zoom: 1, duration: 12, fov: 50 };

/** Eye distance from the centre of every sample of `doc`'s path (sampled densely through the core). */
function sampledDistances(doc: CameraDocument): number[] {
  const samples = core.sampleUniform(doc.keyframes, doc.settings, 600);
  const out: number[] = [];
  for (let i = 0; i < samples.length; i += SAMPLE_STRIDE) out.push(Math.hypot(samples[i + 1]! - center[0], samples[i + 2]! - center[1], samples[i + 3]! - center[2]));
  return out;
}

describe('New shot: Orbit and Spiral', () => {
  it('one full turn is a closed loop of ordinary keyframes on the circle, sampled within the tolerance', () => {
    const shot = orbitShot(core, empty, base);
    expect(shot.closing).toBe(3);
    expect(shot.document.settings.loop).toEqual({ closing: 3 });
    expect(shot.keyCount).toBe(4);
    expect(shot.document.keyframes.map((k) => [k.time, k.origin, k.fov])).toEqual([[0, 'user', 50], [3, 'user', 50], [6, 'user', 50], [9, 'user', 50]]);
    const r = Math.hypot(0, 2, 5);
    for (const d of sampledDistances(shot.document)) expect(Math.abs(d / r - 1)).toBeLessThan(1e-3);
    expect(shot.deviation).toBeLessThan(1e-12);
  });

  it('a spiral zooms by its factor, geometric in the keyframes, and is open', () => {
    const shot = orbitShot(core, empty, { ...base, turns: 1.5, zoom: 1e-6 });
    expect(shot.closing).toBeNull();
    expect(shot.document.settings.loop).toBeUndefined();
    const keys = shot.document.keyframes;
    const d = keys.map((k) => Math.hypot(...k.eyeOffset));
    expect(d[d.length - 1]! / d[0]!).toBeCloseTo(1e-6, 15);
    const ratios = d.slice(1).map((x, i) => x / d[i]!);
    for (const q of ratios) expect(q / ratios[0]!).toBeCloseTo(1, 9);
    // Even perceived speed: the image-flow speed varies little across the interior samples.
    const times = Float64Array.from({ length: 101 }, (_, i) => 2 + (8 * i) / 100);
    const speeds = core.imageFlowSpeed(core.samplePath(keys, shot.document.settings, times));
    const [lo, hi] = [Math.min(...speeds), Math.max(...speeds)];
    expect(hi / lo).toBeLessThan(1.01);
  });

  it('refuses a distance factor beyond 1e12 with a clear message', () => {
    expect(() => orbitShot(core, empty, { ...base, zoom: 1e13 })).toThrow(/distance factor must be between 1e-12 and 1e12/);
  });
});

describe('New shot: Fly to and Tour', () => {
  const start = { eye: [0, 1, 6] as Vec3, poi: [0, 0, 0] as Vec3, up: [0, 1, 0] as Vec3, fov: 50 };

  it('frames a sphere from the last view direction, filling the narrower field of view', () => {
    const v = framingView({ center: [3, 0, 0], radius: 1 }, start, 16 / 9);
    const d = Math.hypot(v.eye[0] - 3, v.eye[1], v.eye[2]);
    expect(d).toBeCloseTo(1.2 / Math.sin((25 * Math.PI) / 180), 12);
    expect(v.poi).toEqual([3, 0, 0]);
  });

  it('appends a keyframe whose segment runs at the fly-to speed', () => {
    const doc = testDocument();
    const view = framingView({ center: [3, 0, 0], radius: 0.5 }, start, doc.settings.aspect);
    const step = appendPaced(core, doc, view, 0.4, start);
    expect(step.document.keyframes).toHaveLength(4);
    expect(step.speed / 0.4).toBeCloseTo(1, 5);
    expect(step.document.keyframes[3]!.time).toBeCloseTo(5 + step.seconds, 12);
    // Twice the speed, about half the time.
    const fast = appendPaced(core, doc, view, 0.8, start);
    expect(fast.seconds / step.seconds).toBeGreaterThan(0.4);
    expect(fast.seconds / step.seconds).toBeLessThan(0.6);
    expect(meanSpeed(core, doc.keyframes, doc.settings)).toBeGreaterThan(0);
  });

  it('a tour on an empty document starts at the current view and paces every segment', () => {
    const targets = [{ center: [2, 0, 0] as Vec3, radius: 0.5 }, { center: [0, 0, -3] as Vec3, radius: null }, { center: [-2, 1, 0] as Vec3, radius: 1 }];
    const tour = appendTour(core, empty, targets, 0.5, start);
    const keys = tour.document.keyframes;
    expect(keys).toHaveLength(4);
    expect(eyeOf(keys[0]!)).toEqual(start.eye);
    expect(keys.map((k) => k.poi)).toEqual([[0, 0, 0], ...targets.map((t) => t.center)]);
    for (let i = 1; i < keys.length; i++) {
      const prefix = keys.slice(0, i + 1);
      const table = core.path(prefix, tour.document.settings);
      const { times, lengths } = table.arcLengthTable();
      table.free();
      const seg = lengths[lengths.length - 1]! - lengths[times.indexOf(prefix[i - 1]!.time)]!;
      expect(seg / (keys[i]!.time - keys[i - 1]!.time) / 0.5).toBeCloseTo(1, 4);
    }
  });
});
