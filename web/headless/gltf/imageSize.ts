/**
 * The pixel size of an image from its first bytes, so a texture that would decode to gigabytes
 * (a tiny PNG of 60000 × 60000 zeros) is refused before the browser decodes it. Reads the
 * headers of every format a glTF texture can have (PNG, JPEG; WebP, AVIF and KTX2 through
 * extensions) and of GIF and BMP, which browsers also decode.
 */

export interface ImageSize {
  format: 'png' | 'jpeg' | 'webp' | 'avif' | 'gif' | 'bmp' | 'ktx2';
  width: number;
  height: number;
  /** Texels of all layers, faces and depth slices of the top mip level (KTX2 arrays, cube maps). */
  texels: number;
}

/** `undefined`: not an image format browsers decode; a string: a recognised format whose size could not be read. */
export function imageSize(bytes: Uint8Array): ImageSize | string | undefined {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const ascii = (at: number, n: number) => String.fromCharCode(...bytes.subarray(at, at + n));
  const flat = (format: ImageSize['format'], width: number, height: number): ImageSize => ({ format, width, height, texels: width * height });
  const n = bytes.byteLength;
  if (n >= 24 && view.getUint32(0) === 0x89504e47 && view.getUint32(4) === 0x0d0a1a0a) {
    return ascii(12, 4) === 'IHDR' ? flat('png', view.getUint32(16), view.getUint32(20)) : 'a PNG without its IHDR header';
  }
  if (n >= 3 && bytes[0] === 0xff && bytes[1] === 0xd8 && bytes[2] === 0xff) return jpegSize(bytes, view);
  if (n >= 12 && ascii(0, 4) === 'RIFF' && ascii(8, 4) === 'WEBP') return webpSize(bytes, view);
  if (n >= 12 && ascii(4, 4) === 'ftyp' && /^avi[fs]$/.test(ascii(8, 4))) return avifSize(bytes, view);
  if (n >= 10 && /^GIF8[79]a$/.test(ascii(0, 6))) return flat('gif', view.getUint16(6, true), view.getUint16(8, true));
  if (n >= 26 && ascii(0, 2) === 'BM') return flat('bmp', Math.abs(view.getInt32(18, true)), Math.abs(view.getInt32(22, true)));
  if (n >= 44 && ascii(0, 12) === '\xabKTX 20\xbb\r\n\x1a\n') {
    const [width, height, depth, layers, faces] = [20, 24, 28, 32, 36].map((at) => view.getUint32(at, true)) as [number, number, number, number, number];
    return { format: 'ktx2', width, height, texels: width * Math.max(1, height) * Math.max(1, depth) * Math.max(1, layers) * Math.max(1, faces) };
  }
  return undefined;
}

/** JPEG: the first start-of-frame marker (SOF0–SOF15 except DHT C4, JPG C8, DAC CC) before the scan. */
function jpegSize(bytes: Uint8Array, view: DataView): ImageSize | string {
  let at = 2;
  while (at + 4 <= bytes.byteLength) {
    if (bytes[at] !== 0xff) return 'a JPEG with a damaged header';
    const marker = bytes[at + 1]!;
    if (marker === 0xff) {
      at++; // fill byte
      continue;
    }
    if (marker === 0xd8 || marker === 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {
      at += 2;
      continue;
    }
    if (marker === 0xda || marker === 0xd9) break; // scan data or end: no frame header before it
    if (marker >= 0xc0 && marker <= 0xcf && marker !== 0xc4 && marker !== 0xc8 && marker !== 0xcc) {
      if (at + 9 > bytes.byteLength) break;
      const height = view.getUint16(at + 5);
      const width = view.getUint16(at + 7);
      return { format: 'jpeg', width, height, texels: width * height };
    }
    at += 2 + view.getUint16(at + 2);
  }
  return 'a JPEG whose size is not in its first megabyte';
}

/** WebP: the lossy (VP8), lossless (VP8L) or extended (VP8X) header. */
function webpSize(bytes: Uint8Array, view: DataView): ImageSize | string {
  const chunk = String.fromCharCode(...bytes.subarray(12, 16));
  let width = 0;
  let height = 0;
  if (chunk === 'VP8 ' && bytes.byteLength >= 30) {
    width = view.getUint16(26, true) & 0x3fff;
    height = view.getUint16(28, true) & 0x3fff;
  } else if (chunk === 'VP8L' && bytes.byteLength >= 25) {
    const bits = view.getUint32(21, true);
    width = (bits & 0x3fff) + 1;
    height = ((bits >>> 14) & 0x3fff) + 1;
  } else if (chunk === 'VP8X' && bytes.byteLength >= 30) {
    const u24 = (at: number) => bytes[at]! | (bytes[at + 1]! << 8) | (bytes[at + 2]! << 16);
    width = u24(24) + 1;
    height = u24(27) + 1;
  } else return 'a WebP image with an unknown header';
  return { format: 'webp', width, height, texels: width * height };
}

/** AVIF: the largest `ispe` (image spatial extent) property in the header (a grid's output size). */
function avifSize(bytes: Uint8Array, view: DataView): ImageSize | string {
  let width = 0;
  let height = 0;
  for (let at = 4; at + 16 <= bytes.byteLength; at++) {
    if (bytes[at] === 0x69 && bytes[at + 1] === 0x73 && bytes[at + 2] === 0x70 && bytes[at + 3] === 0x65) {
      width = Math.max(width, view.getUint32(at + 8));
      height = Math.max(height, view.getUint32(at + 12));
    }
  }
  return width > 0 ? { format: 'avif', width, height, texels: width * height } : 'an AVIF image without a size property in its first megabyte';
}
