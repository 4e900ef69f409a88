/**
 * What a render can be asked for — formats, resolution presets, quality
 * (bitrate) presets, frame ranges — and the arithmetic behind them. Shared by
 * the Render video dialog, the command-line renderer page and the benchmark.
 *
 * Sizes: a preset keeps its height and takes the document's output aspect for
 * the width, rounded to an even number of pixels (4:2:0 video needs even
 * sizes). Frames are the exporters' frames (web/headless/export sampleExportFrames):
 * frame i at first key + i / fps, numbered from 0.
 */
import type { VideoCodecId } from './codecLevels';

export type ContainerId = 'mp4' | 'webm';
export type RenderFormatId = 'mp4-avc' | 'webm-vp9' | 'webm-av1' | 'mp4-av1' | 'png-zip';

export interface VideoFormat {
  kind: 'video';
  id: RenderFormatId;
  label: string;
  container: ContainerId;
  codec: VideoCodecId;
  extension: 'mp4' | 'webm';
  mimeType: string;
}

export interface ImageSequenceFormat {
  kind: 'png-zip';
  id: 'png-zip';
  label: string;
  extension: 'zip';
  mimeType: string;
}

export type RenderFormat = VideoFormat | ImageSequenceFormat;

/** Every format, in menu order; the first is the default. */
export const RENDER_FORMATS: readonly RenderFormat[] = [
  { kind: 'video', id: 'mp4-avc', label: 'MP4 (H.264)', container: 'mp4', codec: 'avc', extension: 'mp4', mimeType: 'video/mp4' },
  { kind: 'video', id: 'webm-vp9', label: 'WebM (VP9)', container: 'webm', codec: 'vp9', extension: 'webm', mimeType: 'video/webm' },
  { kind: 'video', id: 'webm-av1', label: 'WebM (AV1)', container: 'webm', codec: 'av1', extension: 'webm', mimeType: 'video/webm' },
  { kind: 'video', id: 'mp4-av1', label: 'MP4 (AV1)', container: 'mp4', codec: 'av1', extension: 'mp4', mimeType: 'video/mp4' },
  { kind: 'png-zip', id: 'png-zip', label: 'PNG sequence (.zip)', extension: 'zip', mimeType: 'application/zip' },
];

export function renderFormat(id: RenderFormatId): RenderFormat {
  return RENDER_FORMATS.find((f) => f.id === id)!;
}

/** The video format for a container and codec, if there is one. */
export function videoFormatFor(container: ContainerId, codec: VideoCodecId): VideoFormat | undefined {
  return RENDER_FORMATS.find((f): f is VideoFormat => f.kind === 'video' && f.container === container && f.codec === codec);
}

/** Resolution presets by picture height, in menu order. */
export const RESOLUTION_HEIGHTS = [360, 720, 1080, 1440, 2160, 4320] as const;
export type ResolutionHeight = (typeof RESOLUTION_HEIGHTS)[number];
export const DEFAULT_RESOLUTION_HEIGHT: ResolutionHeight = 720;

export interface FrameSize {
  width: number;
  height: number;
}

/** The preset `height` at output `aspect` (width / height): width rounded to even pixels, at least 2. */
export function sizeAtAspect(height: number, aspect: number): FrameSize {
  if (!(aspect > 0) || !Number.isFinite(aspect)) throw new RangeError(`the aspect must be a positive number, got ${aspect}`);
  return { width: Math.max(2, 2 * Math.round((height * aspect) / 2)), height };
}

export const formatSize = ({ width, height }: FrameSize) => `${width}×${height}`;

/** A size the Resolution menu offers besides the heights at the document's aspect. */
export interface ShapePreset {
  id: string;
  size: FrameSize;
  /** e.g. "9:16 portrait". */
  name: string;
}

/** Sizes of other shapes than the document's (social formats, cinema). */
export const SHAPE_PRESETS: readonly ShapePreset[] = [
  { id: '9:16', size: { width: 1080, height: 1920 }, name: '9:16 portrait' },
  { id: '1:1', size: { width: 1080, height: 1080 }, name: '1:1 square' },
  { id: '4:5', size: { width: 1080, height: 1350 }, name: '4:5 portrait' },
  { id: '21:9', size: { width: 2520, height: 1080 }, name: '21:9 cinema' },
];

/** Sizes of 360° equirectangular renders (2:1). */
export const EQUIRECT_PRESETS: readonly ShapePreset[] = [
  { id: '360-2k', size: { width: 2048, height: 1024 }, name: '360°, 2K' },
  { id: '360-4k', size: { width: 3840, height: 1920 }, name: '360°, 4K' },
  { id: '360-4096', size: { width: 4096, height: 2048 }, name: '360°, 4096' },
  { id: '360-8k', size: { width: 7680, height: 3840 }, name: '360°, 8K' },
];

/** Why `size` is not a picture size a video can have (even sides, within the limits), or null. */
export function sizeProblem(size: FrameSize, video: boolean, maxSide: number): string | null {
  const { width, height } = size;
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 2 || height < 2) return 'width and height must be whole numbers of pixels, at least 2';
  if (width > maxSide || height > maxSide) return `each side can be at most ${maxSide} pixels`;
  if (video && (width % 2 !== 0 || height % 2 !== 0)) return `video sizes must be even (4:2:0 chroma); ${width}×${height} is not`;
  return null;
}

export type QualityId = 'draft' | 'standard' | 'high' | 'maximum';

export interface QualityPreset {
  id: QualityId;
  label: string;
  /** H.264 bits per pixel per frame; other codecs scale it by CODEC_EFFICIENCY. */
  bitsPerPixel: number;
}

/** Bitrate presets; `high` is the default (about 7 Mbit/s at 720p30, 15 Mbit/s at 1080p30 in H.264). */
export const QUALITY_PRESETS: readonly QualityPreset[] = [
  { id: 'draft', label: 'Draft', bitsPerPixel: 0.05 },
  { id: 'standard', label: 'Standard', bitsPerPixel: 0.12 },
  { id: 'high', label: 'High', bitsPerPixel: 0.25 },
  { id: 'maximum', label: 'Maximum', bitsPerPixel: 0.5 },
];
export const DEFAULT_QUALITY: QualityId = 'high';

/** Bits a codec needs for the same picture quality, relative to H.264. */
const CODEC_EFFICIENCY: Record<VideoCodecId, number> = { avc: 1, vp9: 0.7, av1: 0.55 };

/** Target bitrate, bits per second (rounded to 1 kbit/s). */
export function bitrateFor(quality: QualityId, codec: VideoCodecId, size: FrameSize, fps: number): number {
  const preset = QUALITY_PRESETS.find((q) => q.id === quality)!;
  return Math.round((preset.bitsPerPixel * CODEC_EFFICIENCY[codec] * size.width * size.height * fps) / 1000) * 1000;
}

/** "6.9 Mbit/s" */
export function formatBitrate(bitsPerSecond: number): string {
  const mbit = bitsPerSecond / 1e6;
  return `${mbit >= 10 ? mbit.toFixed(0) : mbit.toFixed(1)} Mbit/s`;
}

/** A frame range, both ends included, 0-based. */
export interface FrameRange {
  first: number;
  last: number;
}

export const rangeLength = (r: FrameRange) => r.last - r.first + 1;

/** Why `range` does not fit `frameCount` frames, or null when it does. */
export function rangeProblem(range: FrameRange, frameCount: number): string | null {
  const { first, last } = range;
  if (!Number.isInteger(first) || !Number.isInteger(last)) return 'frame numbers must be whole numbers';
  if (first < 0 || last > frameCount - 1) return `frames run from 0 to ${frameCount - 1}`;
  if (first > last) return `the first frame (${first}) comes after the last (${last})`;
  return null;
}

/** Frames between key frames: about two seconds, at least 1. */
export function keyFrameInterval(fps: number): number {
  return Math.max(1, Math.round(2 * fps));
}
