/**
 * One render as asked for by the dialog or the command line — format, size,
 * quality, frames, overlays, look — and the sink that writes it.
 */
import type { FrameSink } from './frameSink';
import { PngZipSink } from './pngZipSink';
import { bitrateFor, rangeLength, type FrameRange, type FrameSize, type QualityId, type RenderFormat } from '../../../headless/renderOptions/renderOptions';
import { VideoSink } from './videoSink';
import { lookProblem, type RenderLook } from '../../../headless/renderOptions/renderLook';
import type { FrameLook } from '../frameRenderer';

export interface RenderRequest {
  format: RenderFormat;
  size: FrameSize;
  quality: QualityId;
  /** Document frames to render, both ends included. */
  range: FrameRange;
  /** Draw the eye/POI paths and the keyframe glyphs into the shot. */
  showPaths: boolean;
  /** Kept FOV, background, supersampling, motion blur, projection (renderLook.ts). */
  look: RenderLook;
}

/** What the frame renderer needs of `request` for a document of output aspect `docAspect`. */
export function frameLook(request: RenderRequest, docAspect: number): FrameLook {
  const { aspectKeep, background, supersample, projection } = request.look;
  return { docAspect, aspectKeep, transparent: background === 'transparent', supersample, projection };
}

/** The sink for `request` at `fps`; rejects with a message when the browser cannot encode it (or the format cannot hold the look). */
export async function createSink(request: RenderRequest, fps: number): Promise<FrameSink> {
  const { format, size, quality, range, look } = request;
  const problem = lookProblem(look, format, size);
  if (problem) throw new Error(problem);
  const spec = { ...size, fps, frameCount: rangeLength(range) };
  if (format.kind === 'png-zip') return new PngZipSink(spec, range.last);
  return VideoSink.create({
    ...spec, format, bitrate: bitrateFor(quality, format.codec, size, fps), alpha: look.background === 'transparent', spherical: look.projection === 'equirect',
  });
}
