/**
 * Averages rendered pictures in linear light: the sub-frames of motion blur
 * and the k × k pixel blocks of supersampling, then writes the mean as 8-bit
 * sRGB RGBA, top row first.
 *
 * Input: what WebGL's readPixels returns from the frame renderer's canvas —
 * RGBA bytes, bottom row first, sRGB-encoded (the renderer's output colour
 * space) and premultiplied by alpha (the canvas has an alpha channel; a pixel
 * half covered by an object over the cleared, transparent background reads
 * (c·a, a)). Each byte is decoded to linear light (IEC 61966-2-1), the colour
 * kept premultiplied, so averaging is the physically right box filter; the
 * result is un-premultiplied (straight alpha, what PNG and WebM alpha store)
 * and encoded back to sRGB.
 *
 * Opaque renders (`transparent` false) write alpha 255 whatever the canvas held.
 */

/** sRGB byte → linear light, 0 … 1. */
const DECODE = Float32Array.from({ length: 256 }, (_, v) => srgbToLinear(v / 255));
/** Entries of the linear → sRGB byte table: fine enough that the darkest step (slope 12.92) is below a byte. */
const ENCODE_STEPS = 16384;
const ENCODE = Uint8Array.from({ length: ENCODE_STEPS + 1 }, (_, i) => Math.round(255 * linearToSrgb(i / ENCODE_STEPS)));

export function srgbToLinear(s: number): number {
  return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
}

export function linearToSrgb(l: number): number {
  return l <= 0.0031308 ? 12.92 * l : 1.055 * l ** (1 / 2.4) - 0.055;
}

/** Linear 0 … 1 (clamped) → sRGB byte. */
export function encodeSrgb(l: number): number {
  return ENCODE[Math.round(Math.min(1, Math.max(0, l)) * ENCODE_STEPS)]!;
}

export class LinearAccumulator {
  /** Premultiplied linear RGB and alpha per output pixel, bottom row first (as read). */
  private readonly sum: Float32Array;
  private weight = 0;

  constructor(
    readonly width: number,
    readonly height: number,
  ) {
    this.sum = new Float32Array(4 * width * height);
  }

  /** Starts a new frame. */
  clear(): void {
    this.sum.fill(0);
    this.weight = 0;
  }

  /**
   * Adds one picture of `factor`·width × `factor`·height pixels (readPixels order); each
   * factor × factor block lands on one output pixel.
   */
  add(pixels: Uint8Array, factor: number): void {
    const { width, height, sum } = this;
    const bigWidth = width * factor;
    if (pixels.length < 4 * bigWidth * height * factor) throw new RangeError(`LinearAccumulator.add: ${pixels.length} bytes is not a ${bigWidth}×${height * factor} picture`);
    for (let by = 0; by < height * factor; by++) {
      const rowOut = ((by / factor) | 0) * width;
      let i = 4 * by * bigWidth;
      for (let bx = 0; bx < bigWidth; bx++, i += 4) {
        const o = 4 * (rowOut + ((bx / factor) | 0));
        const a = pixels[i + 3]!;
        if (a === 255) {
          sum[o] = sum[o]! + DECODE[pixels[i]!]!;
          sum[o + 1] = sum[o + 1]! + DECODE[pixels[i + 1]!]!;
          sum[o + 2] = sum[o + 2]! + DECODE[pixels[i + 2]!]!;
          sum[o + 3] = sum[o + 3]! + 1;
        } else if (a > 0) {
          // Premultiplied sRGB (c·a, a): decode c = v / a, then premultiply in linear light.
          const alpha = a / 255;
          sum[o] = sum[o]! + srgbToLinear(Math.min(1, pixels[i]! / a)) * alpha;
          sum[o + 1] = sum[o + 1]! + srgbToLinear(Math.min(1, pixels[i + 1]! / a)) * alpha;
          sum[o + 2] = sum[o + 2]! + srgbToLinear(Math.min(1, pixels[i + 2]! / a)) * alpha;
          sum[o + 3] = sum[o + 3]! + alpha;
        }
      }
    }
    this.weight += factor * factor;
  }

  /** The mean of everything added, RGBA top row first, into `out` (straight alpha; alpha 255 unless `transparent`). */
  resolve(out: Uint8Array, transparent: boolean): Uint8Array {
    const { width, height, sum } = this;
    if (this.weight === 0) throw new Error('LinearAccumulator.resolve: nothing was added');
    const scale = 1 / this.weight;
    for (let y = 0; y < height; y++) {
      let i = 4 * (height - 1 - y) * width;
      let o = 4 * y * width;
      for (let x = 0; x < width; x++, i += 4, o += 4) {
        const alpha = sum[i + 3]! * scale;
        if (transparent) {
          if (alpha <= 0) {
            out[o] = out[o + 1] = out[o + 2] = out[o + 3] = 0;
            continue;
          }
          const straight = scale / alpha;
          out[o] = encodeSrgb(sum[i]! * straight);
          out[o + 1] = encodeSrgb(sum[i + 1]! * straight);
          out[o + 2] = encodeSrgb(sum[i + 2]! * straight);
          out[o + 3] = Math.round(Math.min(1, alpha) * 255);
        } else {
          out[o] = encodeSrgb(sum[i]! * scale);
          out[o + 1] = encodeSrgb(sum[i + 1]! * scale);
          out[o + 2] = encodeSrgb(sum[i + 2]! * scale);
          out[o + 3] = 255;
        }
      }
    }
    return out;
  }
}
