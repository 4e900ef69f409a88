#!/usr/bin/env node
// Point clouds in headless Chromium (scripts/bench/points/page.ts, served by vite):
//   points_10m_frame_ms  one 1280×720 viewport frame of a 10,000,000-point cloud, all of it in view
//                        (render + 1-pixel readback), median of 5 after 1 warm-up frame;
//   points_pick_10m_ms   one POI pick (a ray through a random pixel, the k-d tree): median over 21 batches of 50.
// Prints one JSON object.
import { chromium } from '@playwright/test';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { createServer } from 'vite';
import { CHROMIUM_ARGS, findChromium } from '../chromium.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
// Its own port (OPTFLOWCAM_BENCH_PORT + 2), so it can run beside a dev or test server. The page needs no wasm core.
const PORT = Number(process.env.OPTFLOWCAM_BENCH_PORT ?? 5191) + 2;
const COUNT = Number(process.env.OPTFLOWCAM_POINTS_BENCH_COUNT ?? 10_000_000);
/** Measured frames after one warm-up (SwiftShader draws 10 M points in tens of seconds on a loaded machine). */
const FRAMES = 5;
const PICK_BATCHES = 21;
const PICKS_PER_BATCH = 50;
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

const server = await createServer({
  root,
  configFile: join(root, 'vite.config.ts'),
  logLevel: 'error',
  cacheDir: join(root, 'node_modules', '.vite-bench-points'),
  server: { host: '127.0.0.1', port: PORT, strictPort: true, hmr: false, watch: null },
});
await server.listen();
const origin = `http://127.0.0.1:${PORT}`;
const browser = await chromium.launch({ executablePath: findChromium(), args: CHROMIUM_ARGS });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${origin}/scripts/bench/points/index.html`);
  await page.waitForFunction(() => window.__optflowcamPoints !== undefined, undefined, { timeout: 120_000 });
  const buildMs = await page.evaluate((n) => window.__optflowcamPoints.build(n), COUNT);
  console.error(`  built ${COUNT} points in ${buildMs.toFixed(0)} ms`);
  const frames = [];
  for (let i = 0; i < 1 + FRAMES; i++) frames.push(await page.evaluate(() => window.__optflowcamPoints.frame()));
  const picks = await page.evaluate(([b, n]) => window.__optflowcamPoints.pick(b, n), [PICK_BATCHES, PICKS_PER_BATCH]);
  if (errors.length > 0) throw new Error(`page errors: ${errors.join('; ')}`);
  const results = { points_10m_frame_ms: median(frames.slice(1)), points_pick_10m_ms: median(picks.ms) };
  const total = PICK_BATCHES * PICKS_PER_BATCH;
  console.error(`  frames ${frames.map((f) => f.toFixed(0)).join(' ')} ms; picks: ${picks.hits}/${total} hit, per batch ${picks.ms.map((m) => m.toFixed(3)).join(' ')} ms`);
  console.log(JSON.stringify(results));
} catch (error) {
  console.error(`points bench failed: ${error instanceof Error ? error.stack : error}`);
  process.exitCode = 1;
} finally {
  await browser.close();
  await server.close();
}
