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

/** Starts a download of `content` (one text or the parts of a file) named `fileName`; the object URL is released afterwards. */
export function downloadFile(fileName: string, content: string | Iterable<string | Uint8Array>, mimeType: string): void {
  const url = URL.createObjectURL(blobOf(typeof content === 'string' ? [content] : content, mimeType));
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
