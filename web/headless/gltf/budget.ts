/**
 * The running total of memory a scene will take once decoded (limits.ts, MAX_DECODED_BYTES).
 * Each check adds what it knows; the first addition past the limit refuses the file, naming the
 * largest part, before anything is allocated.
 */
import { formatBytes, MAX_DECODED_BYTES } from './limits';
import { fail } from './shape';

export class DecodeBudget {
  total = 0;
  private largest = { bytes: 0, what: '' };

  constructor(private readonly limit = MAX_DECODED_BYTES) {}

  /** Adds `bytes` for `what` (e.g. "accessors[0] (1,000,000,000 × 12 bytes)"). */
  add(bytes: number, what: string): void {
    this.total += bytes;
    if (bytes > this.largest.bytes) this.largest = { bytes, what };
    if (this.total > this.limit) {
      fail(`Opening it would take ${formatBytes(this.total)} of memory or more (the largest part: ${this.largest.what}, ${formatBytes(this.largest.bytes)}); the editor opens scenes of at most ${formatBytes(this.limit)} decoded.`);
    }
  }
}

/** `1,000,000,000` — counts in messages. */
export const count = (n: number): string => n.toLocaleString('en-US');
