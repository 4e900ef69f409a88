/**
 * Bytes the pre-flight check may look into without reading a whole file: the GLB's BIN chunk,
 * a `data:` URI (decoded piecewise) or a file the user chose (a browser `File`, read by slice).
 */
import { base64ToBytes } from '../export/base64';

export interface ByteSource {
  /** Length in bytes. */
  readonly size: number;
  /** Up to `length` bytes from `offset` (fewer at the end). */
  read(offset: number, length: number): Promise<Uint8Array>;
}

export function bytesSource(bytes: Uint8Array): ByteSource {
  return { size: bytes.byteLength, read: async (offset, length) => bytes.subarray(offset, Math.min(bytes.byteLength, offset + length)) };
}

/** The bytes `[offset, offset + length)` of a source, as a source. */
export function sliceSource(source: ByteSource, offset: number, length: number): ByteSource {
  const size = Math.max(0, Math.min(length, source.size - offset));
  return { size, read: (at, n) => source.read(offset + at, Math.min(n, size - at)) };
}

const DATA_URI = /^data:([^,]*),/i;

/**
 * A `data:` URI's payload (RFC 2397): base64 decoded four characters at a time where it is
 * read, so a large embedded buffer is never decoded whole here; percent-encoded payloads
 * (rare) are decoded once. `undefined` for a malformed URI.
 */
export function dataUriSource(uri: string): ByteSource | undefined {
  const head = DATA_URI.exec(uri);
  if (!head) return undefined;
  const start = head[0].length;
  if (!/;base64$/i.test(head[1]!)) {
    let text: string;
    try {
      text = decodeURIComponent(uri.slice(start));
    } catch {
      return undefined;
    }
    return bytesSource(new TextEncoder().encode(text));
  }
  let end = uri.length;
  while (end > start && uri.charCodeAt(end - 1) === 61 /* = */) end--;
  const chars = end - start;
  if (chars % 4 === 1) return undefined;
  const size = Math.floor((chars * 3) / 4);
  return {
    size,
    async read(offset, length) {
      const first = Math.floor(offset / 3);
      const last = Math.min(Math.ceil((offset + length) / 3), Math.ceil(size / 3));
      const decoded = base64ToBytes(uri.slice(start + 4 * first, Math.min(end, start + 4 * last)));
      if (!decoded) throw new Error('an embedded data: URI is not valid base64');
      return decoded.subarray(offset - 3 * first, offset - 3 * first + length);
    },
  };
}
