/**
 * The cameras a render draws: for each frame of the range, the frame's own
 * sample (web/export sampleExportFrames) or — with motion blur — its
 * sub-frames, each sampled at its exact playback time with the document's
 * timing (renderLook subframeTimes; the same time warp as the frames, a
 * loop's sub-frames wrapping across its seam), all in one call to the core
 * for the whole range.
 */
import type { CameraDocument } from '../model/document';
import { samplePlaybackTimes, type PathSampler } from '../export/exportDocument';
import { sampleOffset } from '../core/layout';
import { subframesPerFrame, subframeTimes, type RenderLook } from './renderLook';
import type { FrameRange } from './renderOptions';

export interface ShotSamples {
  /** Cameras, layout SAMPLE_STRIDE. */
  samples: Float64Array;
  /** The samples frame `frame` (a document frame number in the range) averages. */
  indices(frame: number): number[];
}

/** The samples of `range` of `frames` (every export frame of `doc`) for `look`. */
export function shotSamples(doc: CameraDocument, core: PathSampler, frames: Float64Array, range: FrameRange, look: RenderLook): ShotSamples {
  const n = subframesPerFrame(look);
  if (n === 1) return { samples: frames, indices: (frame) => [frame] };
  // No clamp here: samplePlaybackTimes keeps each time within playback (holds and the
  // speed limit extend it past the last keyframe; a loop wraps around its seam).
  const [first, last] = [-Infinity, Infinity];
  const count = range.last - range.first + 1;
  const times = new Float64Array(count * n);
  for (let f = 0; f < count; f++) {
    const frameTime = frames[sampleOffset(range.first + f, 'time')]!;
    times.set(subframeTimes(frameTime, look, doc.settings.fps, first, last), f * n);
  }
  const samples = samplePlaybackTimes(doc, core, times);
  return { samples, indices: (frame) => Array.from({ length: n }, (_, j) => (frame - range.first) * n + j) };
}
