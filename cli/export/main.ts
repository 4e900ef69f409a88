/**
 * `npm run export`: the headless exporter (bundled by cli/build.mjs into cli/dist/export.mjs and
 * started by `node cli/run.mjs export`). Wires the real file system and the wasm core into runExport.
 *
 * The output is written part by part to a temporary file next to the target, which then
 * replaces the target: a failed or interrupted export never leaves a half-written file
 * (nor destroys the file it would have replaced).
 */
import { closeSync, existsSync, openSync, readFileSync, realpathSync, renameSync, rmSync, statSync, writeSync } from 'node:fs';
import { dirname, join, basename, resolve } from 'node:path';
import { loadNodeCore } from '../checkout';
import { runExport, type CliIo } from './exportCommand';

/** `path` resolved, with links followed when it exists (so a link to the project counts as the project). */
function canonical(path: string): string {
  return existsSync(path) ? realpathSync(path) : resolve(path);
}

/** Writes the parts to a temporary file next to `path`, then renames it over `path`; returns the bytes written. */
export function writeParts(path: string, parts: Iterable<string | Uint8Array>): number {
  const partial = join(dirname(path), `.${basename(path)}.${process.pid}.partial`);
  const fd = openSync(partial, 'w');
  let bytes = 0;
  try {
    for (const part of parts) {
      const chunk = typeof part === 'string' ? Buffer.from(part, 'utf8') : part;
      for (let at = 0; at < chunk.length; ) at += writeSync(fd, chunk, at);
      bytes += chunk.length;
    }
    closeSync(fd);
    renameSync(partial, path);
    return bytes;
  } catch (error) {
    try {
      closeSync(fd);
    } catch {
      // already closed
    }
    rmSync(partial, { force: true });
    throw error;
  }
}

/** The exporter's I/O on Node's file system, with the core of the checkout at `root` (default: this one). */
export function nodeIo(root?: string): CliIo {
  return {
    fileSize: (path) => statSync(path).size,
    readText: (path) => readFileSync(path, 'utf8'),
    writeFile: writeParts,
    samePath: (a, b) => canonical(a) === canonical(b),
    loadCore: () => loadNodeCore(root),
    out: (line) => console.log(line),
    err: (line) => console.error(line),
  };
}

export function main(argv: readonly string[]): number {
  return runExport(argv, nodeIo());
}
