/**
 * A file assembled from positioned writes, held as Blob pieces: the muxer
 * (mediabunny's StreamTarget) writes media data in order and now and then
 * goes back to patch a header (MP4's reserved `moov`, WebM's segment size).
 *
 * Each write becomes a Blob at once, so the bytes leave the JavaScript heap
 * (the browser keeps blob data in its own storage and spills large ones to
 * disk); a patch splits the pieces it overlaps with `Blob.slice` (no copy).
 * The finished file is one Blob made of the pieces, in order.
 */

/** One positioned write, as mediabunny's StreamTarget hands it over. */
export interface PositionedWrite {
  data: Uint8Array;
  position: number;
}

interface Piece {
  start: number;
  blob: Blob;
}

const end = (p: Piece) => p.start + p.blob.size;

export class BlobFile {
  /** Non-overlapping pieces sorted by start. */
  private pieces: Piece[] = [];
  private discarded = false;

  /** Bytes from 0 to the end of the last write. */
  get size(): number {
    const last = this.pieces[this.pieces.length - 1];
    return last ? end(last) : 0;
  }

  /** Writes `data` at `position`; later writes win where they overlap earlier ones. Gaps read as zeros. */
  write({ data, position }: PositionedWrite): void {
    if (this.discarded) throw new Error('BlobFile: write after discard');
    if (!Number.isInteger(position) || position < 0) throw new RangeError(`BlobFile: bad position ${position}`);
    if (data.length === 0) return;
    // Copy: the writer may reuse its buffer after the call.
    const piece: Piece = { start: position, blob: new Blob([new Uint8Array(data)]) };
    const last = this.pieces[this.pieces.length - 1];
    if (!last || position >= end(last)) {
      if (last && position > end(last)) this.pieces.push({ start: end(last), blob: new Blob([new Uint8Array(position - end(last))]) });
      this.pieces.push(piece);
      return;
    }
    this.patch(piece);
  }

  private patch(piece: Piece): void {
    const from = piece.start;
    const to = end(piece);
    const kept: Piece[] = [];
    for (const p of this.pieces) {
      if (end(p) <= from || p.start >= to) {
        kept.push(p);
        continue;
      }
      if (p.start < from) kept.push({ start: p.start, blob: p.blob.slice(0, from - p.start) });
      if (end(p) > to) kept.push({ start: to, blob: p.blob.slice(to - p.start) });
    }
    kept.push(piece);
    kept.sort((a, b) => a.start - b.start);
    this.pieces = kept;
  }

  /** The whole file. */
  toBlob(type: string): Blob {
    return new Blob(this.pieces.map((p) => p.blob), { type });
  }

  /** Drops every piece (a cancelled render); further writes throw. */
  discard(): void {
    this.pieces = [];
    this.discarded = true;
  }

  /** A WritableStream for mediabunny's StreamTarget that writes into this file. */
  writable(): WritableStream<PositionedWrite & { type: 'write' }> {
    return new WritableStream({ write: (chunk) => this.write(chunk) });
  }
}
