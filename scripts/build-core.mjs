#!/usr/bin/env node
// Builds the Rust core's wasm API (the crate core-wasm/, over core-rs/) to WebAssembly and
// generates its bindings in web/headless/core/pkg/ (the shipped module), and the same with the
// `test-exports` feature (the reference-vector exports for the facade's tests) in pkg-test/.
// Installs what a fresh machine lacks: the wasm32 target and wasm-bindgen-cli at
// exactly the version pinned in Cargo.lock. A machine without Rust gets one line
// saying what to install.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const TARGET = 'wasm32-unknown-unknown';
/** The shipped module, and the test build (its own cargo profile, so neither build overwrites the other). */
const BUILDS = [
  { pkgDir: join(root, 'web', 'headless', 'core', 'pkg'), profile: 'release', features: [] },
  { pkgDir: join(root, 'web', 'headless', 'core', 'pkg-test'), profile: 'release-test-exports', features: ['--features', 'test-exports'] },
];
/** The generated files keep the names the facade imports (optflowcam_core.js, optflowcam_core_bg.wasm). */
const OUT_NAME = 'optflowcam_core';
const quiet = process.argv.includes('--quiet');

function fail(message) {
  console.error(`build-core: ${message}`);
  process.exit(1);
}

function has(cmd, args = ['--version']) {
  const r = spawnSync(cmd, args, { encoding: 'utf8' });
  return r.status === 0 ? r.stdout.trim() : null;
}

function run(cmd, args, env = process.env) {
  // In --quiet mode (the export CLI) build chatter goes to stderr, keeping stdout for the tool.
  const r = spawnSync(cmd, args, { cwd: root, env, stdio: ['ignore', quiet ? process.stderr : 'inherit', 'inherit'] });
  if (r.status !== 0) fail(`\`${cmd} ${args.join(' ')}\` failed (exit ${r.status ?? r.signal})`);
}

if (!has('cargo')) {
  fail('Rust is not installed. Install it with rustup (https://rustup.rs), open a new shell, and run this again.');
}

const rustup = has('rustup');
if (rustup) {
  const installed = execFileSync('rustup', ['target', 'list', '--installed'], { encoding: 'utf8' });
  if (!installed.split('\n').includes(TARGET)) {
    console.log(`build-core: adding the ${TARGET} target (once)`);
    run('rustup', ['target', 'add', TARGET]);
  }
} else {
  console.log(`build-core: rustup not found; assuming the ${TARGET} target is installed`);
}

const lock = readFileSync(join(root, 'Cargo.lock'), 'utf8');
const pinned = /\[\[package\]\]\nname = "wasm-bindgen"\nversion = "([^"]+)"/.exec(lock)?.[1];
if (!pinned) fail('Cargo.lock does not pin the wasm-bindgen crate');
const cli = has('wasm-bindgen');
if (!cli || !cli.includes(pinned)) {
  console.log(`build-core: installing wasm-bindgen-cli ${pinned} to match Cargo.lock (once, about 3 minutes)`);
  // Not --locked: that fails on a crate version missing from the registry.
  run('cargo', ['install', 'wasm-bindgen-cli', '--version', pinned]);
}

// WebAssembly SIMD (every current browser; Node 16.4+): the spline evaluates two
// samples per instruction (core-rs/src/lanes.rs). Only the wasm target gets the flag.
const SIMD = '-C target-feature=+simd128';
for (const { pkgDir, profile, features } of BUILDS) {
  run('cargo', ['build', '-p', 'optflowcam-core-wasm', '--target', TARGET, '--profile', profile, ...features, '--quiet'], {
    ...process.env,
    CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUSTFLAGS: SIMD,
  });
  const wasmFile = join(root, 'target', TARGET, profile, 'optflowcam_core_wasm.wasm');
  const js = join(pkgDir, `${OUT_NAME}.js`);
  const stale = !existsSync(js) || statSync(js).mtimeMs < statSync(wasmFile).mtimeMs;
  if (!stale) continue;
  run('wasm-bindgen', ['--target', 'web', '--out-dir', pkgDir, '--out-name', OUT_NAME, wasmFile]);
  // binaryen's wasm-opt (npm package; Debian's breaks wasm-bindgen output): about 8% fewer
  // instructions per sample, measured with callgrind on the sampling benchmark.
  const wasmOpt = join(root, 'node_modules', '.bin', 'wasm-opt');
  if (existsSync(wasmOpt)) {
    const out = join(pkgDir, `${OUT_NAME}_bg.wasm`);
    run(wasmOpt, ['-O3', '--enable-simd', out, '-o', out]);
  } else {
    console.log('build-core: wasm-opt not installed (npm install), keeping the unoptimised module');
  }
}
if (!quiet) console.log(`build-core: wasm core ready in ${BUILDS.map((b) => b.pkgDir.replace(root + '/', '')).join(' and ')}`);
