#!/usr/bin/env node
// The editor's cost per pointer move of a gizmo drag, in headless Chromium,
// through the gizmo's code path (window.__optflowcamTest.measureDragUpdate:
// history update → in-place path edit in the core → re-sampling of the changed
// range → path buffers): a 20-keyframe path at 2000 samples and a
// 1000-keyframe path at 100000 samples. Each measurement times a batch of
// moves (the page is not cross-origin isolated, so performance.now is coarse).
// Prints one JSON object (ms per move, median of the measurements).
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { CHROMIUM_ARGS, findChromium } from '../chromium.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
// Its own port (OPTFLOWCAM_BENCH_PORT), so it can run beside a dev or test server.
const PORT = Number(process.env.OPTFLOWCAM_BENCH_PORT ?? 5191);
/** Measurements per case, and moves per measurement. */
const MEASUREMENTS = 31;
const CASES = [
  { key: 'editor_drag_update_20key', keyframes: 20, samples: 2000, batch: 50 },
  { key: 'editor_drag_update_1000key', keyframes: 1000, samples: 100000, batch: 20 },
];

// Its own process group, so the server and everything it started end with it.
const server = spawn(process.execPath, [join(root, 'node_modules', 'vite', 'bin', 'vite.js'), '--host', '127.0.0.1', '--port', String(PORT), '--strictPort', '--bypass-lock'], {
  cwd: root,
  stdio: ['ignore', 'pipe', 'inherit'],
  env: { ...process.env, OPTFLOWCAM_E2E: '1' },
  detached: true,
});
const url = `http://127.0.0.1:${PORT}/`;
try {
  await new Promise((ok, fail) => {
    const timer = setTimeout(() => fail(new Error('vite did not start within 60 s')), 60_000);
    server.stdout.on('data', (d) => {
      if (String(d).includes(String(PORT))) {
        clearTimeout(timer);
        ok();
      }
    });
    server.on('exit', (code) => fail(new Error(`vite exited (${code})`)));
  });
  const executablePath = findChromium();
  if (!executablePath) throw new Error('no Chromium found (see scripts/ensure-chromium.mjs)');
  const browser = await chromium.launch({ executablePath, args: CHROMIUM_ARGS });
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  await page.goto(url);
  await page.waitForFunction(() => window.__optflowcamTest !== undefined, undefined, { timeout: 60_000 });
  await page.evaluate(() => window.__optflowcamTest.ready);
  const results = {};
  for (const { key, keyframes, samples, batch } of CASES) {
    const options = { keyframes, samples, batch };
    // Warm up, then measure.
    await page.evaluate((o) => window.__optflowcamTest.measureDragUpdate(3, o), options);
    const times = await page.evaluate(([n, o]) => window.__optflowcamTest.measureDragUpdate(n, o), [MEASUREMENTS, options]);
    times.sort((a, b) => a - b);
    results[key] = times[Math.floor(times.length / 2)];
    console.error(`  ${key}: median ${results[key].toFixed(3)} ms per move (range ${times[0].toFixed(3)}–${times[times.length - 1].toFixed(3)})`);
  }
  await browser.close();
  console.log(JSON.stringify(results));
} finally {
  process.kill(-server.pid, 'SIGTERM');
}
