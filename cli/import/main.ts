/**
 * `npm run import`: the headless importer (bundled by cli/build.mjs into cli/dist/import.mjs and
 * started by `node cli/run.mjs import`). Wires the real file system and the wasm core into runImport.
 */
import { readdirSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { loadNodeCore } from '../checkout';
import { runImport } from './importCommand';

export function main(argv: readonly string[]): number {
  return runImport(argv, {
    readBytes: (path) => new Uint8Array(readFileSync(path)),
    listFolder: (path) => (statSync(path, { throwIfNoEntry: false })?.isDirectory() ? readdirSync(path) : null),
    writeFile: (path, content) => writeFileSync(path, content),
    loadCore: () => loadNodeCore(),
    out: (line) => console.log(line),
    err: (line) => console.error(line),
  });
}
