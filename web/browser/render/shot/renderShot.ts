/**
 * The render pipeline: every frame of a range, one after the other, drawn
 * offscreen at its exact camera (FrameRenderer), read back, and handed to a
 * sink (video encoder + muxer, or PNG ZIP) that applies backpressure — never
 * captured in real time, never more than a few frames in memory. Between
 * frames the page gets a turn, so the progress bar paints and Cancel works.
 *
 * Cancelling (the AbortSignal) or any failure cancels the sink, which drops
 * everything written: a cancelled render leaves no file behind.
 */
import type { FrameRenderer, ShotStage } from '../frameRenderer';
import type { FrameSink } from './frameSink';
import { ProgressMeter, type RenderProgress } from '../../../headless/renderOptions/progressMeter';
import type { FrameRange } from '../../../headless/renderOptions/renderOptions';
import type { ShotSamples } from '../../../headless/renderOptions/shotSamples';

export interface RenderJob {
  renderer: FrameRenderer;
  stage: ShotStage;
  /** The cameras of every frame of the range (shotSamples.ts: the frames, or their motion-blur sub-frames). */
  shot: ShotSamples;
  range: FrameRange;
  sink: FrameSink;
  signal?: AbortSignal;
  onProgress?: (progress: RenderProgress) => void;
}

/** Lets the page run its other tasks (input, painting) between two frames. */
export function yieldToPage(): Promise<void> {
  const scheduler = (globalThis as { scheduler?: { yield?: () => Promise<void> } }).scheduler;
  if (scheduler?.yield) return scheduler.yield();
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => resolve();
    channel.port2.postMessage(null);
  });
}

/** The error a cancelled render rejects with. */
export function cancelledError(): DOMException {
  return new DOMException('The render was cancelled.', 'AbortError');
}

export const isCancelled = (error: unknown) => error instanceof DOMException && error.name === 'AbortError';

/** Renders `range` into the sink and returns the finished file; rejects with cancelledError() when cancelled. */
export async function renderShot(job: RenderJob): Promise<Blob> {
  const { renderer, stage, shot, range, sink, signal, onProgress } = job;
  const meter = new ProgressMeter(range.last - range.first + 1, performance.now());
  let pixels: Uint8Array | undefined;
  try {
    for (let frame = range.first; frame <= range.last; frame++) {
      if (signal?.aborted) throw cancelledError();
      const indices = shot.indices(frame);
      // A splat sort for this frame's camera (the first sub-frame's under motion blur) before drawing it.
      await renderer.prepare(stage, shot.samples, indices[0]!);
      if (signal?.aborted) throw cancelledError();
      pixels = renderer.render(stage, shot.samples, indices, pixels);
      await sink.add(pixels, frame);
      onProgress?.(meter.tick(performance.now()));
      await yieldToPage();
    }
    if (signal?.aborted) throw cancelledError();
    const file = await sink.finish();
    if (signal?.aborted) throw cancelledError();
    return file;
  } catch (error) {
    await sink.cancel();
    throw signal?.aborted ? cancelledError() : error;
  }
}
