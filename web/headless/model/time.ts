/**
 * Time on the timeline, in seconds. Frames are at integer multiples of 1/fps:
 * frame n is at time n / fps, and time t belongs to frame round(t · fps).
 */
import type { CameraDocument, Keyframe, Settings } from './schema';

/** A time within this many frames of a frame boundary counts as on it (absorbs float noise such as 0.1 · 30). */
export const ON_FRAME_TOLERANCE = 1e-6;

export type TimeRange = readonly [start: number, end: number];

/** The closing segment's duration of a closed path (settings.loop with ≥ 2 keyframes), else null. */
export function loopClosing(keys: readonly Keyframe[], settings: Pick<Settings, 'loop'>): number | null {
  return keys.length >= 2 && settings.loop ? settings.loop.closing : null;
}

/** Where the path ends, seconds: the last keyframe time, or a loop's end (last + closing); 0 without keyframes. */
export function pathEnd(keys: readonly Keyframe[], settings: Pick<Settings, 'loop'>): number {
  if (keys.length === 0) return 0;
  return keys[keys.length - 1]!.time + (loopClosing(keys, settings) ?? 0);
}

/** The path's length in time: last − first keyframe time (a loop: to the loop end), seconds; 0 with fewer than 2 keyframes. */
export function duration(doc: CameraDocument): number {
  const keys = doc.keyframes;
  return keys.length < 2 ? 0 : pathEnd(keys, doc.settings) - keys[0]!.time;
}

/** Sum of every keyframe's hold, seconds (playback time the camera rests). */
export function totalHold(doc: CameraDocument): number {
  let sum = 0;
  for (const k of doc.keyframes) sum += k.hold ?? 0;
  return sum;
}

/**
 * Playback duration as the document states it: last − first keyframe time plus every hold
 * (a speed limit can add more; the time warp, web/analysis/timing.ts, knows how much).
 */
export function playbackDuration(doc: CameraDocument): number {
  return doc.keyframes.length === 0 ? 0 : duration(doc) + totalHold(doc);
}

/** The path's own range in path time: [first keyframe time, path end ({@link pathEnd})], seconds; [0, 0] for an empty document. */
export function timeRange(doc: CameraDocument): [number, number] {
  const keys = doc.keyframes;
  return keys.length === 0 ? [0, 0] : [keys[0]!.time, pathEnd(keys, doc.settings)];
}

/**
 * Playback's range as the document states it: [first keyframe time, that + {@link playbackDuration}]
 * (the path's range lengthened by every hold), seconds; [0, 0] for an empty document. A speed
 * limit can make playback longer still: the time warp's [start, end] (analysis/timing.ts) has it.
 */
export function playbackRange(doc: CameraDocument): [number, number] {
  const first = doc.keyframes[0]?.time ?? 0;
  return [first, first + playbackDuration(doc)];
}

/**
 * Frames at `fps` from the start of playback, every 1/fps, up to and including its end:
 * floor(seconds · fps) + 1, `seconds` being the playback duration (the time warp's, which
 * knows a speed limit's extension, or the document's: {@link playbackDuration}, the path's
 * time plus every hold); 0 without keyframes. A loop stops before its end (the first
 * keyframe again): ceil(seconds · fps) frames, so played on repeat the last frame is one
 * step before the first.
 */
export function framesAt(doc: CameraDocument, fps: number, seconds: number = playbackDuration(doc)): number {
  if (doc.keyframes.length === 0) return 0;
  const span = seconds * fps;
  if (loopClosing(doc.keyframes, doc.settings) !== null) return Math.max(1, Math.ceil(span - ON_FRAME_TOLERANCE));
  return Math.floor(span + ON_FRAME_TOLERANCE) + 1;
}

/** {@link framesAt} the document's own fps. */
export function frameCount(doc: CameraDocument, seconds: number = playbackDuration(doc)): number {
  return framesAt(doc, doc.settings.fps, seconds);
}

/** The frame a time belongs to: round(t · fps). */
export function timeToFrame(t: number, fps: number): number {
  return Math.round(t * fps);
}

/** The time of frame `frame`, seconds: frame / fps. */
export function frameToTime(frame: number, fps: number): number {
  return frame / fps;
}

/**
 * Moves `delta` whole frames from `t` and clamps to `range`. From a frame boundary
 * the step is exact (frame n → n + delta); from between frames the first step goes
 * to the next boundary in the step's direction. `delta` is truncated to a whole number.
 */
export function stepFrame(t: number, fps: number, delta: number, range: TimeRange): number {
  const steps = Math.trunc(delta);
  if (steps === 0 || !Number.isFinite(t)) return clampTime(t, range);
  const f = t * fps;
  const nearest = Math.round(f);
  const onFrame = Math.abs(f - nearest) <= ON_FRAME_TOLERANCE;
  const base = onFrame ? nearest : steps > 0 ? Math.floor(f) : Math.ceil(f);
  return clampTime(frameToTime(base + steps, fps), range);
}

/** `t` limited to [start, end]; NaN becomes `start`. */
export function clampTime(t: number, range: TimeRange): number {
  const [start, end] = range;
  if (Number.isNaN(t)) return start;
  return Math.min(Math.max(t, start), end);
}

/**
 * `count` times equally spaced from the first to the last keyframe time, both
 * included exactly. Empty for an empty document; one keyframe gives its time `count` times.
 * @throws RangeError if `count` is not a whole number ≥ 0.
 */
export function sampleTimes(doc: CameraDocument, count: number): Float64Array {
  if (!Number.isInteger(count) || count < 0) throw new RangeError(`sampleTimes: count must be a whole number ≥ 0; got ${count}.`);
  const out = new Float64Array(doc.keyframes.length === 0 ? 0 : count);
  if (out.length === 0) return out;
  const [first, last] = timeRange(doc);
  if (count === 1) {
    out[0] = first;
    return out;
  }
  for (let i = 0; i < count; i++) out[i] = first + ((last - first) * i) / (count - 1);
  out[count - 1] = last;
  return out;
}

/** Decimals a keyframe time is shown with by default, and at most. */
const TIME_DECIMALS = 2;
const MAX_TIME_DECIMALS = 9;

/**
 * Labels for sorted keyframe times ("4.00 s"), each with as many decimals (2 to 9) as
 * it needs to differ from its neighbours' labels: keyframes 1e-5 s apart read "0.00000 s"
 * and "0.00001 s", not twice "0.00 s".
 */
export function distinctTimeLabels(times: readonly number[]): string[] {
  return times.map((t, i) => {
    const neighbours = [times[i - 1], times[i + 1]].filter((o): o is number => o !== undefined && o !== t);
    let d = TIME_DECIMALS;
    while (d < MAX_TIME_DECIMALS && neighbours.some((o) => o.toFixed(d) === t.toFixed(d))) d++;
    return `${t.toFixed(d)} s`;
  });
}
