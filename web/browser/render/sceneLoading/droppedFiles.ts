/**
 * The files of a drop on the viewport: the dropped files, and every file inside dropped folders
 * with its path from the dropped folder's parent ('model/textures/wood.png'), so a .gltf finds
 * the files beside it (web/headless/gltf/chosenFiles.ts). Uses the File and Directory Entries API
 * (`webkitGetAsEntry`), which every current browser implements for drops.
 */
import type { ChosenFile } from './gltfScene';

/** Files and folders read from dropped folders at most; a bigger drop is refused with a message. */
export const MAX_DROPPED_ENTRIES = 10_000;

/** What a drop holds, taken synchronously: the DataTransfer is emptied once the drop handler returns. */
export interface DropContents {
  entries: FileSystemEntry[];
  files: File[];
}

export function dropContents(transfer: DataTransfer): DropContents {
  const entries: FileSystemEntry[] = [];
  const files: File[] = [];
  for (const item of [...transfer.items]) {
    if (item.kind !== 'file') continue;
    const entry = item.webkitGetAsEntry?.() ?? null;
    const file = item.getAsFile();
    if (entry?.isDirectory) entries.push(entry);
    else if (file) files.push(file);
  }
  // Browsers without DataTransferItems still fill `files`.
  if (entries.length === 0 && files.length === 0) files.push(...transfer.files);
  return { entries, files };
}

const readBatch = (reader: FileSystemDirectoryReader) => new Promise<FileSystemEntry[]>((resolve, reject) => reader.readEntries(resolve, reject));
const fileOf = (entry: FileSystemFileEntry) => new Promise<File>((resolve, reject) => entry.file(resolve, reject));

/** Every file of the drop, dropped folders walked breadth first; throws past MAX_DROPPED_ENTRIES. */
export async function droppedFiles(contents: DropContents): Promise<ChosenFile[]> {
  const out: ChosenFile[] = contents.files.map((file) => ({ path: file.name, file }));
  const queue = [...contents.entries];
  let seen = queue.length;
  while (queue.length > 0) {
    if (seen > MAX_DROPPED_ENTRIES) throw new Error(`The dropped folder holds more than ${MAX_DROPPED_ENTRIES.toLocaleString('en-US')} files and folders; drop the scene's own folder, or choose its files with Open scene….`);
    const entry = queue.shift()!;
    if (entry.isFile) {
      out.push({ path: entry.fullPath.replace(/^\/+/, ''), file: await fileOf(entry as FileSystemFileEntry) });
    } else if (entry.isDirectory) {
      const reader = (entry as FileSystemDirectoryEntry).createReader();
      // readEntries returns a batch at a time (100 in Chromium) until an empty one.
      for (let batch = await readBatch(reader); batch.length > 0 && seen <= MAX_DROPPED_ENTRIES; batch = await readBatch(reader)) {
        queue.push(...batch);
        seen += batch.length;
      }
    }
  }
  return out;
}
