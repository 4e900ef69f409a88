/** What a point-cloud reader hands to the cloud builder: f64 positions and optional sRGB colours. */
export interface DecodedPoints {
  /** x, y, z per point, scene units, f64 (a LiDAR cloud at 5e6 m keeps its millimetres). */
  positions: Float64Array;
  /** r, g, b per point as sRGB bytes, or null when the file has no colour. */
  colors: Uint8Array | null;
  count: number;
}

/** Looks for `marker` (ASCII) in the first `limit` bytes of `bytes`; the index just past it, or -1. */
export function findAscii(bytes: Uint8Array, marker: string, limit: number): number {
  const codes = Array.from(marker, (c) => c.charCodeAt(0));
  const end = Math.min(bytes.length, limit) - codes.length;
  outer: for (let i = 0; i <= end; i++) {
    for (let j = 0; j < codes.length; j++) if (bytes[i + j] !== codes[j]) continue outer;
    return i + codes.length;
  }
  return -1;
}

/** Largest header a reader looks through before deciding the file is not what it says (64 KiB). */
export const MAX_HEADER_BYTES = 64 * 1024;
