/**
 * Gaussian splats as scenes (issue 18): every splat format opens with Open scene… and renders
 * (pixels: the orange ball with its blue band is on screen; no page errors); a truncated file
 * and a file with the wrong extension give their messages and keep the scene; the POI under
 * the screen centre lands on the splat surface; Render video of the splat sample decodes with
 * ffmpeg frame by frame with no blank frame and no sort flicker.
 *
 * Fixtures (e2e/fixtures/splats/, scripts/splats/makeFixtures.mjs): .spz v4 and v3,
 * .compressed.ply and .sog are written by @playcanvas/splat-transform (third party) from our
 * 3DGS .ply (SH 0 and 3); .splat is written by our writer (no third-party .splat writer exists on
 * npm); .ksplat has no fixture (its only writer is the viewer this project avoids).
 * Screenshots are kept under test-results/splats/.
 */
import { copyFileSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Download } from '@playwright/test';
import { EditorPage, expect, test } from './fixtures';
import { screenshotImage, type Image } from './pixels';
import { collectErrors, openSceneFile } from './sceneFiles';
import { decodeFrame, probe, requireFfmpeg } from './media';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const FIXTURES = join(ROOT, 'e2e/fixtures/splats');
const OUT = join(ROOT, 'test-results', 'splats');
mkdirSync(OUT, { recursive: true });


/** Shares of the canvas in the ball's orange and its blue band (judged by hue). */
function ballShares(image: Image): { orange: number; blue: number } {
  let orange = 0;
  let blue = 0;
  const n = image.width * image.height;
  for (let i = 0; i < n; i++) {
    const [r, g, b] = [image.rgba[4 * i]!, image.rgba[4 * i + 1]!, image.rgba[4 * i + 2]!];
    if (r > 150 && r > g + 40 && g > b + 20) orange++;
    else if (b > 110 && b > r + 50 && b > g + 20) blue++;
  }
  return { orange: orange / n, blue: blue / n };
}

async function shoot(editor: EditorPage, name: string): Promise<Image> {
  // Spark sorts in a worker: let the viewport draw the sorted splats.
  await editor.nextFrame();
  await editor.page.waitForTimeout(0);
  await editor.nextFrame();
  return (await screenshotImage(editor.canvas, join(OUT, `${name}.png`))).image;
}

const FORMATS = ['ball.ply', 'ball-sh3.ply', 'ball.spz', 'ball-v3.spz', 'ball-sh3.spz', 'ball.compressed.ply', 'ball.sog', 'ball.splat'] as const;

test('every splat format opens with Open scene… and renders the ball', async ({ editor }) => {
  test.setTimeout(240_000);
  const errors = collectErrors(editor.page);
  for (const name of FORMATS) {
    await openSceneFile(editor, join(FIXTURES, name));
    await expect(editor.status).toContainText(`Opened "${name}"`, { timeout: 60_000 });
    const doc = await editor.document();
    expect(doc.scene).toMatchObject({ kind: 'file', name });
    await expect.poll(async () => ballShares(await shoot(editor, name.replace(/\./g, '_'))).orange, { message: `${name}: orange share`, timeout: 20_000 }).toBeGreaterThan(0.03);
    const shares = ballShares(await shoot(editor, name.replace(/\./g, '_')));
    console.log(`${name}: ${JSON.stringify(shares)}`);
    expect(shares.blue, `${name}: the blue band`).toBeGreaterThan(0.002);
  }
  expect(errors).toEqual([]);
});

test('a truncated file and a file with the wrong extension say so and keep the scene', async ({ editor }) => {
  test.setTimeout(120_000);
  const errors = collectErrors(editor.page);
  await openSceneFile(editor, join(FIXTURES, 'ball.spz'));
  await expect(editor.status).toContainText('Opened "ball.spz"', { timeout: 60_000 });
  const spz = readFileSync(join(FIXTURES, 'ball.spz'));
  const truncated = join(OUT, 'truncated.spz');
  writeFileSync(truncated, spz.subarray(0, spz.length - 5000));
  await openSceneFile(editor, truncated);
  await expect(editor.status).toContainText('Could not open the scene "truncated.spz": It ends early', { timeout: 30_000 });
  await expect(editor.status).toContainText('The current scene is unchanged.');
  const wrong = join(OUT, 'capture.spz');
  copyFileSync(join(FIXTURES, 'ball.ply'), wrong);
  await openSceneFile(editor, wrong);
  await expect(editor.status).toContainText('Could not open the scene "capture.spz": It is named .spz but its content is a PLY file', { timeout: 30_000 });
  expect((await editor.document()).scene).toMatchObject({ kind: 'file', name: 'ball.spz' });
  expect(ballShares(await shoot(editor, 'kept-after-errors')).orange).toBeGreaterThan(0.03);
  await expect(editor.page.getByTestId('load-progress')).toBeHidden();
  expect(errors).toEqual([]);
});

test('the POI under the screen centre is on the splat surface (Spark raycast), not the orbit target', async ({ editor }) => {
  test.setTimeout(120_000);
  await editor.clearKeyframes();
  await openSceneFile(editor, join(FIXTURES, 'ball.spz'));
  await expect(editor.status).toContainText('Opened "ball.spz"', { timeout: 60_000 });
  await editor.button('Add keyframe').click();
  const key = (await editor.document()).keyframes.at(-1)!;
  const radius = Math.hypot(...key.poi);
  // The ball is a shell of radius 1 around the origin (the framed target): the hit is on its near side.
  expect(radius, `POI ${key.poi.join(', ')}`).toBeGreaterThan(0.85);
  expect(radius).toBeLessThan(1.15);
  const eyeToPoi = Math.hypot(...key.eyeOffset);
  const eye = key.poi.map((p, i) => p + key.eyeOffset[i]!);
  expect(eyeToPoi).toBeLessThan(Math.hypot(...eye));
});

test('Render video of the splat sample at 640×360: every frame decodes, none blank, no sort flicker', async ({ editor }) => {
  // SwiftShader (no GPU) draws the garden's splats on the CPU: this test took 3.1 min on the
  // project's 2-core machine under load (load average 7–10), after each frame's sort stopped
  // making the viewport draw too (sparkHost: a redraw goes to the sort's own renderer).
  test.setTimeout(900_000);
  requireFfmpeg();
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption('garden');
  const confirm = editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' });
  await expect.poll(async () => (await confirm.isVisible()) || (await editor.document()).scene.kind === 'sample' && ((await editor.document()).scene as { id: string }).id === 'garden', { timeout: 90_000 }).toBe(true);
  if (await confirm.isVisible()) await confirm.click();
  await expect.poll(async () => ((await editor.document()).scene as { id?: string }).id, { timeout: 90_000 }).toBe('garden');
  await shoot(editor, 'garden-editor');
  await editor.button('Render video').click();
  const dialog = editor.page.getByRole('dialog', { name: 'Render video' });
  await expect(dialog.getByRole('combobox', { name: 'Format' })).toBeEnabled();
  await dialog.getByRole('combobox', { name: 'Format' }).selectOption({ label: 'MP4 (H.264)' });
  await dialog.getByRole('combobox', { name: 'Resolution' }).selectOption({ label: '640×360 (360p)' });
  // SwiftShader draws the garden's full-screen splats on the CPU (about 20 s a 640×360 frame here): 12 frames.
  const FRAMES = 12;
  await dialog.getByRole('combobox', { name: 'Frames' }).selectOption('range');
  await dialog.getByRole('spinbutton', { name: 'From frame' }).fill('0');
  await dialog.getByRole('spinbutton', { name: 'To frame' }).fill(String(FRAMES - 1));
  const [file] = await Promise.all([editor.page.waitForEvent('download', { timeout: 0 }), dialog.getByRole('button', { name: 'Render', exact: true }).click()]);
  const path = join(OUT, 'garden-640x360.mp4');
  await (file as Download).saveAs(path);
  expect(probe(path)).toMatchObject({ codec: 'h264', width: 640, height: 360, frames: FRAMES });
  const means: number[] = [];
  const changes: number[] = [];
  let previous: Uint8Array | null = null;
  for (let n = 0; n < FRAMES; n++) {
    const rgb = decodeFrame(path, n, 640, 360);
    let sum = 0;
    let sumSq = 0;
    for (let i = 0; i < rgb.length; i++) {
      sum += rgb[i]!;
      sumSq += rgb[i]! * rgb[i]!;
    }
    const mean = sum / rgb.length;
    const spread = Math.sqrt(sumSq / rgb.length - mean * mean);
    // Not blank: the garden fills the frame with texture (an empty frame is the flat background).
    expect(spread, `frame ${n}: pixel spread`).toBeGreaterThan(20);
    means.push(mean);
    if (previous) {
      let diff = 0;
      for (let i = 0; i < rgb.length; i++) diff += Math.abs(rgb[i]! - previous[i]!);
      changes.push(diff / rgb.length);
    }
    previous = rgb;
  }
  const sorted = [...changes].sort((a, b) => a - b);
  const median = sorted[Math.floor(sorted.length / 2)]!;
  console.log(`garden: frame-to-frame change median ${median.toFixed(2)}, max ${sorted.at(-1)!.toFixed(2)}, min ${sorted[0]!.toFixed(2)}; means ${means.map((m) => m.toFixed(0)).join(' ')}`);
  // The camera moves every frame, smoothly: each change is within the motion's own range — a
  // frame drawn with the previous frame's sort pops splats and spikes the change.
  expect(sorted[0]!, 'the camera moves in every frame').toBeGreaterThan(0.05);
  for (let i = 1; i < changes.length; i++) expect(changes[i]!, `change into frame ${i + 1} vs into frame ${i}`).toBeLessThan(Math.max(2.5 * changes[i - 1]!, median * 2.5));
});

test('extreme scale: a splat 10⁷ and 10⁹ units from the origin renders as it does at the origin (no jitter)', async ({ editor }) => {
  test.setTimeout(600_000);
  const bytes = [...readFileSync(join(FIXTURES, 'ball.spz'))];
  const render = (offset: number) =>
    editor.page.evaluate(async ({ bytes, offset }) => {
      const helper = '/e2e/browser/splatAtDistance.ts';
      const { renderSplatAt } = (await import(/* @vite-ignore */ helper)) as typeof import('./browser/splatAtDistance');
      return renderSplatAt(bytes, 'ball.spz', offset, 320, 180);
    }, { bytes, offset });
  const atOrigin = await render(0);
  const image = (rgba: number[]): Image => ({ width: 320, height: 180, rgba: new Uint8Array(rgba) });
  expect(ballShares(image(atOrigin)).orange, 'the ball at the origin').toBeGreaterThan(0.05);
  for (const offset of [1e7, 1e9]) {
    const far = await render(offset);
    let sum = 0;
    let differing = 0;
    for (let i = 0; i < far.length; i += 4) {
      const d = Math.max(Math.abs(far[i]! - atOrigin[i]!), Math.abs(far[i + 1]! - atOrigin[i + 1]!), Math.abs(far[i + 2]! - atOrigin[i + 2]!));
      sum += d;
      if (d > 24) differing++;
    }
    const share = differing / (far.length / 4);
    console.log(`offset ${offset}: mean channel difference ${(sum / (far.length / 4)).toFixed(3)}, ${(share * 100).toFixed(3)} % of pixels differ by > 24`);
    // Without the floating origin Spark snaps centres to float32 steps (1 unit at 10⁷): the ball breaks into slices.
    expect(share, `offset ${offset}: pixels that differ from the ball at the origin`).toBeLessThan(0.002);
  }
});
