/** The sink that writes one render request (web/headless/renderOptions/renderRequest.ts): a PNG ZIP or a video file. */
import type { FrameSink } from './frameSink';
import { PngZipSink } from './pngZipSink';
import { bitrateFor, rangeLength } from '../../../headless/renderOptions/renderOptions';
import type { RenderRequest } from '../../../headless/renderOptions/renderRequest';
import { VideoSink } from './videoSink';

/** The sink for `request` at `fps`; rejects with a message when the browser cannot encode it. */
export async function createSink(request: RenderRequest, fps: number): Promise<FrameSink> {
  const { format, size, quality, range } = request;
  const spec = { ...size, fps, frameCount: rangeLength(range) };
  if (format.kind === 'png-zip') return new PngZipSink(spec, range.last);
  return VideoSink.create({ ...spec, format, bitrate: bitrateFor(quality, format.codec, size, fps) });
}
