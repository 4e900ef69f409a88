/**
 * Where the checkout is, and loading the wasm core in Node: the one place that knows where
 * scripts/build-core.mjs puts the module. The CLI's commands (from their sources or from their
 * bundles in cli/dist/), their tests and the benchmarks (bundled into node_modules/.cache/)
 * all find the checkout by walking up from the running module.
 */
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadCoreSync, type Core } from '../web/headless/core/index';

/** The core's wasm, from the checkout's root (built by `node scripts/build-core.mjs`). */
export const CORE_WASM = join('web', 'headless', 'core', 'pkg', 'optflowcam_core_bg.wasm');

/** The checkout holding `from` (a file or folder): the nearest folder up with package.json and web/headless/. */
export function checkoutRoot(from: string = fileURLToPath(import.meta.url)): string {
  for (let dir = dirname(from); ; dir = dirname(dir)) {
    if (existsSync(join(dir, 'package.json')) && existsSync(join(dir, 'web', 'headless'))) return dir;
    if (dirname(dir) === dir) throw new Error(`${from} is not inside an OptFlowCam checkout (no folder above it holds package.json and web/headless/)`);
  }
}

/** The wasm core of the checkout at `root`, loaded synchronously. Throws (naming the file) when it is not built. */
export function loadNodeCore(root: string = checkoutRoot()): Core {
  return loadCoreSync(readFileSync(join(root, CORE_WASM)));
}
