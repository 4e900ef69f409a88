/**
 * What a splat scene may cost before the editor refuses it (checked on the file's header,
 * before Spark decodes anything). Documented for users in docs/formats.md, "Opening scenes".
 */
import { formatBytes } from '../gltf/limits';

const MiB = 1024 * 1024;
const GiB = 1024 * MiB;

/** A splat or point file larger than this is refused unread (captures of 100–500 MB are common). */
export const MAX_SPLAT_FILE_BYTES = 1 * GiB;

/** Gaussians in one file. Spark's sort and its GPU textures stay interactive below this. */
export const MAX_SPLATS = 10_000_000;

/**
 * Memory the decoded splats may take in the browser: Spark's packed form (16 bytes a splat) plus
 * its spherical-harmonic textures (8, 24, 40 bytes a splat for degrees 1, 2, 3), and the sort's
 * buffers (8 bytes a splat).
 */
export const MAX_DECODED_SPLAT_BYTES = 1 * GiB;

/** Bytes of Spark's decoded form per splat, by SH degree (see MAX_DECODED_SPLAT_BYTES). */
export function decodedBytesPerSplat(shDegree: number): number {
  const sh = [0, 8, 24, 40][Math.min(3, Math.max(0, shDegree))]!;
  return 16 + sh + 8;
}

/** Throws an Error naming the limit when a file of `count` splats at `shDegree` is past one. */
export function checkSplatBudget(count: number, shDegree: number): void {
  if (count > MAX_SPLATS) throw new Error(`It holds ${count.toLocaleString('en-US')} splats; the editor opens at most ${MAX_SPLATS.toLocaleString('en-US')} splats.`);
  const decoded = count * decodedBytesPerSplat(shDegree);
  if (decoded > MAX_DECODED_SPLAT_BYTES) {
    throw new Error(`Its ${count.toLocaleString('en-US')} splats (SH degree ${shDegree}) would take ${formatBytes(decoded)} once decoded; the editor's limit is ${formatBytes(MAX_DECODED_SPLAT_BYTES)} of decoded splats. Reduce the SH degree or the splat count (e.g. splat-transform -H 1).`);
  }
}
