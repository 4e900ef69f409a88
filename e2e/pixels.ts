/**
 * Reading screenshots for e2e tests: a PNG decoder (Chromium's 8-bit RGB/RGBA screenshots,
 * inflated with fflate) and pixel statistics that tell a rendered scene from an empty canvas.
 */
import { unzlibSync } from 'fflate';
import type { Locator, Page } from '@playwright/test';

export interface Image { width: number; height: number; rgba: Uint8Array }

/** Decodes an 8-bit, non-interlaced RGB/RGBA PNG (what Chromium screenshots are). */
export function decodePng(png: Buffer): Image {
  let pos = 8;
  let width = 0, height = 0, channels = 0;
  const idat: Buffer[] = [];
  while (pos < png.length) {
    const length = png.readUInt32BE(pos);
    const type = png.toString('ascii', pos + 4, pos + 8);
    const data = png.subarray(pos + 8, pos + 8 + length);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      const [depth, colourType, , , interlace] = [data[8], data[9], data[10], data[11], data[12]];
      if (depth !== 8 || interlace !== 0 || (colourType !== 2 && colourType !== 6)) throw new Error(`Unsupported PNG (depth ${depth}, colour type ${colourType}, interlace ${interlace})`);
      channels = colourType === 6 ? 4 : 3;
    } else if (type === 'IDAT') idat.push(data);
    pos += 12 + length;
  }
  const raw = unzlibSync(Buffer.concat(idat));
  const stride = width * channels;
  const rows = new Uint8Array(height * stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)]!;
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const row = rows.subarray(y * stride, (y + 1) * stride);
    const up = y > 0 ? rows.subarray((y - 1) * stride, y * stride) : new Uint8Array(stride);
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? row[i - channels]! : 0;
      const b = up[i]!;
      const c = i >= channels ? up[i - channels]! : 0;
      let p: number;
      if (filter === 0) p = 0;
      else if (filter === 1) p = a;
      else if (filter === 2) p = b;
      else if (filter === 3) p = (a + b) >> 1;
      else {
        const e = a + b - c;
        const [pa, pb, pc] = [Math.abs(e - a), Math.abs(e - b), Math.abs(e - c)];
        p = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      row[i] = (src[i]! + p) & 0xff;
    }
  }
  const rgba = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; i++) {
    for (let k = 0; k < 3; k++) rgba[4 * i + k] = rows[i * channels + k]!;
    rgba[4 * i + 3] = channels === 4 ? rows[i * channels + 3]! : 255;
  }
  return { width, height, rgba };
}

export type Rgb = [number, number, number];

export interface PixelStats {
  /** Distinct colours after quantising each channel to 5 bits. */
  distinctColours: number;
  /** Share of pixels (0..1) in the most common quantised colour. */
  dominantShare: number;
  dominant: Rgb;
  /** Share of pixels farther than BACKGROUND_DISTANCE (L1, 0..765) from the dominant colour. */
  nonDominantShare: number;
  /** Mean colour of the central 10 % × 10 % patch. */
  centre: Rgb;
  /** Share of pixels with max channel ≥ 200 (glowing stars, lit surfaces). */
  brightShare: number;
}

/** L1 distance from the dominant colour beyond which a pixel counts as "something drawn". */
export const BACKGROUND_DISTANCE = 48;

export function stats(image: Image): PixelStats {
  const { width, height, rgba } = image;
  const n = width * height;
  const counts = new Map<number, number>();
  let bright = 0;
  for (let i = 0; i < n; i++) {
    const [r, g, b] = [rgba[4 * i]!, rgba[4 * i + 1]!, rgba[4 * i + 2]!];
    const q = ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);
    counts.set(q, (counts.get(q) ?? 0) + 1);
    if (Math.max(r, g, b) >= 200) bright++;
  }
  let best = 0, bestCount = 0;
  for (const [q, c] of counts) if (c > bestCount) [best, bestCount] = [q, c];
  const dominant: Rgb = [((best >> 10) << 3) + 4, (((best >> 5) & 31) << 3) + 4, ((best & 31) << 3) + 4];
  let far = 0;
  for (let i = 0; i < n; i++) {
    const d = Math.abs(rgba[4 * i]! - dominant[0]) + Math.abs(rgba[4 * i + 1]! - dominant[1]) + Math.abs(rgba[4 * i + 2]! - dominant[2]);
    if (d > BACKGROUND_DISTANCE) far++;
  }
  const sum = [0, 0, 0];
  let m = 0;
  for (let y = Math.floor(height * 0.45); y < Math.ceil(height * 0.55); y++) {
    for (let x = Math.floor(width * 0.45); x < Math.ceil(width * 0.55); x++) {
      for (let k = 0; k < 3; k++) sum[k]! += rgba[4 * (y * width + x) + k]!;
      m++;
    }
  }
  const centre = sum.map((s) => Math.round(s / m)) as Rgb;
  return { distinctColours: counts.size, dominantShare: bestCount / n, dominant, nonDominantShare: far / n, centre, brightShare: bright / n };
}

/** Pixels whose RGB differ between two same-sized images. */
export function differingPixels(a: Image, b: Image): number {
  let d = 0;
  for (let i = 0; i < a.width * a.height; i++) {
    if (a.rgba[4 * i] !== b.rgba[4 * i] || a.rgba[4 * i + 1] !== b.rgba[4 * i + 1] || a.rgba[4 * i + 2] !== b.rgba[4 * i + 2]) d++;
  }
  return d;
}

/** Saves a screenshot of a page (optionally clipped) or an element at `path` and decodes it. */
export async function screenshotImage(target: Page | Locator, path: string, clip?: { x: number; y: number; width: number; height: number }): Promise<{ png: Buffer; image: Image }> {
  const png = 'mouse' in target ? await target.screenshot({ path, clip }) : await target.screenshot({ path });
  return { png, image: decodePng(png) };
}

/** The viewport's clear colour (empty space), as screenshots show it. */
export const SPACE: Rgb = [36, 39, 45];
export const l1 = (a: Rgb, b: Rgb) => Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]) + Math.abs(a[2] - b[2]);
