#!/usr/bin/env node
// `npm test`: every test of the project, in order, stopping at the first failing stage.
//   1. build the wasm core (installs the wasm target / wasm-bindgen-cli when missing)
//   2. cargo test --workspace (unit, invariant and reference-vector tests)
//   3. TypeScript type check, and the headless layers without the DOM library
//   4. vitest (web/ and cli/ unit tests, the core through wasm)
//   5. Playwright e2e in headless Chromium
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const stages = [
  ['build the wasm core', 'node', ['scripts/build-core.mjs']],
  ['Rust tests', 'cargo', ['test', '--workspace']],
  ['type check', 'npx', ['tsc', '--noEmit', '-p', 'tsconfig.json']],
  ['headless layers type check (no DOM)', 'npx', ['tsc', '-p', 'tsconfig.headless.json']],
  ['share server type check (Node, no DOM)', 'npx', ['tsc', '-p', 'tsconfig.server.json']],
  ['unit tests (vitest)', 'npx', ['vitest', 'run']],
  ['browser check', 'node', ['scripts/ensure-chromium.mjs']],
  ['e2e tests (Playwright)', 'npx', ['playwright', 'test']],
];

const started = Date.now();
for (const [name, cmd, args] of stages) {
  console.log(`\n=== ${name}: ${cmd} ${args.join(' ')}`);
  const t0 = Date.now();
  const r = spawnSync(cmd, args, { cwd: root, stdio: 'inherit' });
  const secs = ((Date.now() - t0) / 1000).toFixed(1);
  if (r.status !== 0) {
    console.error(`\n=== FAILED: ${name} (exit ${r.status ?? r.signal}, ${secs} s)`);
    process.exit(r.status || 1);
  }
  console.log(`=== ok: ${name} (${secs} s)`);
}
console.log(`\n=== all tests passed in ${((Date.now() - started) / 1000).toFixed(0)} s`);
