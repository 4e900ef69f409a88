/**
 * Render for every screen (issue 21), through the renderer page the CLI drives
 * (web/browser/renderPage/): portrait video with the POI centred, transparent PNG and
 * VP9 WebM alpha, supersampling against an 8× reference, motion blur equal to the mean of
 * its sub-frames, and 360° video with spherical metadata and objects where their directions
 * say. The scenes are unlit boxes built by the test (e2e/lookScene.ts) at known places.
 * Small sizes and few frames: SwiftShader is slow. Files are kept under
 * test-results/render-look/ for a person to look at.
 */
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { unzipSync } from 'fflate';
import { expect, test, type Page } from '@playwright/test';
import { decodeFrame, probe, requireFfmpeg } from './media';
import { decodePng, type Image } from './pixels';
import { boxesGltf, lookDocument, serveScene, type Box } from './lookScene';
import type { PageRenderInput } from '../web/headless/renderOptions/renderPageApi';
import type { RenderLook } from '../web/headless/renderOptions/renderLook';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const OUT = join(ROOT, 'test-results', 'render-look');
mkdirSync(OUT, { recursive: true });

const PLAIN: RenderLook = { aspectKeep: 'vertical', background: 'scene', supersample: 1, shutterAngle: 0, subframes: 16, projection: 'perspective' };
const RED: Box = { at: [0, 0, 0], size: [1, 1, 1], colour: [230, 30, 30] };

let page: Page;
test.describe.configure({ mode: 'serial' });
test.beforeAll(async ({ browser }) => {
  page = await browser.newPage({ acceptDownloads: true });
  await page.goto('/web/browser/renderPage/index.html');
  await page.waitForFunction(() => window.__optflowcamRender !== undefined, undefined, { timeout: 120_000 });
  await page.evaluate(() => window.__optflowcamRender!.ready);
});
test.afterAll(() => page.close());

type Input = Omit<PageRenderInput, 'scene' | 'fileName' | 'showPaths' | 'quality'> & { quality?: PageRenderInput['quality'] };

/** Renders on the page with `boxes` as the scene and returns the downloaded file (kept as `keepAs`). */
async function render(boxes: readonly Box[], input: Input, keepAs: string): Promise<{ path: string; bytes: Uint8Array }> {
  await page.unrouteAll();
  const scene = await serveScene(page, boxesGltf(boxes));
  const full: PageRenderInput = { quality: 'high', showPaths: false, ...input, scene, fileName: keepAs };
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 0 }), page.evaluate((i) => window.__optflowcamRender!.render(i), full)]);
  const path = join(OUT, keepAs);
  await download.saveAs(path);
  return { path, bytes: new Uint8Array(readFileSync(path)) };
}

/** The PNGs of a PNG-sequence ZIP, in frame order. */
function pngs(zip: Uint8Array): Image[] {
  const entries = unzipSync(zip);
  return Object.keys(entries).sort().map((name) => decodePng(Buffer.from(entries[name]!)));
}

const px = (img: { width: number; rgba: Uint8Array }, x: number, y: number) => [...img.rgba.subarray(4 * (y * img.width + x), 4 * (y * img.width + x) + 4)];
const isRed = ([r, g, b]: number[]) => r! > 150 && g! < 90 && b! < 90;

/** Bounding box of the pixels `test` accepts. */
function extent(img: Image, accept: (p: number[]) => boolean): { x0: number; x1: number; y0: number; y1: number; cx: number; cy: number; count: number } {
  let [x0, x1, y0, y1, sx, sy, count] = [Infinity, -Infinity, Infinity, -Infinity, 0, 0, 0];
  for (let y = 0; y < img.height; y++) for (let x = 0; x < img.width; x++) {
    if (!accept(px(img, x, y))) continue;
    [x0, x1, y0, y1] = [Math.min(x0, x), Math.max(x1, x), Math.min(y0, y), Math.max(y1, y)];
    sx += x; sy += y; count++;
  }
  return { x0, x1, y0, y1, cx: sx / count, cy: sy / count, count };
}

const rgbaOf = (rgb: Uint8Array, width: number, height: number): Image => {
  const rgba = new Uint8Array(4 * width * height).fill(255);
  for (let i = 0; i < width * height; i++) rgba.set(rgb.subarray(3 * i, 3 * i + 3), 4 * i);
  return { width, height, rgba };
};

const toLinear = (v: number) => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4);
const toSrgb = (l: number) => Math.round(255 * (l <= 0.0031308 ? 12.92 * l : 1.055 * l ** (1 / 2.4) - 0.055));

/** An orbit around the red box at the origin: the POI stays at the centre of every frame. */
const ORBIT = lookDocument([
  { time: 0, eye: [0, 1, 5], poi: [0, 0, 0] },
  { time: 0.2, eye: [2, 1, 4.5], poi: [0, 0, 0] },
]);

test('portrait 1080×1920 MP4: ffprobe reads the size, and the POI is at the centre of the first, middle and last frame', async () => {
  test.slow();
  requireFfmpeg();
  const { path } = await render([RED], { documentText: ORBIT, format: 'mp4-avc', size: { width: 1080, height: 1920 }, range: { first: 0, last: 6 }, look: PLAIN }, 'portrait.mp4');
  expect(probe(path)).toMatchObject({ codec: 'h264', width: 1080, height: 1920, frames: 7 });
  for (const n of [0, 3, 6]) {
    const frame = rgbaOf(decodeFrame(path, n, 1080, 1920), 1080, 1920);
    writeFileSync(join(OUT, `portrait-frame${n}.rgb`), frame.rgba);
    const red = extent(frame, isRed);
    expect(isRed(px(frame, 540, 960)), `frame ${n}: centre ${px(frame, 540, 960)} is not the red POI box`).toBe(true);
    expect(Math.abs(red.cx - 540), `frame ${n}: red centroid x ${red.cx}`).toBeLessThan(25);
    expect(Math.abs(red.cy - 960), `frame ${n}: red centroid y ${red.cy}`).toBeLessThan(40);
  }
});

test('Keep: a portrait picture keeps the document frame\'s vertical FOV or its horizontal FOV', async () => {
  const still = async (size: { width: number; height: number }, aspectKeep: RenderLook['aspectKeep'], name: string) =>
    pngs((await render([RED], { documentText: ORBIT, format: 'png-zip', size, range: { first: 0, last: 0 }, times: [0], look: { ...PLAIN, aspectKeep } }, name)).bytes)[0]!;
  const reference = extent(await still({ width: 320, height: 180 }, 'vertical', 'keep-16x9.zip'), isRed);
  const vertical = extent(await still({ width: 180, height: 320 }, 'vertical', 'keep-vertical.zip'), isRed);
  const horizontal = extent(await still({ width: 180, height: 320 }, 'horizontal', 'keep-horizontal.zip'), isRed);
  const h = (e: typeof reference) => e.y1 - e.y0 + 1;
  const w = (e: typeof reference) => e.x1 - e.x0 + 1;
  // Vertical FOV kept: the box is the same fraction of the picture's height as in the document's frame.
  expect(Math.abs(h(vertical) / 320 - h(reference) / 180), `heights ${h(vertical)}/320 vs ${h(reference)}/180`).toBeLessThan(0.02);
  // Horizontal FOV kept: the same fraction of the width.
  expect(Math.abs(w(horizontal) / 180 - w(reference) / 320), `widths ${w(horizontal)}/180 vs ${w(reference)}/320`).toBeLessThan(0.02);
});

test('transparent background: PNG corners have alpha 0, the subject alpha 255; MP4 refuses with the reason', async () => {
  const [image] = pngs((await render([RED], { documentText: ORBIT, format: 'png-zip', size: { width: 320, height: 180 }, range: { first: 0, last: 0 }, look: { ...PLAIN, background: 'transparent' } }, 'transparent.zip')).bytes);
  for (const [x, y] of [[0, 0], [319, 0], [0, 179], [319, 179]] as const) expect(px(image!, x, y)[3], `corner ${x},${y}`).toBe(0);
  expect(px(image!, 160, 90)[3]).toBe(255);
  expect(isRed(px(image!, 160, 90))).toBe(true);
  const scene = await serveScene(page, boxesGltf([RED]));
  const refused = page.evaluate((i) => window.__optflowcamRender!.render(i), {
    documentText: ORBIT, format: 'mp4-avc', size: { width: 320, height: 180 }, quality: 'high', range: { first: 0, last: 0 }, showPaths: false, scene, fileName: 'x.mp4', look: { ...PLAIN, background: 'transparent' },
  } satisfies PageRenderInput);
  await expect(refused).rejects.toThrow(/MP4 \(H\.264\) has no alpha channel, so it cannot be transparent; choose WebM \(VP9\) or PNG sequence/);
});

test('transparent WebM (VP9): ffmpeg\'s libvpx-vp9 decodes an alpha plane with both values', async () => {
  requireFfmpeg();
  const { path } = await render([RED], { documentText: ORBIT, format: 'webm-vp9', size: { width: 320, height: 180 }, range: { first: 0, last: 3 }, look: { ...PLAIN, background: 'transparent' } }, 'transparent.webm');
  const r = spawnSync('ffmpeg', ['-v', 'error', '-c:v', 'libvpx-vp9', '-i', path, '-frames:v', '1', '-f', 'rawvideo', '-pix_fmt', 'rgba', '-'], { maxBuffer: 1 << 26 });
  expect(r.status, String(r.stderr)).toBe(0);
  const frame: Image = { width: 320, height: 180, rgba: new Uint8Array(r.stdout) };
  expect(frame.rgba.length).toBe(320 * 180 * 4);
  expect(px(frame, 2, 2)[3], 'corner alpha').toBeLessThanOrEqual(3);
  expect(px(frame, 160, 90)[3], 'subject alpha').toBeGreaterThanOrEqual(252);
});

/** Mean of `images` in linear light, per channel, as 8-bit sRGB. */
function linearMean(images: readonly Image[]): Uint8Array {
  const out = new Uint8Array(images[0]!.rgba.length);
  for (let i = 0; i < out.length; i++) {
    if (i % 4 === 3) out[i] = 255;
    else out[i] = toSrgb(images.reduce((s, im) => s + toLinear(im.rgba[i]!), 0) / images.length);
  }
  return out;
}

test('supersampling: the edge pixels of a thin bar differ from 1× and lie between 1× and an 8× reference', async () => {
  test.slow();
  const bar: Box = { at: [0, 0, 0], size: [0.02, 3, 0.02], rollZ: 0.35, colour: [250, 250, 250] };
  const doc = lookDocument([{ time: 0, eye: [0, 0, 4], poi: [0, 0, 0] }, { time: 1, eye: [0.1, 0, 4], poi: [0, 0, 0] }]);
  const still = async (size: { width: number; height: number }, supersample: 1 | 2 | 4, name: string) =>
    pngs((await render([bar], { documentText: doc, format: 'png-zip', size, range: { first: 0, last: 0 }, look: { ...PLAIN, supersample } }, name)).bytes)[0]!;
  const one = await still({ width: 160, height: 90 }, 1, 'bar-1x.zip');
  const two = await still({ width: 160, height: 90 }, 2, 'bar-2x.zip');
  const four = await still({ width: 160, height: 90 }, 4, 'bar-4x.zip');
  const big = await still({ width: 1280, height: 720 }, 1, 'bar-8x-source.zip');
  // The 8× reference: 8 × 8 blocks of the big picture averaged in linear light.
  const reference = new Uint8Array(160 * 90 * 4);
  for (let y = 0; y < 90; y++) for (let x = 0; x < 160; x++) for (let c = 0; c < 3; c++) {
    let s = 0;
    for (let j = 0; j < 8; j++) for (let i = 0; i < 8; i++) s += toLinear(big.rgba[4 * ((8 * y + j) * 1280 + 8 * x + i) + c]!);
    reference[4 * (y * 160 + x) + c] = toSrgb(s / 64);
  }
  // Edge pixels: where 1× is off the reference. The bar is half a pixel wide, so every pixel it touches is one.
  const edges: number[] = [];
  for (let i = 0; i < 160 * 90; i++) if (Math.abs(one.rgba[4 * i]! - reference[4 * i]!) > 6) edges.push(i);
  const judge = (image: Image) => {
    let differs = 0, between = 0, error = 0;
    for (const i of edges) {
      const [a, b, r] = [one.rgba[4 * i]!, image.rgba[4 * i]!, reference[4 * i]!];
      if (a !== b) differs++;
      if (b >= Math.min(a, r) - 2 && b <= Math.max(a, r) + 2) between++;
      error += Math.abs(b - r);
    }
    return { differs: differs / edges.length, between: between / edges.length, error: error / edges.length };
  };
  const [j1, j2, j4] = [judge(one), judge(two), judge(four)];
  console.log(`supersampling: ${edges.length} edge pixels; 2×: ${JSON.stringify(j2)}; 4×: ${JSON.stringify(j4)}; mean error 1× ${j1.error.toFixed(1)}`);
  expect(edges.length).toBeGreaterThan(20);
  for (const [name, j] of [['2×', j2], ['4×', j4]] as const) {
    expect(j.differs, `${name}: share of edge pixels that differ from 1×`).toBeGreaterThan(0.75);
    expect(j.between, `${name}: share of edge pixels between 1× and the 8× reference`).toBeGreaterThan(0.75);
  }
  expect(j2.error).toBeLessThan(0.6 * j1.error);
  expect(j4.error).toBeLessThan(j2.error);
});

test('motion blur: a frame is the linear-light mean of its sub-frames rendered on their own; shutter 0 is no blur', async () => {
  test.slow();
  // A fast pan: the POI sweeps 2 units sideways in 0.5 s past the red box.
  const pan = lookDocument([{ time: 0, eye: [0, 0, 5], poi: [-1, 0, 0] }, { time: 0.5, eye: [0, 0, 5], poi: [1, 0, 0] }]);
  const frame = 7;
  const size = { width: 192, height: 108 };
  const look = { ...PLAIN, shutterAngle: 180, subframes: 4 };
  const blurred = pngs((await render([RED], { documentText: pan, format: 'png-zip', size, range: { first: frame, last: frame }, look }, 'blur-180.zip')).bytes)[0]!;
  const t = frame / 30;
  const open = 180 / 360 / 30;
  const times = [0, 1, 2, 3].map((j) => t + ((j + 0.5) / 4 - 0.5) * open);
  const subframes = pngs((await render([RED], { documentText: pan, format: 'png-zip', size, range: { first: 0, last: 0 }, times, look: PLAIN }, 'blur-subframes.zip')).bytes);
  expect(subframes).toHaveLength(4);
  const mean = linearMean(subframes);
  let worst = 0, total = 0;
  for (let i = 0; i < mean.length; i++) {
    if (i % 4 === 3) continue;
    const d = Math.abs(mean[i]! - blurred.rgba[i]!);
    worst = Math.max(worst, d);
    total += d;
  }
  console.log(`motion blur vs mean of sub-frames: worst ${worst}, mean ${(total / (mean.length * 0.75)).toFixed(3)}`);
  expect(worst).toBeLessThanOrEqual(2);
  // The blur is real: the sub-frames differ from each other.
  const moved = subframes[0]!.rgba.reduce((n, v, i) => n + (Math.abs(v - subframes[3]!.rgba[i]!) > 40 ? 1 : 0), 0);
  expect(moved).toBeGreaterThan(100);
  const sharp = pngs((await render([RED], { documentText: pan, format: 'png-zip', size, range: { first: frame, last: frame }, look: PLAIN }, 'blur-none.zip')).bytes)[0]!;
  const closed = pngs((await render([RED], { documentText: pan, format: 'png-zip', size, range: { first: frame, last: frame }, look: { ...PLAIN, shutterAngle: 0, subframes: 16 } }, 'blur-0.zip')).bytes)[0]!;
  expect(Buffer.from(closed.rgba).equals(Buffer.from(sharp.rgba)), 'shutter 0 differs from no blur').toBe(true);
});

test('360° equirectangular: ffprobe shows spherical side data, and boxes appear at the longitude and latitude of their directions', async () => {
  test.slow();
  requireFfmpeg();
  // From the eye at (0, 0, 5) looking at the POI (origin): forward −Z, right +X, up +Y.
  const eye: [number, number, number] = [0, 0, 5];
  const GREEN: Box = { at: [4, 0, 5], size: [1, 1, 1], colour: [30, 220, 30] }; // right: longitude +90°
  const BLUE: Box = { at: [0, 3, 2], size: [1, 1, 1], colour: [30, 30, 230] }; // up and forward: latitude +45°
  const YELLOW: Box = { at: [0, 0, 9], size: [1, 1, 1], colour: [230, 220, 30] }; // behind: longitude 180°
  const still = lookDocument([{ time: 0, eye, poi: [0, 0, 0] }, { time: 0.1, eye: [0, 0, 5.001], poi: [0, 0, 0] }]);
  const [width, height] = [512, 256];
  const where = (lon: number, lat: number) => [Math.round((lon / 360 + 0.5) * width), Math.round((0.5 - lat / 180) * height)] as const;
  for (const [format, name] of [['mp4-avc', '360.mp4'], ['webm-vp9', '360.webm']] as const) {
    const { path } = await render([RED, GREEN, BLUE, YELLOW], { documentText: still, format, size: { width, height }, range: { first: 0, last: 2 }, look: { ...PLAIN, projection: 'equirect' } }, name);
    const r = spawnSync('ffprobe', ['-v', 'error', '-select_streams', 'v:0', '-show_entries', 'stream=width,height:stream_side_data', '-of', 'json', path], { encoding: 'utf8' });
    expect(r.status, r.stderr).toBe(0);
    const stream = JSON.parse(r.stdout).streams[0];
    expect(stream).toMatchObject({ width, height });
    expect(stream.side_data_list, `${name}: ${r.stdout}`).toContainEqual(expect.objectContaining({ side_data_type: 'Spherical Mapping', projection: 'equirectangular' }));
    expect(probe(path).frames).toBe(3);
    const frame = rgbaOf(decodeFrame(path, 0, width, height), width, height);
    writeFileSync(join(OUT, `${name}.frame0.rgba`), frame.rgba);
    const colourAt = (lon: number, lat: number) => px(frame, ...where(lon, lat));
    expect(isRed(colourAt(0, 0)), `POI at the centre: ${colourAt(0, 0)}`).toBe(true);
    // Colours by dominance (tone mapping and 4:2:0 chroma move them): green, blue, yellow.
    const [gr, gg, gb] = colourAt(90, 0);
    expect(gg! > 150 && gg! > gr! + 60 && gg! > gb! + 60, `green box at longitude +90°: ${colourAt(90, 0)}`).toBe(true);
    const [br, bg, bb] = colourAt(0, 45);
    expect(bb! > 150 && bb! > br! + 60 && bb! > bg! + 60, `blue box at latitude +45°: ${colourAt(0, 45)}`).toBe(true);
    const [yr, yg, yb] = px(frame, 2, height / 2);
    expect(yr! > 150 && yg! > 150 && yb! < yr! - 60, `yellow box behind, at the left edge: ${[yr, yg, yb]}`).toBe(true);
    // Empty directions show the scene's background colour, as in a flat frame (SHOT_BACKGROUND #24272d).
    const sky = colourAt(-90, -60);
    expect(Math.abs(sky[0]! - 0x24) + Math.abs(sky[1]! - 0x27) + Math.abs(sky[2]! - 0x2d), `background ${sky}`).toBeLessThan(12);
  }
});
