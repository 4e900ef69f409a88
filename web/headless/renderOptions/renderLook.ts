/**
 * How a render looks beyond its size and format — the aspect's kept FOV,
 * background, supersampling, motion blur, projection — and the arithmetic
 * behind it, shared by the Render video dialog, the command-line renderer and
 * the frame renderer (web/render). Pure functions, no DOM.
 *
 * Conventions: FOVs in radians, aspects width / height, times in seconds of
 * playback (the exporters' frame times, web/export), shutter angle in degrees.
 */
import { DEFAULT_RENDER_SETTINGS, type RenderSettings } from '../model/renderSettings';
import type { FrameSize, RenderFormat } from './renderOptions';

/** Everything of the document's render settings but the size (which the request carries). */
export type RenderLook = Omit<RenderSettings, 'size'>;

export const DEFAULT_LOOK: Readonly<RenderLook> = (({ size: _size, ...look }) => Object.freeze(look))(DEFAULT_RENDER_SETTINGS);

/** The look of saved render settings. */
export function lookOf(settings: RenderSettings): RenderLook {
  const { size: _size, ...look } = settings;
  return look;
}

/**
 * The vertical FOV of a picture at `outAspect` that frames the document's shot (vertical FOV
 * `vfov` at `docAspect`) keeping its vertical FOV (`vertical`: the height shows the same, the
 * sides show more or less) or its horizontal FOV (`horizontal`: the width shows the same).
 * tan(h/2) = aspect · tan(v/2) for a pinhole camera.
 */
export function keptVerticalFov(vfov: number, docAspect: number, outAspect: number, keep: RenderLook['aspectKeep']): number {
  if (keep === 'vertical' || docAspect === outAspect) return vfov;
  return 2 * Math.atan((Math.tan(vfov / 2) * docAspect) / outAspect);
}

/**
 * The part of the picture (fractions of its width and height, centred) that the document's own
 * frame covers — the safe frame drawn in the camera view. One of the two is 1; the other may be
 * above 1 when the render shows less than the document's frame in that direction.
 */
export function documentFrameInPicture(docAspect: number, outAspect: number, keep: RenderLook['aspectKeep']): { width: number; height: number } {
  return keep === 'vertical' ? { width: docAspect / outAspect, height: 1 } : { width: 1, height: outAspect / docAspect };
}

/** The picture's frame inside the document's frame (fractions, centred): what the safe-frame overlay outlines. */
export function pictureInDocumentFrame(docAspect: number, outAspect: number, keep: RenderLook['aspectKeep']): { width: number; height: number } {
  const d = documentFrameInPicture(docAspect, outAspect, keep);
  return { width: 1 / d.width, height: 1 / d.height };
}

/** True when frames are averaged over the shutter (a shutter angle above 0). */
export const hasMotionBlur = (look: Pick<RenderLook, 'shutterAngle'>) => look.shutterAngle > 0;

/** Sub-frames per frame: `subframes` with motion blur, else 1. */
export const subframesPerFrame = (look: Pick<RenderLook, 'shutterAngle' | 'subframes'>) => (hasMotionBlur(look) ? look.subframes : 1);

/**
 * The playback times of the sub-frames of a frame at `frameTime`: the shutter is open for
 * shutterAngle / 360 of a frame interval (1 / fps), centred on the frame's time, and the N
 * sub-frames sit at the centres of N equal slices of that interval:
 * t_j = frameTime + ((j + ½) / N − ½) · (shutterAngle / 360) / fps, j = 0 … N − 1,
 * clamped to the path's playback span [first, last] (the camera is not defined beyond it).
 * Without motion blur: [frameTime].
 */
export function subframeTimes(frameTime: number, look: Pick<RenderLook, 'shutterAngle' | 'subframes'>, fps: number, first: number, last: number): number[] {
  const n = subframesPerFrame(look);
  if (n === 1) return [frameTime];
  const open = look.shutterAngle / 360 / fps;
  return Array.from({ length: n }, (_, j) => Math.min(last, Math.max(first, frameTime + ((j + 0.5) / n - 0.5) * open)));
}

/** Why `look` cannot be rendered as `format` at `size`, or null when it can. */
export function lookProblem(look: RenderLook, format: RenderFormat, size: FrameSize): string | null {
  if (look.background === 'transparent' && format.kind === 'video' && format.id !== 'webm-vp9') {
    return `${format.label} has no alpha channel, so it cannot be transparent; choose WebM (VP9) or PNG sequence (.zip)`;
  }
  if (look.projection === 'equirect' && size.width !== 2 * size.height) {
    return `a 360° equirectangular picture is twice as wide as high (e.g. 4096×2048 or 3840×1920); ${size.width}×${size.height} is not`;
  }
  return null;
}

/** "2× supersampling, motion blur 180° × 16, transparent, 360°": the look's non-default parts, for the size estimate. */
export function describeLook(look: RenderLook): string[] {
  const parts: string[] = [];
  if (look.projection === 'equirect') parts.push('360° equirectangular');
  if (look.background === 'transparent') parts.push('transparent background');
  if (look.supersample > 1) parts.push(`${look.supersample}× supersampling`);
  if (hasMotionBlur(look)) parts.push(`motion blur ${look.shutterAngle}° × ${look.subframes} sub-frames`);
  return parts;
}

/** How many times the pixels of one output frame are drawn: supersampling² × sub-frames (× 6 cube faces for 360°, of a face's size). */
export function drawsPerFrame(look: RenderLook): number {
  return look.supersample ** 2 * subframesPerFrame(look) * (look.projection === 'equirect' ? 6 : 1);
}
