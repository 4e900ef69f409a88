/**
 * Frames → PNG (the browser's own encoder, lossless) → a streaming ZIP (fflate,
 * stored entries: PNG is compressed already) of `frame_0000.png` … named by
 * document frame number, for compositing tools. The ZIP is built piece by
 * piece into Blobs, a couple of PNGs encode while the next frame renders.
 *
 * Reproducible: the same pixels give the same bytes (every entry carries one
 * fixed date, DOS_EPOCH), so two renders of a document are identical files.
 */
import { Zip, ZipPassThrough } from 'fflate';
import type { FrameSink, SinkSpec } from './frameSink';

/** The date stamped on every entry: 1980-01-01 00:00, the earliest a ZIP can store. */
const DOS_EPOCH = new Date(1980, 0, 1);
/** PNG encodes running at once. */
const MAX_PENDING_PNGS = 2;
/** ZIP without Zip64 (what fflate writes) ends at 4 GiB; stop short of it with a clear message. */
const MAX_ZIP_BYTES = 2 ** 32 - 2 ** 24;

type AnyCanvas = OffscreenCanvas | HTMLCanvasElement;

/** A 2D canvas that turns RGBA pixels into PNG files, sized `width`×`height`. */
export class PngEncoder {
  private readonly canvas: AnyCanvas;
  private readonly context: OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D;

  constructor(readonly width: number, readonly height: number) {
    this.canvas = typeof OffscreenCanvas !== 'undefined' ? new OffscreenCanvas(width, height) : Object.assign(document.createElement('canvas'), { width, height });
    const context = this.canvas.getContext('2d') as OffscreenCanvasRenderingContext2D | CanvasRenderingContext2D | null;
    if (!context) throw new Error('this browser cannot create a 2D canvas to write PNG files');
    this.context = context;
  }

  /** Starts encoding `pixels` (RGBA, top row first; copied at once) and resolves with the PNG. */
  encode(pixels: Uint8Array): Promise<Blob> {
    const { width, height } = this;
    const data = new Uint8ClampedArray(pixels.buffer, pixels.byteOffset, 4 * width * height);
    this.context.putImageData(new ImageData(new Uint8ClampedArray(data), width, height), 0, 0);
    // Both take a snapshot of the canvas now; the next putImageData cannot change this PNG.
    if ('convertToBlob' in this.canvas) return this.canvas.convertToBlob({ type: 'image/png' });
    const canvas = this.canvas;
    return new Promise((resolve, reject) => canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the browser could not write a PNG'))), 'image/png'));
  }
}

/** `frame_0042.png`: the frame number, at least four digits. */
export function pngEntryName(frameNumber: number, lastFrameNumber: number): string {
  const digits = Math.max(4, String(lastFrameNumber).length);
  return `frame_${String(frameNumber).padStart(digits, '0')}.png`;
}

export class PngZipSink implements FrameSink {
  private readonly encoder: PngEncoder;
  private readonly zip: Zip;
  private parts: Blob[] = [];
  private bytes = 0;
  private failure: Error | null = null;
  /** Entries are added in frame order; each link waits for its PNG. */
  private chain: Promise<void> = Promise.resolve();
  private pending: Promise<void>[] = [];
  private finished = false;

  constructor(
    spec: SinkSpec,
    private readonly lastFrameNumber: number,
  ) {
    this.encoder = new PngEncoder(spec.width, spec.height);
    this.zip = new Zip((error, data) => {
      if (error) this.failure ??= new Error(`the ZIP writer failed: ${error.message}`);
      else this.push(data);
    });
  }

  private push(data: Uint8Array): void {
    this.bytes += data.length;
    if (this.bytes > MAX_ZIP_BYTES) this.failure ??= new Error('the PNG sequence would exceed the 4 GB a ZIP file can hold; render fewer frames or a smaller size');
    else this.parts.push(new Blob([new Uint8Array(data)]));
  }

  async add(pixels: Uint8Array, frameNumber: number): Promise<void> {
    if (this.failure) throw this.failure;
    const png = this.encoder.encode(pixels);
    const name = pngEntryName(frameNumber, this.lastFrameNumber);
    this.chain = this.chain.then(async () => {
      const bytes = new Uint8Array(await (await png).arrayBuffer());
      if (this.failure) return;
      const entry = new ZipPassThrough(name);
      entry.mtime = DOS_EPOCH;
      this.zip.add(entry);
      entry.push(bytes, true);
    });
    const done = this.chain.catch((e: unknown) => {
      this.failure ??= e instanceof Error ? e : new Error(String(e));
    });
    this.pending.push(done);
    if (this.pending.length >= MAX_PENDING_PNGS) await this.pending.shift();
    if (this.failure) throw this.failure;
  }

  async finish(): Promise<Blob> {
    await this.chain.catch(() => undefined);
    if (this.failure) throw this.failure;
    this.zip.end();
    if (this.failure) throw this.failure;
    this.finished = true;
    return new Blob(this.parts, { type: 'application/zip' });
  }

  async cancel(): Promise<void> {
    this.failure ??= new Error('the render was cancelled');
    if (!this.finished) this.zip.terminate();
    await this.chain.catch(() => undefined);
    this.parts = [];
  }
}
