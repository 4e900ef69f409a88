/** Saves generated content as a file through a Blob and a temporary anchor (no server round trip). */

/** Parts gathered into one Blob at a time while building a download, so the strings can be freed as it grows. */
const PARTS_PER_BLOB = 32;

/**
 * The parts as one Blob. Parts are folded into intermediate Blobs as they come, so a long
 * export (hundreds of MB of CSV in parts of a thousand rows) never exists as one string.
 */
export function blobOf(parts: Iterable<string | Uint8Array>, type: string): Blob {
  const blobs: Blob[] = [];
  let pending: BlobPart[] = [];
  for (const part of parts) {
    pending.push(typeof part === 'string' ? part : new Uint8Array(part));
    if (pending.length === PARTS_PER_BLOB) {
      blobs.push(new Blob(pending));
      pending = [];
    }
  }
  return new Blob([...blobs, ...pending], { type });
}

/** Starts a download of `content` (a text, bytes, or the parts of a file) named `fileName`; the object URL is released afterwards. */
export function downloadFile(fileName: string, content: string | Uint8Array | Iterable<string | Uint8Array>, mimeType: string): void {
  const parts = typeof content === 'string' || content instanceof Uint8Array ? [content] : content;
  downloadBlob(fileName, blobOf(parts, mimeType));
}

/** Starts a download of `blob` named `fileName` (large files stay in the browser's blob storage). */
export function downloadBlob(fileName: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const anchor = document.createElement('a');
  anchor.href = url;
  anchor.download = fileName;
  anchor.hidden = true;
  document.body.appendChild(anchor);
  anchor.click();
  anchor.remove();
  // The click has started the download synchronously; release the URL once the task ends.
  setTimeout(() => URL.revokeObjectURL(url), 0);
}
