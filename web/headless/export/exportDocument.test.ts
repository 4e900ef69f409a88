/**
 * exportDocument honours `settings.timing`: frames are playback times, the path is sampled
 * at the warped path times, so a constant-speed export has constant image-flow speed per
 * frame and keyframes land on the frames of their playback times. Real wasm core.
 */
import { describe, expect, test } from 'vitest';
import { SAMPLE_STRIDE } from '../core/index';
import { createDocument, eyeOf, keyframeFromView, type CameraDocument, type Keyframe, type Timing, type Vec3 } from '../model/document';
import { buildTimeWarp } from '../analysis/timing';
import { loadTestCore, sceneDocument } from '../analysis/testing';
import { easedEnds } from '../model/testing';
import { parseBakedJson, type BakedFrame } from './baked';
import { exportDocument, exportText, frameTimes, samplePlaybackTimes, type PathSampler } from './exportDocument';

const core = loadTestCore();
/** Frames this close to a keyframe's playback time are left out of the speed ratio (see speedRatio). */
const KEY_MARGIN_FRAMES = 4;

/** A three-key path with a zoom and a turn, 0–6 s (as in web/headless/analysis/timing.test.ts). */
function turnDocument(): CameraDocument {
  const key = (id: string, time: number, eye: Vec3, poi: Vec3, fov = 50): Keyframe => ({ id, time, ...keyframeFromView({ eye, poi, up: [0, 1, 0], fov }), origin: 'user' });
  return {
    ...createDocument({ kind: 'none' }),
    keyframes: [key('k1', 0, [0, 1, 5], [0, 0, 0]), key('k2', 2, [3, 0.5, 0.2], [2.8, 0.4, 0], 35), key('k3', 6, [40, 30, 60], [0, 0, 0])],
  };
}

const speedCases: [string, () => CameraDocument][] = [
  ['deep zoom', () => sceneDocument('deep-zoom')],
  ['three keys with a zoom and a turn', turnDocument],
  ['solar', () => sceneDocument('solar')],
];

function withTiming(doc: CameraDocument, timing: Timing): CameraDocument {
  return { ...doc, settings: { ...doc.settings, timing } };
}

function bakedFrames(doc: CameraDocument): BakedFrame[] {
  const parsed = parseBakedJson(exportText(exportDocument(doc, core, 'json')));
  if (!parsed.ok) throw new Error(parsed.message);
  return parsed.path.frames;
}

/**
 * Core samples rebuilt from baked frames (time, eye, POI, quaternion, vfov and the view
 * width s = |poi − eye| / f, f = 1 / (2·tan(hfov/2)), tan(hfov/2) = aspect·tan(vfov/2)).
 */
function samplesOf(frames: readonly BakedFrame[], aspect: number): Float64Array {
  const out = new Float64Array(frames.length * SAMPLE_STRIDE);
  frames.forEach((f, i) => {
    const vfov = (f.vfovDeg * Math.PI) / 180;
    const focal = 1 / (2 * aspect * Math.tan(vfov / 2));
    const d = Math.hypot(f.poi[0] - f.eye[0], f.poi[1] - f.eye[1], f.poi[2] - f.eye[2]);
    out.set([f.time, ...f.eye, ...f.poi, ...f.quaternion, d / focal, vfov], i * SAMPLE_STRIDE);
  });
  return out;
}

/**
 * max/min image-flow speed over the frames. Left out: the first and last frame (one-sided
 * differences) and frames within KEY_MARGIN_FRAMES of a keyframe's playback time `keyTimes`:
 * a path may turn sharply in the metric at and just after a key (a near-hairpin where the
 * spline slows down, e.g. the turn key of the three-key path or the solar close-up key),
 * which constant speed passes in about one frame, and a difference between frames there
 * measures the chord — about half the arc.
 */
function speedRatio(frames: readonly BakedFrame[], aspect: number, keyTimes: readonly number[]): number {
  const speeds = core.imageFlowSpeed(samplesOf(frames, aspect));
  const kept: number[] = [];
  for (let i = 1; i < frames.length - 1; i++) {
    const margin = KEY_MARGIN_FRAMES * (frames[i + 1]!.time - frames[i]!.time);
    const [before, after] = [frames[i - 1]!.time - margin, frames[i + 1]!.time + margin];
    if (!keyTimes.some((t) => t > before && t < after)) kept.push(speeds[i]!);
  }
  return Math.max(...kept) / Math.min(...kept);
}

/** Index of the frame whose eye is nearest to `eye`, distance relative to the path's extent. */
function nearestFrame(frames: readonly BakedFrame[], eye: readonly number[]): number {
  let best = 0;
  let bestDistance = Infinity;
  frames.forEach((f, i) => {
    const d = Math.hypot(f.eye[0] - eye[0]!, f.eye[1] - eye[1]!, f.eye[2] - eye[2]!);
    if (d < bestDistance) [best, bestDistance] = [i, d];
  });
  return best;
}

describe.each(speedCases)('export with constant-speed timing: speed (%s)', (_name, make) => {
  const keyed = make();
  const constant = withTiming(keyed, { mode: 'constant-speed' });

  test('image-flow speed is constant per frame within 1 %, and was not before', () => {
    const aspect = keyed.settings.aspect;
    const warp = buildTimeWarp(core, constant.keyframes, constant.settings);
    const retimedKeys = constant.keyframes.map((_, i) => warp.playbackTimeOfKey(i));
    const retimed = speedRatio(bakedFrames(constant), aspect, retimedKeys);
    expect(retimed).toBeLessThan(1.01);
    expect(speedRatio(bakedFrames(keyed), aspect, keyed.keyframes.map((k) => k.time))).toBeGreaterThan(1.5);
  });
});

describe.each(speedCases)('export with constant-speed timing: keyframes (%s)', (_name, make) => {
  const constant = withTiming(make(), { mode: 'constant-speed' });

  test('the time column is playback time and every keyframe is on the frame of its playback time', () => {
    const frames = bakedFrames(constant);
    const fps = constant.settings.fps;
    const t0 = constant.keyframes[0]!.time;
    frames.forEach((f, i) => expect(f.time).toBeCloseTo(frameTimes(constant, fps)[i]!, 12));
    const warp = buildTimeWarp(core, constant.keyframes, constant.settings);
    let moved = 0;
    constant.keyframes.forEach((k, i) => {
      const frame = Math.round((warp.playbackTimeOfKey(i) - t0) * fps);
      if (frame >= frames.length) return; // a last key between frames is not exported
      expect(nearestFrame(frames, eyeOf(k)), `keyframe ${i}`).toBe(frame);
      if (frame !== Math.round((k.time - t0) * fps)) moved++;
    });
    // Retiming moved at least one inner keyframe (or the two-key path's speed profile) off its keyframe frame.
    if (constant.keyframes.length > 2) expect(moved).toBeGreaterThan(0);
  });
});

describe('export timing', () => {
  test('keyframe timing without easing samples the frame times exactly (identity)', () => {
    const doc = sceneDocument('solar');
    const direct = core.samplePath(doc.keyframes, doc.settings, frameTimes(doc, doc.settings.fps));
    const frames = bakedFrames(doc);
    frames.forEach((f, i) => expect(f.eye).toEqual(Array.from(direct.subarray(i * SAMPLE_STRIDE + 1, i * SAMPLE_STRIDE + 4))));
  });

  test('ease in/out keeps the ends and slows the start', () => {
    const doc = sceneDocument('solar');
    const eased = bakedFrames({ ...doc, keyframes: easedEnds(doc.keyframes) });
    const plain = bakedFrames(doc);
    expect(eased.length).toBe(plain.length);
    expect(eased[0]!.eye).toEqual(plain[0]!.eye);
    const step = (frames: BakedFrame[]) => Math.hypot(...[0, 1, 2].map((c) => frames[1]!.eye[c]! - frames[0]!.eye[c]!));
    expect(step(eased)).toBeLessThan(0.01 * step(plain));
  });

  test('constant speed with a sampler that cannot measure speed is refused with a clear message', () => {
    const doc = withTiming(sceneDocument('solar'), { mode: 'constant-speed' });
    const samplerOnly: PathSampler = { samplePath: (k, s, t) => core.samplePath(k, s, t) };
    expect(() => exportDocument(doc, samplerOnly, 'csv')).toThrow(/constant-speed.*imageFlowSpeed/);
  });
});

describe('sub-frame times (samplePlaybackTimes) stay within playback', () => {
  const held = (doc: CameraDocument): CameraDocument => ({ ...doc, keyframes: doc.keyframes.map((k, i) => (i === 0 ? { ...k, hold: 0.5, easeIn: 1 } : k)) });
  const cameraAt = (samples: Float64Array, i: number) => Array.from(samples.subarray(i * SAMPLE_STRIDE + 1, (i + 1) * SAMPLE_STRIDE));

  test('an open path clamps at its ends; a loop wraps around its seam', () => {
    const open = held(turnDocument());
    const warp = buildTimeWarp(core, open.keyframes, open.settings);
    const past = samplePlaybackTimes(open, core, Float64Array.from([warp.end + 0.2, warp.end, warp.start - 0.2, warp.start]));
    expect(cameraAt(past, 0)).toEqual(cameraAt(past, 1));
    expect(cameraAt(past, 2)).toEqual(cameraAt(past, 3));

    const loop: CameraDocument = { ...open, settings: { ...open.settings, loop: { closing: 1.5 } } };
    const loopWarp = buildTimeWarp(core, loop.keyframes, loop.settings);
    const period = loopWarp.end - loopWarp.start;
    const wrapped = samplePlaybackTimes(loop, core, Float64Array.from([loopWarp.end + 0.7, loopWarp.start + 0.7, loopWarp.start - 0.1, loopWarp.end - 0.1]));
    expect(period).toBeCloseTo(turnDocument().keyframes.at(-1)!.time + 1.5 - turnDocument().keyframes[0]!.time + 0.5, 9);
    cameraAt(wrapped, 0).forEach((c, n) => expect(c).toBeCloseTo(cameraAt(wrapped, 1)[n]!, 9));
    cameraAt(wrapped, 2).forEach((c, n) => expect(c).toBeCloseTo(cameraAt(wrapped, 3)[n]!, 9));
    // 0.1 s after the loop end is inside keyframe 0's hold: keyframe 0 exactly.
    expect(cameraAt(samplePlaybackTimes(loop, core, Float64Array.from([loopWarp.end + 0.1])), 0)).toEqual(cameraAt(samplePlaybackTimes(loop, core, Float64Array.from([loopWarp.start])), 0));
  });
});
