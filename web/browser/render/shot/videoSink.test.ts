/**
 * VideoSink's streaming contract with a stand-in for WebCodecs (Node has none): frames are
 * handed to the encoder as they come, `add` waits while the encoder holds more than a few,
 * key frames every two seconds, packets reach the WebM muxer in order, and an encoder
 * failure surfaces as a message. The real encoder runs in e2e/render.spec.ts.
 */
import { afterEach, describe, expect, it } from 'vitest';
import { ALL_FORMATS, BufferSource, EncodedPacketSink, Input } from 'mediabunny';
import { renderFormat, type VideoFormat } from '../../../headless/renderOptions/renderOptions';
import { VideoSink } from './videoSink';

interface FakeFrame { timestamp: number; duration: number; closed: boolean }
/** Stands in for EncodedVideoChunk (mediabunny checks the class). */
class FakeChunk {}

/** Encodes nothing: turns each frame into a tiny packet when the test says so (`drain`). */
class FakeEncoder extends EventTarget {
  static last: FakeEncoder | null = null;
  static failAfter = Infinity;
  readonly queue: { frame: FakeFrame; keyFrame: boolean }[] = [];
  readonly keyFrames: boolean[] = [];
  state: 'configured' | 'closed' = 'configured';
  private emitted = 0;
  constructor(private readonly init: { output: (chunk: unknown, meta?: unknown) => void; error: (e: Error) => void }) {
    super();
    FakeEncoder.last = this;
  }
  static async isConfigSupported(config: { codec: string }) {
    return { supported: config.codec.startsWith('vp09'), config };
  }
  get encodeQueueSize(): number {
    return this.queue.length;
  }
  configure(): void {}
  encode(frame: FakeFrame, options: { keyFrame: boolean }): void {
    this.queue.push({ frame: { ...frame }, keyFrame: options.keyFrame });
    this.keyFrames.push(options.keyFrame);
  }
  /** Emits `n` queued frames as packets (and fails once `failAfter` frames came out). */
  drain(n = this.queue.length): void {
    for (let i = 0; i < n && this.queue.length > 0; i++) {
      const { frame, keyFrame } = this.queue.shift()!;
      if (this.emitted++ >= FakeEncoder.failAfter) {
        this.init.error(new Error('EncodingError: the codec stopped'));
        return;
      }
      const data = Uint8Array.of(keyFrame ? 1 : 0, this.emitted & 0xff);
      const chunk = Object.assign(new FakeChunk(), { type: keyFrame ? 'key' : 'delta', timestamp: frame.timestamp, duration: frame.duration, byteLength: data.length, copyTo: (d: Uint8Array) => d.set(data) });
      this.init.output(chunk, this.emitted === 1 ? { decoderConfig: { codec: 'vp09.00.10.08', codedWidth: 64, codedHeight: 36 } } : undefined);
      this.dispatchEvent(new Event('dequeue'));
    }
  }
  async flush(): Promise<void> {
    this.drain();
  }
  close(): void {
    this.state = 'closed';
  }
}

class FakeVideoFrame implements FakeFrame {
  closed = false;
  timestamp: number;
  duration: number;
  constructor(_data: Uint8Array, init: { timestamp: number; duration: number }) {
    this.timestamp = init.timestamp;
    this.duration = init.duration;
  }
  close(): void {
    this.closed = true;
  }
}

const globals = globalThis as Record<string, unknown>;
globals.VideoEncoder = FakeEncoder;
globals.VideoFrame = FakeVideoFrame;
globals.EncodedVideoChunk = FakeChunk;
globals.EncodedAudioChunk = class {};
afterEach(() => (FakeEncoder.failAfter = Infinity));

const WEBM = renderFormat('webm-vp9') as VideoFormat;
const spec = (frameCount: number) => ({ format: WEBM, width: 64, height: 36, fps: 30, frameCount, bitrate: 1e5 });
const pixels = new Uint8Array(64 * 36 * 4);
/** Resolves to true when `p` settled within a few turns of the event loop. */
async function settles(p: Promise<unknown>): Promise<boolean> {
  let done = false;
  void p.then(() => (done = true), () => (done = true));
  for (let i = 0; i < 5; i++) await new Promise((r) => setTimeout(r, 0));
  return done;
}

describe('VideoSink', () => {
  it('streams: add waits while the encoder holds more than 4 frames and resumes when it dequeues', async () => {
    const sink = await VideoSink.create(spec(130));
    const encoder = FakeEncoder.last!;
    for (let i = 0; i < 4; i++) await sink.add(pixels, i);
    expect(encoder.encodeQueueSize).toBe(4);
    const fifth = sink.add(pixels, 4);
    expect(await settles(fifth), 'add returned while 5 frames wait in the encoder').toBe(false);
    encoder.drain(1);
    expect(await settles(fifth)).toBe(true);
    for (let i = 5; i < 130; i++) {
      const added = sink.add(pixels, i);
      encoder.drain(1);
      await added;
    }
    expect(encoder.keyFrames.flatMap((k, i) => (k ? [i] : []))).toEqual([0, 60, 120]);
    const file = await sink.finish();
    const input = new Input({ source: new BufferSource(new Uint8Array(await file.arrayBuffer())), formats: ALL_FORMATS });
    const track = (await input.getPrimaryVideoTrack())!;
    const stamps: number[] = [];
    for await (const packet of new EncodedPacketSink(track).packets()) stamps.push(Math.round(packet.timestamp * 30));
    expect(stamps).toEqual(Array.from({ length: 130 }, (_, i) => i));
    expect(file.type).toBe('video/webm');
  });

  it('reports an encoder failure as a message on the next add, and cancel drops the file', async () => {
    FakeEncoder.failAfter = 3;
    const sink = await VideoSink.create(spec(10));
    const encoder = FakeEncoder.last!;
    for (let i = 0; i < 4; i++) await sink.add(pixels, i);
    encoder.drain();
    await expect(sink.add(pixels, 4)).rejects.toThrow('the video encoder failed: EncodingError: the codec stopped');
    await sink.cancel();
    expect(encoder.state).toBe('closed');
    await sink.cancel(); // twice is fine
  });

  it('refuses a configuration the encoder does not support, naming format and size', async () => {
    await expect(VideoSink.create({ ...spec(10), format: renderFormat('mp4-avc') as VideoFormat })).rejects.toThrow('this browser cannot encode MP4 (H.264) at 64×36 (avc1.64001e)');
  });
});
