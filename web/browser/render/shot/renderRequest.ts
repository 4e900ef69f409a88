/**
 * One render as asked for by the dialog or the command line — format, size,
 * quality, frames, overlays — and the sink that writes it.
 */
import type { FrameSink } from './frameSink';
import { PngZipSink } from './pngZipSink';
import { bitrateFor, rangeLength, type FrameRange, type FrameSize, type QualityId, type RenderFormat } from '../../../headless/renderOptions/renderOptions';
import { VideoSink } from './videoSink';

export interface RenderRequest {
  format: RenderFormat;
  size: FrameSize;
  quality: QualityId;
  /** Document frames to render, both ends included. */
  range: FrameRange;
  /** Draw the eye/POI paths and the keyframe glyphs into the shot. */
  showPaths: boolean;
}

/** The sink for `request` at `fps`; rejects with a message when the browser cannot encode it. */
export async function createSink(request: RenderRequest, fps: number): Promise<FrameSink> {
  const { format, size, quality, range } = request;
  const spec = { ...size, fps, frameCount: rangeLength(range) };
  if (format.kind === 'png-zip') return new PngZipSink(spec, range.last);
  return VideoSink.create({ ...spec, format, bitrate: bitrateFor(quality, format.codec, size, fps) });
}
