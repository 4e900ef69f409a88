/**
 * Node entry of the headless importer (bundled by cli/build.mjs into cli/dist/import.mjs and
 * started by cli/run.mjs). Wires the real file system and the wasm core into runImport.
 */
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadCoreSync } from '../web/headless/core/index';
import { runImport } from './importCommand';

/** The core's wasm, relative to the bundle in cli/dist/ (built by `node scripts/build-core.mjs`). */
const WASM = fileURLToPath(new URL('../../web/headless/core/pkg/optflowcam_core_bg.wasm', import.meta.url));

export function main(argv: readonly string[]): number {
  return runImport(argv, {
    readBytes: (path) => new Uint8Array(readFileSync(path)),
    writeFile: (path, content) => writeFileSync(path, content),
    loadCore: () => loadCoreSync(readFileSync(WASM)),
    out: (line) => console.log(line),
    err: (line) => console.error(line),
  });
}
