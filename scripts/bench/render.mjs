#!/usr/bin/env node
// The video renderer in headless Chromium, through the command-line renderer's page
// (web/browser/renderPage/, served as `npm run render` serves it) on the Tabletop sample:
//   render_720p_fps           frames per second of the whole pipeline at 1280×720, H.264:
//                             render, read back, encode, mux (the file is made, then dropped);
//   render_only_720p_fps      the same frames rendered and read back, nothing encoded;
//   render_1080p_peak_heap_mb peak JS heap, ArrayBuffer backing stores included, sampled over
//                             CDP (Runtime.getHeapUsage) every 100 ms during a 1920×1080 H.264
//                             render of the whole path.
// The two speeds alternate on the same frames, four runs each in the order ABBA ABBA, so a
// shared machine's load drifting during the run biases neither. Prints one JSON object.
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { ensureCli } from '../../cli/build.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
/** Frames of each speed run (the first 1.5 s of the path; 451 frames in all). */
const SPEED_FRAMES = { first: 0, last: 44 };
const SPEED_RUNS = ['render-only', 'encode', 'encode', 'render-only', 'render-only', 'encode', 'encode', 'render-only'];
const HEAP_SAMPLE_MS = 100;

const { serveApp, launchBrowser } = await import(pathToFileURL(await ensureCli('render')).href);
const manifest = JSON.parse(readFileSync(join(root, 'public', 'scenes', 'tabletop.json'), 'utf8'));
const documentText = JSON.stringify(manifest.document);
const frameCount = Math.floor((manifest.document.keyframes.at(-1).time - manifest.document.keyframes[0].time) * manifest.document.settings.fps + 1e-9) + 1;

const { server, origin } = await serveApp(root);
const browser = await launchBrowser();
try {
  const page = await browser.newPage();
  await page.goto(`${origin}/web/browser/renderPage/index.html`);
  await page.waitForFunction(() => window.__optflowcamRender !== undefined, undefined, { timeout: 120_000 });
  await page.evaluate(() => window.__optflowcamRender.ready);
  const run = (size, range, mode) =>
    page.evaluate((input) => window.__optflowcamRender.render(input), {
      documentText, format: 'mp4-avc', size, quality: 'high', range, showPaths: false, scene: null, fileName: 'bench.mp4', mode,
    });

  const hd = { width: 1280, height: 720 };
  // Warm-up: shaders compile, the encoder starts once.
  await run(hd, { first: 0, last: 4 }, 'encode');
  const seconds = { 'render-only': 0, encode: 0 };
  let frames = 0;
  for (const mode of SPEED_RUNS) {
    const r = await run(hd, SPEED_FRAMES, mode);
    seconds[mode] += r.seconds;
    if (mode === 'encode') frames += r.frames;
    console.error(`bench: ${mode} 720p: ${(r.frames / r.seconds).toFixed(2)} fps`);
  }

  const cdp = await page.context().newCDPSession(page);
  let peak = 0;
  const sample = async () => {
    const h = await cdp.send('Runtime.getHeapUsage');
    peak = Math.max(peak, h.usedSize + (h.backingStorageSize ?? 0));
  };
  await sample();
  const sampler = setInterval(() => void sample().catch(() => undefined), HEAP_SAMPLE_MS);
  const full = await run({ width: 1920, height: 1080 }, { first: 0, last: frameCount - 1 }, 'encode');
  clearInterval(sampler);
  await sample();
  console.error(`bench: 1080p whole path: ${full.frames} frames, ${(full.frames / full.seconds).toFixed(2)} fps, peak heap ${(peak / 2 ** 20).toFixed(1)} MB`);
  console.log(JSON.stringify({
    render_720p_fps: frames / seconds.encode,
    render_only_720p_fps: frames / seconds['render-only'],
    render_1080p_peak_heap_mb: peak / 2 ** 20,
  }));
} finally {
  await browser.close();
  await server.close();
}
