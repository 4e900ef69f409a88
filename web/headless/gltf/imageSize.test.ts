import { describe, expect, it } from 'vitest';
import { imageSize } from './imageSize';
import { pngHeader } from './testing';

const bytes = (...parts: (number[] | string)[]) => new Uint8Array(parts.flatMap((p) => (typeof p === 'string' ? [...p].map((c) => c.charCodeAt(0)) : p)));
const le16 = (n: number) => [n & 0xff, n >> 8];
const le32 = (n: number) => [n & 0xff, (n >> 8) & 0xff, (n >> 16) & 0xff, n >>> 24];
const be32 = (n: number) => le32(n).reverse();

describe('imageSize', () => {
  it('reads PNG, GIF and BMP headers', () => {
    expect(imageSize(pngHeader(60000, 70000))).toMatchObject({ format: 'png', width: 60000, height: 70000, texels: 4.2e9 });
    expect(imageSize(bytes('GIF89a', le16(320), le16(200), [0, 0]))).toMatchObject({ format: 'gif', width: 320, height: 200 });
    expect(imageSize(bytes('BM', new Array(16).fill(0), le32(640), le32(-480 >>> 0), [0, 0]))).toMatchObject({ format: 'bmp', width: 640, height: 480 });
  });

  it('finds the JPEG frame header after application segments', () => {
    const app1 = [0xff, 0xe1, 0x00, 0x10, ...new Array(14).fill(7)];
    const sof2 = [0xff, 0xc2, 0x00, 0x11, 8, 0x03, 0x20, 0x05, 0x00, 3, 1, 0x22, 0, 2, 0x11, 1, 3, 0x11, 1];
    expect(imageSize(bytes([0xff, 0xd8], app1, [0xff], sof2))).toMatchObject({ format: 'jpeg', width: 1280, height: 800 });
    // A JPEG whose frame header is past what was read is refused, not waved through.
    expect(imageSize(bytes([0xff, 0xd8], app1))).toMatch(/JPEG whose size/);
  });

  it('reads the three WebP headers', () => {
    const riff = (chunk: string, body: number[]) => bytes('RIFF', le32(100), 'WEBP', chunk, le32(body.length), body);
    expect(imageSize(riff('VP8 ', [0, 0, 0, 0x9d, 0x01, 0x2a, ...le16(400), ...le16(300)]))).toMatchObject({ width: 400, height: 300 });
    const bits = (400 - 1) | ((300 - 1) << 14);
    expect(imageSize(riff('VP8L', [0x2f, ...le32(bits)]))).toMatchObject({ width: 400, height: 300 });
    expect(imageSize(riff('VP8X', [0, 0, 0, 0, ...le32(99999).slice(0, 3), ...le32(299).slice(0, 3)]))).toMatchObject({ width: 100000, height: 300 });
  });

  it('reads AVIF ispe and KTX2 headers (layers and faces count)', () => {
    const avif = bytes(be32(24), 'ftypavif', new Array(12).fill(0), be32(20), 'ispe', [0, 0, 0, 0], be32(5000), be32(4000));
    expect(imageSize(avif)).toMatchObject({ format: 'avif', width: 5000, height: 4000 });
    const ktx2 = bytes([0xab], 'KTX 20', [0xbb, 0x0d, 0x0a, 0x1a, 0x0a], le32(0), le32(1), le32(256), le32(128), le32(0), le32(2), le32(6), le32(9));
    expect(imageSize(ktx2)).toMatchObject({ format: 'ktx2', width: 256, height: 128, texels: 256 * 128 * 2 * 6 });
  });

  it('does not claim formats it does not know', () => {
    expect(imageSize(bytes('hello world, not an image'))).toBeUndefined();
    expect(imageSize(new Uint8Array(0))).toBeUndefined();
  });
});
