/**
 * Frames → WebCodecs VideoEncoder → mediabunny muxer (MP4 or WebM) → a file of
 * Blob pieces (blobFile.ts), streaming: each frame is encoded as it arrives
 * and the encoded packets are muxed as they come out, so only a few frames are
 * ever held (at most MAX_ENCODE_QUEUE waiting in the encoder).
 *
 * Key frames every ~2 s (renderOptions keyFrameInterval). MP4 reserves room for
 * its index at the start (`fastStart: 'reserve'`, sized by the frame count), so
 * the file plays while it downloads and seeks at once.
 *
 * Transparent WebM (VP9): WebCodecs encodes no alpha, so — as WebM stores it
 * (Matroska BlockAdditions, what libvpx and browsers decode) — a second
 * encoder codes the alpha plane as the luma of a grey I420 picture, wired in
 * series after the colour encoder (each alpha frame is a key frame exactly
 * when its colour frame is one), and each packet carries its alpha packet as
 * side data. 360° files get their spherical metadata after muxing
 * (sphericalMetadata.ts).
 */
import { EncodedPacket, EncodedVideoPacketSource, Mp4OutputFormat, Output, StreamTarget, WebMOutputFormat } from 'mediabunny';
import { errorMessage } from '../../../headless/model/errors';
import { BlobFile } from './blobFile';
import { codecString } from '../../../headless/renderOptions/codecLevels';
import type { FrameSink, SinkSpec } from './frameSink';
import { keyFrameInterval, type VideoFormat } from '../../../headless/renderOptions/renderOptions';
import { withSphericalMetadata } from '../../../headless/renderOptions/sphericalMetadata';

/** Frames the encoder may hold before `add` waits for it. */
const MAX_ENCODE_QUEUE = 4;
/** Muxer writes are gathered into pieces of this many bytes. */
const WRITE_CHUNK_BYTES = 2 ** 21;

export interface VideoSinkSpec extends SinkSpec {
  format: VideoFormat;
  /** Target bitrate, bits per second. */
  bitrate: number;
  /** Keep the pixels' alpha (WebM VP9 only; renderLook lookProblem refuses the others). */
  alpha?: boolean;
  /** Mark the file as a mono equirectangular 360° video. */
  spherical?: boolean;
}

/** The VideoEncoder configuration for `spec`; null when no level of the codec holds the size. */
export function encoderConfig(spec: Omit<VideoSinkSpec, 'frameCount'>): VideoEncoderConfig | null {
  const { format, width, height, fps, bitrate } = spec;
  const codec = codecString(format.codec, width, height, fps, bitrate);
  if (!codec) return null;
  const config: VideoEncoderConfig = { codec, width, height, bitrate, framerate: fps, bitrateMode: 'variable', latencyMode: 'quality' };
  if (format.codec === 'avc') config.avc = { format: 'avc' };
  return config;
}

export class VideoSink implements FrameSink {
  private readonly file = new BlobFile();
  private readonly encoder: VideoEncoder;
  /** The alpha plane's encoder (transparent renders). */
  private readonly alphaEncoder: VideoEncoder | null = null;
  /** Alpha planes waiting for their colour frame to come out of the encoder. */
  private readonly alphaPlanes: Uint8Array[] = [];
  /** Colour packets waiting for their alpha packet. */
  private readonly colourPackets: { chunk: EncodedVideoChunk; meta: EncodedVideoChunkMetadata | undefined }[] = [];
  private readonly output: Output;
  private readonly source: EncodedVideoPacketSource;
  private readonly keyInterval: number;
  /** Muxing of the packets handed out so far, in order. */
  private muxing: Promise<void> = Promise.resolve();
  private failure: Error | null = null;
  private wakeUp: (() => void) | null = null;
  private added = 0;
  private closed = false;

  /** Creates, checks and starts the encoder and the muxer; rejects with a message when the browser cannot. */
  static async create(spec: VideoSinkSpec): Promise<VideoSink> {
    if (typeof VideoEncoder === 'undefined') throw new Error('this browser has no WebCodecs VideoEncoder; render a PNG sequence instead');
    const config = encoderConfig(spec);
    if (!config) throw new Error(`${spec.format.label} has no level for ${spec.width}×${spec.height} at ${spec.fps} fps`);
    const support = await VideoEncoder.isConfigSupported(config);
    if (!support.supported) throw new Error(`this browser cannot encode ${spec.format.label} at ${spec.width}×${spec.height} (${config.codec})`);
    const sink = new VideoSink(spec, config);
    await sink.output.start();
    return sink;
  }

  private constructor(
    private readonly spec: VideoSinkSpec,
    config: VideoEncoderConfig,
  ) {
    this.keyInterval = keyFrameInterval(spec.fps);
    const format = spec.format.container === 'mp4' ? new Mp4OutputFormat({ fastStart: 'reserve' }) : new WebMOutputFormat();
    this.output = new Output({ format, target: new StreamTarget(this.file.writable(), { chunked: true, chunkSize: WRITE_CHUNK_BYTES }) });
    this.source = new EncodedVideoPacketSource(spec.format.codec);
    this.output.addVideoTrack(this.source, { frameRate: spec.fps, maximumPacketCount: spec.frameCount, ...(spec.alpha ? { canBeTransparent: true } : {}) });
    this.encoder = new VideoEncoder({
      output: (chunk, meta) => {
        if (this.alphaEncoder) this.encodeAlpha(chunk, meta);
        else this.mux(chunk, null, meta);
      },
      error: (e) => this.fail(`the video encoder failed: ${errorMessage(e)}`),
    });
    this.encoder.configure(config);
    this.encoder.addEventListener('dequeue', () => this.wake());
    if (spec.alpha) {
      this.alphaEncoder = new VideoEncoder({
        output: (alpha) => {
          const colour = this.colourPackets.shift();
          if (colour) this.mux(colour.chunk, alpha, colour.meta);
        },
        error: (e) => this.fail(`the alpha encoder failed: ${errorMessage(e)}`),
      });
      this.alphaEncoder.configure(config);
      this.alphaEncoder.addEventListener('dequeue', () => this.wake());
    }
  }

  private mux(chunk: EncodedVideoChunk, alpha: EncodedVideoChunk | null, meta: EncodedVideoChunkMetadata | undefined): void {
    let sideData: { alpha?: Uint8Array } | undefined;
    if (alpha) {
      const bytes = new Uint8Array(alpha.byteLength);
      alpha.copyTo(bytes);
      sideData = { alpha: bytes };
    }
    const packet = EncodedPacket.fromEncodedChunk(chunk, sideData);
    this.muxing = this.muxing.then(() => (this.failure ? undefined : this.source.add(packet, meta))).catch((e: unknown) => this.fail(`the muxer failed: ${errorMessage(e)}`));
  }

  /** The colour frame `chunk` came out: encode its alpha plane (a key frame when it is one). */
  private encodeAlpha(chunk: EncodedVideoChunk, meta: EncodedVideoChunkMetadata | undefined): void {
    const plane = this.alphaPlanes.shift();
    if (!plane || !this.alphaEncoder || this.alphaEncoder.state !== 'configured') return;
    const { width, height } = this.spec;
    const frame = new VideoFrame(plane, { format: 'I420', codedWidth: width, codedHeight: height, timestamp: chunk.timestamp, duration: chunk.duration ?? undefined });
    try {
      this.alphaEncoder.encode(frame, { keyFrame: chunk.type === 'key' });
    } finally {
      frame.close();
    }
    this.colourPackets.push({ chunk, meta });
  }

  /** Alpha as the luma of a grey I420 picture: Y = alpha, U = V = 128. */
  private alphaPlane(pixels: Uint8Array): Uint8Array {
    const { width, height } = this.spec;
    const luma = width * height;
    const plane = new Uint8Array(luma + 2 * (width / 2) * (height / 2)).fill(128, luma);
    for (let i = 0; i < luma; i++) plane[i] = pixels[4 * i + 3]!;
    return plane;
  }

  private fail(message: string): void {
    this.failure ??= new Error(message);
    this.wake();
  }

  private wake(): void {
    const wake = this.wakeUp;
    this.wakeUp = null;
    wake?.();
  }

  private throwIfFailed(): void {
    if (this.failure) throw this.failure;
  }

  async add(pixels: Uint8Array, _frameNumber: number): Promise<void> {
    this.throwIfFailed();
    const { width, height, fps } = this.spec;
    const frameUs = 1e6 / fps;
    const frame = new VideoFrame(pixels, {
      format: 'RGBX',
      codedWidth: width,
      codedHeight: height,
      timestamp: Math.round(this.added * frameUs),
      duration: Math.round(frameUs),
    });
    if (this.alphaEncoder) this.alphaPlanes.push(this.alphaPlane(pixels));
    try {
      this.encoder.encode(frame, { keyFrame: this.added % this.keyInterval === 0 });
    } finally {
      frame.close();
    }
    this.added++;
    // Backpressure: wait while the encoders hold more than a few frames.
    while ((this.encoder.encodeQueueSize > MAX_ENCODE_QUEUE || (this.alphaEncoder?.encodeQueueSize ?? 0) > MAX_ENCODE_QUEUE) && !this.failure) {
      await new Promise<void>((resolve) => (this.wakeUp = resolve));
    }
    this.throwIfFailed();
  }

  async finish(): Promise<Blob> {
    this.throwIfFailed();
    try {
      await this.encoder.flush();
      await this.alphaEncoder?.flush();
    } catch (e) {
      this.fail(`the video encoder failed: ${errorMessage(e)}`);
    }
    await this.muxing;
    this.throwIfFailed();
    this.encoder.close();
    this.alphaEncoder?.close();
    this.closed = true;
    await this.output.finalize();
    const file = this.file.toBlob(this.spec.format.mimeType);
    return this.spec.spherical ? withSphericalMetadata(file, this.spec.format.container) : file;
  }

  async cancel(): Promise<void> {
    if (!this.closed && this.encoder.state !== 'closed') this.encoder.close();
    if (!this.closed && this.alphaEncoder && this.alphaEncoder.state !== 'closed') this.alphaEncoder.close();
    this.closed = true;
    this.failure ??= new Error('the render was cancelled');
    this.wake();
    if (this.output.state !== 'finalized' && this.output.state !== 'canceled') await this.output.cancel().catch(() => undefined);
    this.file.discard();
  }
}
