/**
 * Reading rendered media back for the e2e tests, as players do: mediabunny's
 * demuxer for the container facts (format, codec, size, packets, duration) and
 * ffprobe/ffmpeg — a real decoder — for the frame count and decoded pixels.
 * Without ffmpeg the decoder checks are skipped with a message, except in CI
 * (CI=true), where they fail (.ci/run installs ffmpeg).
 */
import { spawnSync } from 'node:child_process';
import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';
import { test } from '@playwright/test';
import { decodePng } from './pixels';

export interface ContainerFacts {
  format: string;
  mimeType: string;
  codec: string | null;
  width: number;
  height: number;
  packets: number;
  keyPackets: number;
  duration: number;
}

/** The container facts of a video file, from mediabunny's demuxer. */
export async function demux(bytes: Uint8Array): Promise<ContainerFacts> {
  const input = new Input({ source: new BufferSource(bytes), formats: ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  if (!track) throw new Error('the file has no video track');
  let packets = 0;
  let keyPackets = 0;
  for await (const packet of new EncodedPacketSink(track).packets()) {
    packets++;
    if (packet.type === 'key') keyPackets++;
  }
  return {
    format: (await input.getFormat()).name,
    mimeType: await input.getMimeType(),
    codec: await track.getCodec(),
    width: await track.getDisplayWidth(),
    height: await track.getDisplayHeight(),
    packets,
    keyPackets,
    duration: await input.computeDuration(),
  };
}

/** True when ffprobe and ffmpeg run; otherwise skips the calling test (fails in CI). */
export function requireFfmpeg(): void {
  const ok = ['ffprobe', 'ffmpeg'].every((tool) => spawnSync(tool, ['-version'], { encoding: 'utf8' }).status === 0);
  if (ok) return;
  if (process.env.CI) throw new Error('ffprobe/ffmpeg are missing (CI installs them: .ci/run)');
  test.skip(true, 'ffprobe/ffmpeg are not installed (apt-get install ffmpeg); the decoder checks need them');
}

export interface ProbedVideo {
  codec: string;
  width: number;
  height: number;
  /** Frames the decoder produced (ffprobe -count_frames). */
  frames: number;
  duration: number;
}

/** What ffprobe (decoding every frame) says about a video file. */
export function probe(path: string): ProbedVideo {
  const r = spawnSync('ffprobe', ['-v', 'error', '-count_frames', '-select_streams', 'v:0', '-show_entries', 'stream=codec_name,width,height,nb_read_frames:format=duration', '-of', 'json', path], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`ffprobe cannot read ${path}: ${r.stderr}`);
  const json = JSON.parse(r.stdout) as { streams: { codec_name: string; width: number; height: number; nb_read_frames: string }[]; format: { duration: string } };
  const s = json.streams[0]!;
  return { codec: s.codec_name, width: s.width, height: s.height, frames: Number(s.nb_read_frames), duration: Number(json.format.duration) };
}

/** Frame `n` (from 0) of a video, decoded by ffmpeg, as RGB bytes. */
export function decodeFrame(path: string, n: number, width: number, height: number): Uint8Array {
  const r = spawnSync('ffmpeg', ['-v', 'error', '-i', path, '-vf', `select=eq(n\\,${n})`, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-'], { maxBuffer: 1 << 28 });
  if (r.status !== 0) throw new Error(`ffmpeg cannot decode frame ${n} of ${path}: ${r.stderr}`);
  if (r.stdout.length !== width * height * 3) throw new Error(`ffmpeg gave ${r.stdout.length} bytes for frame ${n}, expected ${width * height * 3}`);
  return new Uint8Array(r.stdout);
}

/** Every frame of a video as RGB bytes, decoded by ffmpeg in one pass. */
export function decodeAllFrames(path: string, width: number, height: number): Uint8Array[] {
  const r = spawnSync('ffmpeg', ['-v', 'error', '-i', path, '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-'], { maxBuffer: 1 << 30 });
  if (r.status !== 0) throw new Error(`ffmpeg cannot decode ${path}: ${r.stderr}`);
  const size = width * height * 3;
  if (r.stdout.length % size !== 0) throw new Error(`ffmpeg gave ${r.stdout.length} bytes, not a whole number of ${width}×${height} frames`);
  return Array.from({ length: r.stdout.length / size }, (_, i) => new Uint8Array(r.stdout.subarray(i * size, (i + 1) * size)));
}

/** A PNG's pixels as RGB bytes. */
export function pngRgb(png: Uint8Array): { width: number; height: number; rgb: Uint8Array } {
  const image = decodePng(Buffer.from(png));
  const rgb = new Uint8Array(image.width * image.height * 3);
  for (let i = 0; i < image.width * image.height; i++) rgb.set(image.rgba.subarray(4 * i, 4 * i + 3), 3 * i);
  return { width: image.width, height: image.height, rgb };
}

/** Peak signal-to-noise ratio of two RGB images of one size, dB (Infinity when equal). */
export function psnr(a: Uint8Array, b: Uint8Array): number {
  if (a.length !== b.length) throw new Error(`images differ in size: ${a.length} vs ${b.length} bytes`);
  let sum = 0;
  for (let i = 0; i < a.length; i++) sum += (a[i]! - b[i]!) ** 2;
  const mse = sum / a.length;
  return mse === 0 ? Infinity : 10 * Math.log10((255 * 255) / mse);
}

/** RGB bytes → RGBA image for the pixel statistics of e2e/pixels.ts. */
export function rgbImage(rgb: Uint8Array, width: number, height: number): { width: number; height: number; rgba: Uint8Array } {
  const rgba = new Uint8Array(width * height * 4).fill(255);
  for (let i = 0; i < width * height; i++) rgba.set(rgb.subarray(3 * i, 3 * i + 3), 4 * i);
  return { width, height, rgba };
}
