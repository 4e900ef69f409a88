#!/usr/bin/env node
// `npm run bench`: speed benchmarks (never timed assertions in tests).
//   native: criterion (core-rs/benches/spline.rs), median per iteration;
//   wasm through the TypeScript facade in Node, and three.js CatmullRomCurve3 (scripts/bench/facade.ts);
//   the editor's re-sampling per pointer move in headless Chromium (scripts/bench/editor.mjs);
//   the video renderer in headless Chromium (scripts/bench/render.mjs): frames per second, MB;
//   a 10 M-point cloud's viewport frame and POI pick in headless Chromium (scripts/bench/points.mjs);
//   Gaussian splats: a 1M-splat .spz load, a 200k-splat render (scripts/bench/splats.mjs);
//   a publish + open round trip of a 5 MB scene through the share server (scripts/bench/publish.ts),
//   the same on PostgreSQL + an S3 store and the publish throughput of two servers (scripts/bench/publishShared.ts).
// The last line printed is one JSON object: milliseconds, except keys ending in _fps / _mb, ratios
// and publish_throughput_2servers (publishes per second).
// `npm run bench -- --only publish,publishShared` runs just those groups (names in GROUPS below).
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const cacheDir = join(root, 'node_modules', '.cache', 'optflowcam-bench');

function run(cmd, args, opts = {}) {
  const r = spawnSync(cmd, args, { cwd: root, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'], ...opts });
  if (r.status !== 0) {
    console.error(r.stdout);
    throw new Error(`${cmd} ${args.join(' ')} failed (exit ${r.status})`);
  }
  return r.stdout;
}

const GROUPS = ['native', 'facade', 'fit', 'shots', 'editor', 'points', 'publish', 'publishShared', 'render', 'splats'];
const onlyArg = process.argv.indexOf('--only');
const only = onlyArg >= 0 ? (process.argv[onlyArg + 1] ?? '').split(',').filter(Boolean) : GROUPS;
const unknown = only.filter((g) => !GROUPS.includes(g));
if (unknown.length > 0 || only.length === 0) {
  console.error(`bench: --only takes a comma-separated list of ${GROUPS.join(', ')}${unknown.length ? ` (not: ${unknown.join(', ')})` : ''}`);
  process.exit(2);
}
const wanted = (group) => only.includes(group);

run('node', ['scripts/build-core.mjs'], { stdio: 'inherit' });

const results = {};
if (wanted('native')) {
  console.error('bench: native (criterion)…');
  run('cargo', ['bench', '-q', '-p', 'optflowcam-core', '--bench', 'spline']);
  const criterion = (name) => {
    const file = join(root, 'target', 'criterion', name, 'new', 'estimates.json');
    return JSON.parse(readFileSync(file, 'utf8')).median.point_estimate / 1e6;
  };
  results.native_spline_6key_200 = criterion('native_spline_6key_200');
  results.native_spline_20key_2000 = criterion('native_spline_20key_2000');
}

/** Bundles scripts/bench/<name>.ts for Node (vite SSR build) and runs it; returns its last JSON line. */
async function runBundled(name) {
  await build({
    configFile: false,
    root,
    logLevel: 'warn',
    publicDir: false,
    build: {
      ssr: join(root, 'scripts', 'bench', `${name}.ts`),
      outDir: join(cacheDir, name),
      emptyOutDir: true,
      target: 'node20',
      minify: false,
      rollupOptions: { output: { format: 'es', entryFileNames: `${name}.mjs` } },
    },
  });
  const out = run('node', [join(cacheDir, name, `${name}.mjs`)], { env: { ...process.env, OPTFLOWCAM_ROOT: root } });
  return JSON.parse(out.trim().split('\n').pop());
}

/** Runs a Node script of scripts/bench/ and returns its last JSON line. */
function runJson(script) {
  return JSON.parse(run('node', [script]).trim().split('\n').pop());
}
const stages = [
  ['facade', 'wasm through the facade, three.js…', () => runBundled('facade')],
  ['fit', 'keyframe fitting (Import camera path) through the facade…', () => runBundled('fit')],
  ['shots', 'shot generators (New shot… → Orbit, Spiral) through the facade…', () => runBundled('shots')],
  ['editor', 'editor drag update in headless Chromium…', () => runJson('scripts/bench/editor.mjs')],
  ['points', 'point clouds (10 M points) in headless Chromium…', () => runJson('scripts/bench/points.mjs')],
  ['publish', 'publish + open of a 5 MB scene through the share server…', () => runBundled('publish')],
  ['publishShared', 'the share server on PostgreSQL + SeaweedFS (S3): round trip, two servers under 20 clients…', () => runBundled('publishShared')],
  ['render', 'video renderer in headless Chromium (a few minutes)…', () => runJson('scripts/bench/render.mjs')],
  ['splats', 'Gaussian splats in headless Chromium (1M-splat load, 200k-splat render)…', () => runJson('scripts/bench/splats.mjs')],
];
for (const [group, what, stage] of stages) {
  if (!wanted(group)) continue;
  console.error(`bench: ${what}`);
  Object.assign(results, await stage());
}
/** Sets `key` to a / b when both were measured in this run. */
const ratioOf = (key, a, b) => {
  if (results[a] !== undefined && results[b] !== undefined) results[key] = results[a] / results[b];
};
ratioOf('ratio_render_vs_render_only_720p', 'render_720p_fps', 'render_only_720p_fps');
ratioOf('ratio_render_ssaa2_vs_720p', 'render_720p_ssaa2_fps', 'render_720p_fps');
ratioOf('ratio_render_blur16_vs_720p', 'render_720p_blur16_fps', 'render_720p_fps');
ratioOf('ratio_splat_render_vs_render_only_720p', 'splat_render_720p_fps', 'splat_render_only_720p_fps');
ratioOf('ratio_wasm_vs_threejs_6key_200', 'wasm_spline_6key_200', 'threejs_catmullrom_eye_poi_6key_200');
const unit = (k) => (k.startsWith('ratio') ? '' : k.endsWith('_fps') ? ' fps' : k.endsWith('_mb') ? ' MB' : k === 'publish_throughput_2servers' ? ' publishes/s' : ' ms');
const rows = Object.entries(results).map(([k, v]) => `  ${k.padEnd(40)} ${v.toFixed(4)}${unit(k)}`);
console.log(`medians of ≥ 21 warm repetitions (render_*: scripts/bench/render.mjs):\n${rows.join("\n")}`);
console.log(JSON.stringify(results));
