/** Saves generated content as a file through a Blob and a temporary anchor (no server round trip). */

/** Starts a download of `content` named `fileName`; the object URL is released afterwards. */
export function downloadFile(fileName: string, content: string | Uint8Array, mimeType: string): void {
  const part: BlobPart = typeof content === 'string' ? content : new Uint8Array(content);
  downloadBlob(fileName, new Blob([part], { type: mimeType }));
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
