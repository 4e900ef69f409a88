/**
 * What a point-cloud file may cost, checked from its header before anything is decoded,
 * and the messages that name the limit a file passes. Sizes in bytes, counts in points.
 */

/** Largest point-cloud file accepted (1 GiB): the bytes are held in memory while decoding. */
export const MAX_POINT_CLOUD_FILE_BYTES = 1024 ** 3;
/** Most points in one cloud (20 million): about 300 MB of GPU memory and a frame of a few hundred ms on an integrated GPU. */
export const MAX_POINT_CLOUD_POINTS = 20_000_000;
/** Most memory decoding may take (1 GiB), estimated from the header: the decoder's own arrays plus ours. */
export const MAX_POINT_CLOUD_DECODED_BYTES = 1024 ** 3;

/**
 * Memory one point costs once built, bytes: f64 positions while the index is built (24), the
 * chunk-local f32 positions the GPU reads (12), sRGB colour (3, or 0 without colour), and
 * the index's share (≈ 1).
 */
export function builtBytesPerPoint(hasColour: boolean): number {
  return 24 + 12 + (hasColour ? 3 : 0) + 1;
}

/** "1,234,567" */
export function formatCount(n: number): string {
  return Math.round(n).toLocaleString('en-US');
}

/** "512 MB", "1.5 GB", "900 bytes" (decimal units, as file managers show them). */
export function formatBytes(bytes: number): string {
  if (bytes < 1000) return `${bytes} bytes`;
  const units = ['kB', 'MB', 'GB', 'TB'];
  let value = bytes / 1000;
  let unit = 0;
  while (value >= 1000 && unit < units.length - 1) {
    value /= 1000;
    unit++;
  }
  return `${value >= 100 ? Math.round(value) : value.toFixed(1).replace(/\.0$/, '')} ${units[unit]}`;
}

/** Throws the "file too large" error for a file of `bytes` bytes beyond MAX_POINT_CLOUD_FILE_BYTES. */
export function checkFileBytes(fileName: string, bytes: number): void {
  if (bytes > MAX_POINT_CLOUD_FILE_BYTES) {
    throw new Error(`${fileName} is ${formatBytes(bytes)}; the limit for a point-cloud file is ${formatBytes(MAX_POINT_CLOUD_FILE_BYTES)} (file size).`);
  }
}

/**
 * Throws when `count` points pass MAX_POINT_CLOUD_POINTS or decoding them would take more than
 * MAX_POINT_CLOUD_DECODED_BYTES (`decodedBytes`, the reader's estimate).
 */
export function checkPointBudget(fileName: string, count: number, decodedBytes: number): void {
  if (count > MAX_POINT_CLOUD_POINTS) {
    throw new Error(`${fileName} has ${formatCount(count)} points; the limit is ${formatCount(MAX_POINT_CLOUD_POINTS)} points (point count).`);
  }
  if (decodedBytes > MAX_POINT_CLOUD_DECODED_BYTES) {
    throw new Error(
      `${fileName} would take ${formatBytes(decodedBytes)} of memory to decode (${formatCount(count)} points); the limit is ${formatBytes(MAX_POINT_CLOUD_DECODED_BYTES)} (decoded memory).`,
    );
  }
}

/** The error for a file whose data ends before its header's promise. */
export function truncatedError(fileName: string, declared: number, found: number): Error {
  return new Error(`${fileName} is truncated: its header declares ${formatCount(declared)} points but the file holds ${formatCount(found)}.`);
}
