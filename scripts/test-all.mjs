#!/usr/bin/env node
// `npm test`: every test of the project, in order, stopping at the first failing stage.
//   1. build the wasm core (installs the wasm target / wasm-bindgen-cli when missing)
//   2. cargo test --workspace (unit, invariant and reference-vector tests)
//   3. TypeScript type check, and the headless layers without the DOM library
//   4. vitest (web/, server/ and cli/ unit tests, the core through wasm)
//   5. Playwright e2e in headless Chromium
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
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

// The real clients some tests use (README "Two commands"). Without one, those tests skip
// with a message — except in CI, where they fail; say so once, up front and at the end.
const runs = (cmd, flag = '-version') => spawnSync(cmd, [flag], { stdio: 'ignore', timeout: 60_000 }).status === 0;
const bpyPythons = [process.env.OPTFLOWCAM_BPY_PYTHON, '/opt/optflowcam-bpy/bin/python', join(root, '.venv-bpy/bin/python')].filter(Boolean);
const missing = [
  !(runs('ffprobe') && runs('ffmpeg')) && 'ffmpeg (apt-get install ffmpeg): the rendered-video decoder checks',
  !runs('blender', '--version') && 'Blender 3.4+ (apt-get install blender python3-numpy): the Blender import of our glTF export',
  !bpyPythons.some((p) => existsSync(p)) && 'Blender 5 as bpy (python3.11 -m venv /opt/optflowcam-bpy && /opt/optflowcam-bpy/bin/pip install bpy): the Blender camera import test',
  !existsSync('/usr/lib/postgresql') && !runs('initdb', '--version') && 'PostgreSQL (apt-get install postgresql): the share server on a shared database',
  !(process.env.OPTFLOWCAM_WEED || existsSync(`/var/cache/optflowcam/seaweedfs-${readFileSync(join(root, '.ci', 'seaweedfs-version'), 'utf8').trim()}/weed`) || runs('weed', 'version')) && 'SeaweedFS (.ci/run builds it into /var/cache/optflowcam/): the share server on an S3 store',
].filter(Boolean);
const inCi = process.env.CI === 'true' || process.env.CI === '1';
const missingNote = missing.map((m) => `    - ${m}`).join('\n');
if (missing.length > 0) {
  console.log(`\n=== ${inCi ? 'missing in CI (these tests will fail)' : 'these tests will be skipped'}; install:\n${missingNote}`);
}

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
if (missing.length > 0 && !inCi) console.log(`=== skipped for lack of a real client (install to run them):\n${missingNote}`);
