/**
 * One render as asked for by the dialog or the command line — format, size,
 * quality, frames, overlays, look. The browser makes the sink that writes it
 * (web/browser/render/shot/createSink.ts).
 */
import type { FrameRange, FrameSize, QualityId, RenderFormat } from './renderOptions';
import type { RenderLook } from './renderLook';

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
