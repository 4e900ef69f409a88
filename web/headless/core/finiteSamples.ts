/**
 * Nothing draws or exports a non-finite camera, whatever the core returns: the editor and
 * every exporter check the samples they got and turn a bad one into this error, whose
 * message says when and between which keyframes (by their labels) and what to do.
 * A typed error from the core itself (which names the keyframes from the math) reaches
 * the user unchanged; this is the guarantee behind it.
 */
import { keyframeLabels, type Keyframe } from '../model/document';
import { firstNonFiniteSample, sampleTime } from './layout';

/** Samples that hold a non-finite number (or a zero rotation). */
export class NonFiniteCameraError extends Error {
  override name = 'NonFiniteCameraError';
}

/**
 * Throws a {@link NonFiniteCameraError} when any sample is not a usable camera.
 * `pathTime` maps a sample's time field to keyframe time (playback → path time under a
 * re-timing; the identity by default), to name the keyframes around the bad sample.
 */
export function checkFiniteSamples(samples: ArrayLike<number>, keys: readonly Keyframe[], pathTime: (t: number) => number = (t) => t): void {
  const bad = firstNonFiniteSample(samples);
  if (bad < 0) return;
  const time = sampleTime(samples, bad);
  const t = Number.isFinite(time) ? pathTime(time) : Number.NaN;
  throw new NonFiniteCameraError(
    `the interpolation gives no valid camera ${whereOnPath(keys, t)}. This happens when neighbouring keyframes are spaced very unevenly in time; space them more evenly (Redistribute times does) or choose another interpolation.`,
  );
}

/** "at 0.42 s, between keyframes B and C" (or without the time when it is unknown). */
function whereOnPath(keys: readonly Keyframe[], t: number): string {
  if (keys.length < 2 || !Number.isFinite(t)) return 'on this path';
  const labels = keyframeLabels(keys);
  const after = keys.findIndex((k) => k.time > t);
  const next = after < 0 ? keys.length - 1 : Math.max(after, 1);
  const a = labels.get(keys[next - 1]!.id);
  const b = labels.get(keys[next]!.id);
  return `at ${t.toFixed(3)} s, between keyframes ${a} and ${b}`;
}
