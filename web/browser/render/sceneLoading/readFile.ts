/**
 * Reads a chosen file into memory in pieces, reporting progress and stopping at once on Cancel
 * (an AbortSignal): a 500 MB capture takes seconds to read, and the bar should move.
 */

/** Bytes read so far and the file's size. */
export type ReadProgress = (loaded: number, total: number) => void;

/** Thrown when the read was cancelled (the caller says nothing; the user asked for it). */
export class LoadCancelled extends Error {
  constructor() {
    super('Cancelled.');
    this.name = 'LoadCancelled';
  }
}

/** The whole file as bytes, read through its stream into one buffer of the file's size. */
export async function readFileWithProgress(file: File, onProgress: ReadProgress, signal?: AbortSignal): Promise<Uint8Array> {
  if (signal?.aborted) throw new LoadCancelled();
  const out = new Uint8Array(file.size);
  const reader = file.stream().getReader();
  const stop = () => void reader.cancel().catch(() => undefined);
  signal?.addEventListener('abort', stop, { once: true });
  let loaded = 0;
  try {
    onProgress(0, file.size);
    for (;;) {
      const { done, value } = await reader.read();
      if (signal?.aborted) throw new LoadCancelled();
      if (done) break;
      if (loaded + value.length > out.length) throw new Error(`It grew while being read (more than ${file.size} bytes); choose it again.`);
      out.set(value, loaded);
      loaded += value.length;
      onProgress(loaded, file.size);
    }
  } finally {
    signal?.removeEventListener('abort', stop);
  }
  if (loaded !== file.size) throw new Error(`Only ${loaded} of its ${file.size} bytes could be read; choose it again.`);
  return out;
}
