/** The sink that writes one render request (web/headless/renderOptions/renderRequest.ts): a PNG ZIP or a video file. */
import type { FrameSink } from './frameSink';
import { PngZipSink } from './pngZipSink';
import { bitrateFor, rangeLength } from '../../../headless/renderOptions/renderOptions';
import type { RenderRequest } from '../../../headless/renderOptions/renderRequest';
import { VideoSink } from './videoSink';
import { lookProblem, type RenderLook } from '../../../headless/renderOptions/renderLook';
import type { FrameLook } from '../frameRenderer';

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
