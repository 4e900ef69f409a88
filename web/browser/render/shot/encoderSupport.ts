/**
 * Which formats and sizes this browser can render, asked of WebCodecs
 * (`VideoEncoder.isConfigSupported`, at the size, frame rate and default
 * bitrate) and of WebGL (the largest picture it draws), with a sentence for
 * whatever is missing.
 */
import { formatSize, bitrateFor, DEFAULT_QUALITY, RENDER_FORMATS, RESOLUTION_HEIGHTS, sizeAtAspect, type FrameSize, type RenderFormat, type ResolutionHeight } from '../../../headless/renderOptions/renderOptions';
import { encoderConfig } from './videoSink';

export interface FormatAvailability {
  format: RenderFormat;
  /** Preset heights this format can render at the document's aspect. */
  heights: ResolutionHeight[];
  /** Why the format or some of its sizes are missing; null when everything works. */
  note: string | null;
}

async function encoderAccepts(config: VideoEncoderConfig): Promise<boolean> {
  try {
    return (await VideoEncoder.isConfigSupported(config)).supported === true;
  } catch {
    return false;
  }
}

/** Every format with the preset sizes it supports at `aspect` and `fps`; `maxDimension` from the frame renderer. */
export async function formatAvailability(aspect: number, fps: number, maxDimension: number): Promise<FormatAvailability[]> {
  const drawable = RESOLUTION_HEIGHTS.filter((h) => {
    const { width, height } = sizeAtAspect(h, aspect);
    return width <= maxDimension && height <= maxDimension;
  });
  const tooLargeForWebGl = RESOLUTION_HEIGHTS.filter((h) => !drawable.includes(h)).map((h) => formatSize(sizeAtAspect(h, aspect)));
  const webGlNote =
    maxDimension <= 0 ? 'Rendering needs WebGL, and this browser could not create a WebGL context.'
    : tooLargeForWebGl.length > 0 ? `${tooLargeForWebGl.join(', ')}: larger than this browser's WebGL draws (${maxDimension} px).`
    : null;
  const hasEncoder = typeof VideoEncoder !== 'undefined';
  return Promise.all(
    RENDER_FORMATS.map(async (format): Promise<FormatAvailability> => {
      if (format.kind === 'png-zip' || maxDimension <= 0) return { format, heights: format.kind === 'png-zip' ? drawable : [], note: webGlNote };
      if (!hasEncoder) return { format, heights: [], note: `${format.label}: this browser has no WebCodecs video encoder (it needs a recent Chrome, Edge or Safari, on https or localhost).` };
      const accepted = await Promise.all(
        drawable.map(async (h) => {
          const size = sizeAtAspect(h, aspect);
          const config = encoderConfig({ format, ...size, fps, bitrate: bitrateFor(DEFAULT_QUALITY, format.codec, size, fps) });
          return config !== null && (await encoderAccepts(config));
        }),
      );
      const heights = drawable.filter((_h, i) => accepted[i]);
      const refused = drawable.filter((_h, i) => !accepted[i]).map((h) => formatSize(sizeAtAspect(h, aspect)));
      let note: string | null = null;
      if (heights.length === 0) note = `${format.label}: this browser's video encoder does not support it.`;
      else if (refused.length > 0) note = `${format.label} at ${refused.join(', ')}: not accepted by this browser's encoder.`;
      return { format, heights, note: [note, heights.length > 0 ? webGlNote : null].filter(Boolean).join(' ') || null };
    }),
  );
}

/**
 * Why this browser cannot render `format` at `size` (drawn at `supersample`× in each direction),
 * or null when it can: WebGL's largest picture, then the video encoder (isConfigSupported).
 */
export async function sizeRefusal(format: RenderFormat, size: FrameSize, fps: number, maxDimension: number, supersample: number): Promise<string | null> {
  const drawn = { width: size.width * supersample, height: size.height * supersample };
  if (drawn.width > maxDimension || drawn.height > maxDimension) {
    const what = supersample > 1 ? `${formatSize(size)} at ${supersample}× supersampling (${formatSize(drawn)})` : formatSize(size);
    return `${what} is larger than this browser's WebGL draws (${maxDimension} px)`;
  }
  if (format.kind === 'png-zip') return null;
  if (typeof VideoEncoder === 'undefined') return 'this browser has no WebCodecs video encoder';
  const config = encoderConfig({ format, ...size, fps, bitrate: bitrateFor(DEFAULT_QUALITY, format.codec, size, fps) });
  if (!config) return `${format.label} has no level for ${formatSize(size)} at ${fps} fps`;
  return (await encoderAccepts(config)) ? null : `this browser's ${format.label} encoder does not accept ${formatSize(size)}`;
}
