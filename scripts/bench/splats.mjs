#!/usr/bin/env node
// Gaussian splats in headless Chromium, through the command-line renderer's page (the editor's
// scene opening and FrameRenderer, as `npm run render -- --scene x.spz` uses them):
//   splat_load_1m_ms            a 1,000,000-splat .spz (SPZ v4, written by splat-transform) from
//                               its bytes to the first rendered frame: read, check, v4 → v3,
//                               Spark's decode, generate, sort, draw, read back (median of 3);
//   splat_peak_heap_mb          peak JS heap (ArrayBuffer backing stores included, CDP
//                               Runtime.getHeapUsage every 100 ms) during those loads;
//   splat_render_720p_fps       frames per second at 1280×720, H.264, of the garden sample's path
//                               around a 200,000-splat ball (every frame waits for its sort);
//   splat_render_only_720p_fps  the same frames rendered and read back, nothing encoded.
// The two speeds alternate ABBA. Prints one JSON object.
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { ensureCli } from '../../cli/build.mjs';
import { ballGaussians } from '../splats/garden.mjs';
import { writeGaussianPly } from '../splats/gaussians.mjs';
import { splatTransform } from '../splats/splatTransform.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..', '..');
const dir = join(root, 'node_modules', '.cache', 'optflowcam-bench', 'splats');
mkdirSync(dir, { recursive: true });
const HEAP_SAMPLE_MS = 100;
const SPEED_FRAMES = { first: 0, last: 9 };
const SPEED_RUNS = ['render-only', 'encode', 'encode', 'render-only'];

/** `name`.spz with the Gaussians of `make()`, converted once by splat-transform (cached). */
function spzFixture(name, make) {
  const spz = join(dir, `${name}.spz`);
  if (!existsSync(spz)) {
    const ply = join(dir, `${name}.ply`);
    writeFileSync(ply, writeGaussianPly(make()));
    splatTransform(ply, spz);
  }
  return spz;
}
console.error('bench: splat fixtures (splat-transform, cached)…');
const million = spzFixture('ball-1m', () => ballGaussians(1_000_000, 0));
// A compact subject (a 200k-splat shell of radius 1 at the garden's boulder): SwiftShader shades
// every covered pixel on the CPU, so the garden's full-screen ground would measure overdraw, not the pipeline.
const garden = spzFixture('ball-200k', () => ballGaussians(200_000, 0));

const manifest = JSON.parse(readFileSync(join(root, 'public', 'scenes', 'garden.json'), 'utf8'));
const documentText = JSON.stringify(manifest.document);
const sceneOf = (path) => ({ base: `/${relative(root, dirname(path))}/`, paths: [path.split('/').pop()] });

const { serveApp, launchBrowser } = await import(pathToFileURL(await ensureCli('render')).href);
const { server, origin } = await serveApp(root);
const browser = await launchBrowser();
try {
  const page = await browser.newPage();
  await page.goto(`${origin}/web/browser/renderPage/index.html`);
  await page.waitForFunction(() => window.__optflowcamRender !== undefined, undefined, { timeout: 120_000 });
  await page.evaluate(() => window.__optflowcamRender.ready);
  const run = (scene, size, range, mode) =>
    page.evaluate((input) => window.__optflowcamRender.render(input), { documentText, format: 'mp4-avc', size, quality: 'high', range, showPaths: false, scene, fileName: 'bench.mp4', mode });
  const hd = { width: 1280, height: 720 };

  const cdp = await page.context().newCDPSession(page);
  let peak = 0;
  const sample = async () => {
    const h = await cdp.send('Runtime.getHeapUsage');
    peak = Math.max(peak, h.usedSize + (h.backingStorageSize ?? 0));
  };
  const sampler = setInterval(() => void sample().catch(() => undefined), HEAP_SAMPLE_MS);
  const loads = [];
  for (let i = 0; i < 3; i++) {
    const started = Date.now();
    await run(sceneOf(million), hd, { first: 0, last: 0 }, 'render-only');
    loads.push(Date.now() - started);
    console.error(`bench: 1M-splat .spz bytes to first frame: ${loads.at(-1)} ms`);
  }
  clearInterval(sampler);
  await sample();

  await run(sceneOf(garden), hd, { first: 0, last: 2 }, 'encode');
  const seconds = { 'render-only': 0, encode: 0 };
  let frames = 0;
  for (const mode of SPEED_RUNS) {
    const r = await run(sceneOf(garden), hd, SPEED_FRAMES, mode);
    seconds[mode] += r.seconds;
    if (mode === 'encode') frames += r.frames;
    console.error(`bench: 200k splats ${mode} 720p: ${(r.frames / r.seconds).toFixed(2)} fps`);
  }
  loads.sort((a, b) => a - b);
  console.log(JSON.stringify({
    splat_load_1m_ms: loads[1],
    splat_peak_heap_mb: peak / 2 ** 20,
    splat_render_720p_fps: frames / seconds.encode,
    splat_render_only_720p_fps: frames / seconds['render-only'],
  }));
} finally {
  await browser.close();
  await server.close();
}
