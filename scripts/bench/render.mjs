#!/usr/bin/env node
// The video renderer in headless Chromium, through the command-line renderer's page
// (web/browser/renderPage/, served as `npm run render` serves it) on the Tabletop sample:
//   render_720p_fps           frames per second of the whole pipeline at 1280×720, H.264:
//                             render, read back, encode, mux (the file is made, then dropped);
//   render_only_720p_fps      the same frames rendered and read back, nothing encoded;
//   render_1080p_peak_heap_mb peak JS heap, ArrayBuffer backing stores included, sampled over
//                             CDP (Runtime.getHeapUsage) every 100 ms during a 1920×1080 H.264
//                             render of the whole path;
//   render_720p_ssaa2_fps     the 720p pipeline at 2× supersampling (drawn at 2560×1440, filtered
//                             down in linear light), frames 0–14;
//   render_720p_blur16_fps    the 720p pipeline with motion blur 180° × 16 sub-frames, frames 0–3;
//   render_equirect_2048_fps  a 2048×1024 360° equirectangular H.264 render (six 656 px cube faces
//                             per frame, then the projection pass), frames 0–9;
//   render_4320p_peak_heap_mb peak JS heap (as above) of a 7680×4320 render of frames 0–9, in the
//                             first format the browser's encoder takes (H.264, VP9, else PNG).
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
  const PLAIN = { aspectKeep: 'vertical', background: 'scene', supersample: 1, shutterAngle: 0, subframes: 16, projection: 'perspective' };
  const run = (size, range, mode, look = PLAIN, format = 'mp4-avc') =>
    page.evaluate((input) => window.__optflowcamRender.render(input), {
      documentText, format, size, quality: 'high', range, showPaths: false, scene: null, fileName: 'bench.mp4', mode, look,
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
  /** Runs `job` and returns its result with the peak heap (MB) sampled while it ran. */
  const withPeakHeap = async (job) => {
    let peak = 0;
    const sample = async () => {
      const h = await cdp.send('Runtime.getHeapUsage');
      peak = Math.max(peak, h.usedSize + (h.backingStorageSize ?? 0));
    };
    await sample();
    const sampler = setInterval(() => void sample().catch(() => undefined), HEAP_SAMPLE_MS);
    try {
      const result = await job();
      await sample();
      return { result, peakMb: peak / 2 ** 20 };
    } finally {
      clearInterval(sampler);
    }
  };
  const { result: full, peakMb: heap1080 } = await withPeakHeap(() => run({ width: 1920, height: 1080 }, { first: 0, last: frameCount - 1 }, 'encode'));
  console.error(`bench: 1080p whole path: ${full.frames} frames, ${(full.frames / full.seconds).toFixed(2)} fps, peak heap ${heap1080.toFixed(1)} MB`);

  const fps = (r) => r.frames / r.seconds;
  const ssaa = await run(hd, { first: 0, last: 14 }, 'encode', { ...PLAIN, supersample: 2 });
  console.error(`bench: 720p 2× supersampling: ${fps(ssaa).toFixed(3)} fps`);
  const blur = await run(hd, { first: 0, last: 3 }, 'encode', { ...PLAIN, shutterAngle: 180, subframes: 16 });
  console.error(`bench: 720p motion blur 180° × 16: ${fps(blur).toFixed(3)} fps`);
  const equirect = await run({ width: 2048, height: 1024 }, { first: 0, last: 9 }, 'encode', { ...PLAIN, projection: 'equirect' });
  console.error(`bench: 2048×1024 360°: ${fps(equirect).toFixed(3)} fps`);
  let heap4320 = NaN;
  for (const format of ['mp4-avc', 'webm-vp9', 'png-zip']) {
    try {
      const { result, peakMb } = await withPeakHeap(() => run({ width: 7680, height: 4320 }, { first: 0, last: 9 }, 'encode', PLAIN, format));
      heap4320 = peakMb;
      console.error(`bench: 7680×4320 ${format}: ${fps(result).toFixed(3)} fps, peak heap ${peakMb.toFixed(1)} MB`);
      break;
    } catch (e) {
      console.error(`bench: 7680×4320 ${format} refused: ${e.message.split('\n')[0]}`);
    }
  }
  console.log(JSON.stringify({
    render_720p_fps: frames / seconds.encode,
    render_only_720p_fps: frames / seconds['render-only'],
    render_1080p_peak_heap_mb: heap1080,
    render_720p_ssaa2_fps: fps(ssaa),
    render_720p_blur16_fps: fps(blur),
    render_equirect_2048_fps: fps(equirect),
    render_4320p_peak_heap_mb: heap4320,
  }));
} finally {
  await browser.close();
  await server.close();
}
