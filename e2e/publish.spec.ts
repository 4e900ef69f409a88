/**
 * Publish, end to end: the editor served by the share server (built with vite, as
 * `npm run serve` does) opens the user's own glTF, adds keyframes and publishes; a second,
 * fresh browser context opens the short link and gets the same keyframes with the scene
 * rendered. Also: sample scenes travel without an upload, upload progress, asking before
 * replacing autosaved work, the delete link, and Publish disabled without the server.
 */
import { test as base, expect, type Browser, type Page } from '@playwright/test';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { EditorPage } from './fixtures';
import { startE2eShareServer, type E2eShareServer } from './shareServer';
import { makeGlb } from '../server/testing';
import { l1, screenshotImage, type Image } from './pixels';
import { orangeAndGreen, writeGreenBox } from './sceneFiles';

const FIXTURES = fileURLToPath(new URL('fixtures', import.meta.url));
const CUBE = readFileSync(join(FIXTURES, 'orange-cube.glb'));
/** The cube's lit orange as the viewport shows it (centre pixel measured in scenes.spec.ts). */
const CUBE_ORANGE: [number, number, number] = [202, 133, 50];

let server: E2eShareServer;

/** Pixels of `image` within a summed channel distance of 60 from the cube's orange. */
function orangePixels(image: Image): number {
  let n = 0;
  const { rgba } = image;
  for (let i = 0; i < rgba.length; i += 4) if (l1([rgba[i]!, rgba[i + 1]!, rgba[i + 2]!], CUBE_ORANGE) < 60) n++;
  return n;
}

const test = base.extend<{ pageErrors: string[] }>({
  pageErrors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    await use(errors);
  },
});

test.describe.configure({ mode: 'serial' });
test.beforeAll(async () => {
  test.setTimeout(180_000);
  server = await startE2eShareServer();
});
test.afterAll(async () => {
  await server?.dispose();
});

/** Opens `path` of the share server in `page` and waits for the editor. */
async function openEditor(page: Page, path = '/'): Promise<EditorPage> {
  const editor = new EditorPage(page);
  await page.goto(`${server.url}${path}`);
  await page.waitForFunction(() => window.__optflowcamTest !== undefined);
  await page.evaluate(() => window.__optflowcamTest!.ready);
  await expect(editor.canvas).toBeVisible();
  return editor;
}

async function openSceneFile(editor: EditorPage, file: string): Promise<void> {
  const chooser = editor.page.waitForEvent('filechooser');
  await editor.button('Open scene…').click();
  await (await chooser).setFiles(file);
}

/** Publishes through the toolbar and returns the links the dialog shows. */
async function publish(editor: EditorPage): Promise<{ url: string; deleteUrl: string }> {
  const button = editor.button('Publish');
  await expect(button).toBeEnabled();
  await button.click();
  const dialog = editor.page.getByRole('dialog', { name: 'Publish' });
  const link = dialog.getByRole('textbox', { name: 'Shot link' });
  await expect(link).toBeVisible();
  const url = await link.inputValue();
  const deleteUrl = await dialog.getByRole('textbox', { name: 'Delete link' }).inputValue();
  return { url, deleteUrl };
}

async function freshPage(browser: Browser): Promise<{ page: Page; close: () => Promise<void> }> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const page = await context.newPage();
  return { page, close: () => context.close() };
}

test('own glTF + keyframes → Publish → a fresh browser opens the link with the same keyframes and the scene', async ({ page, browser, pageErrors }, testInfo) => {
  const editor = await openEditor(page);
  await openSceneFile(editor, join(FIXTURES, 'orange-cube.glb'));
  await expect(editor.status).toContainText('Opened "orange-cube.glb"');
  await editor.orbit(60, 20);
  await editor.button('Add keyframe').click();
  await editor.orbit(-120, -10);
  await editor.wheel(200, 2);
  await editor.button('Add keyframe').click();
  const published = await editor.document();
  expect(published.scene.kind).toBe('file');

  const { url, deleteUrl } = await publish(editor);
  expect(url).toMatch(new RegExp(`^${server.url}/s/[A-Za-z0-9_-]{16}$`));
  expect(deleteUrl).toMatch(new RegExp(`^${url}#delete=[A-Za-z0-9_-]{43}$`));
  await expect(editor.page.getByRole('dialog', { name: 'Publish' })).toContainText('The scene "orange-cube.glb" was uploaded with it.');
  await page.screenshot({ path: testInfo.outputPath('publish-dialog.png') });
  await editor.page.getByRole('button', { name: 'Done' }).click();
  await expect(editor.status).toContainText(`Published: ${url}`);
  expect(await server.service.index.counts()).toMatchObject({ shots: 1, scenes: 1, sceneBytes: CUBE.length });

  const other = await freshPage(browser);
  try {
    const viewer = await openEditor(other.page, new URL(url).pathname);
    await expect(viewer.status).toContainText('Opened the published shot');
    expect(await viewer.document()).toEqual(published);
    expect(new URL(other.page.url()).pathname).toBe('/');
    await viewer.nextFrame();
    await other.page.screenshot({ path: testInfo.outputPath('opened-shot.png') });
    const orange = await viewer.countPixels(CUBE_ORANGE, 60);
    expect(orange, 'the orange cube is not rendered in the opened shot').toBeGreaterThan(2000);

    // The same short link with ?player: the player, with the uploaded scene, plays the shot.
    await other.page.goto(`${url}?player`);
    await other.page.waitForFunction(() => (window as { __optflowcamPlayer?: unknown }).__optflowcamPlayer !== undefined);
    const playerCanvas = other.page.getByTestId('player-canvas');
    await expect(playerCanvas).toBeVisible();
    await expect(other.page.getByRole('button', { name: 'Add keyframe' })).toHaveCount(0);
    const time = other.page.getByRole('slider', { name: 'Time' });
    await other.page.getByRole('button', { name: 'Play' }).click();
    await expect.poll(async () => Number(await time.inputValue())).toBeGreaterThan(0.3);
    await other.page.getByRole('button', { name: 'Pause' }).click();
    // Where playback got before Pause depends on the machine's load, and the shot frames the cube
    // only part of the time: scrub through the shot and keep the frame that shows most of it.
    let image = (await screenshotImage(playerCanvas, testInfo.outputPath('published-player.png'))).image;
    for (let t = 0; t <= 19 && orangePixels(image) <= 2000; t += 0.5) {
      await time.fill(String(t));
      await viewer.nextFrame();
      image = (await screenshotImage(playerCanvas, testInfo.outputPath('published-player.png'))).image;
    }
    expect(orangePixels(image), 'the orange cube is not rendered in the player').toBeGreaterThan(2000);
    await expect(other.page.getByRole('link', { name: 'Open in editor' })).toHaveAttribute('href', url);
  } finally {
    await other.close();
  }

  // Publishing again (after an edit) gives a new link and does not upload the scene again.
  await editor.button('Add keyframe').click();
  const second = await publish(editor);
  expect(second.url).not.toBe(url);
  await expect(editor.page.getByRole('dialog', { name: 'Publish' })).toContainText('was already on the server');
  expect(await server.service.index.counts()).toMatchObject({ shots: 2, scenes: 1 });
  expect(pageErrors).toEqual([]);
});

test('a sample-scene shot travels without an upload; opening a link over autosaved work asks first', async ({ page, browser }) => {
  const before = await server.service.index.counts();
  const editor = await openEditor(page);
  await editor.button('Add keyframe').click();
  const published = await editor.document();
  expect(published.scene).toEqual({ kind: 'sample', id: 'tabletop' });
  const { url } = await publish(editor);
  await editor.page.getByRole('button', { name: 'Done' }).click();
  expect(await server.service.index.counts()).toMatchObject({ shots: before.shots + 1, scenes: before.scenes });

  const other = await freshPage(browser);
  try {
    // Work of its own (autosaved), then the link: the editor asks; "Keep my work" keeps it.
    const viewer = await openEditor(other.page);
    await viewer.orbit(80, 0);
    await viewer.button('Add keyframe').click();
    const own = await viewer.document();
    expect(own.keyframes.length).toBe(published.keyframes.length);
    expect(own).not.toEqual(published);
    await other.page.goto(url);
    const ask = other.page.getByRole('dialog', { name: 'Open the published shot?' });
    await expect(ask).toBeVisible();
    await ask.getByRole('button', { name: 'Keep my work' }).click();
    await expect(viewer.status).toContainText('Kept your work');
    expect(await viewer.document()).toEqual(own);
    await other.page.goto(url);
    await other.page.getByRole('dialog', { name: 'Open the published shot?' }).getByRole('button', { name: 'Open published shot' }).click();
    await expect(viewer.status).toContainText('Opened the published shot');
    expect(await viewer.document()).toEqual(published);
  } finally {
    await other.close();
  }
});

test('a large scene shows upload progress', async ({ page }, testInfo) => {
  const editor = await openEditor(page);
  const big = join(testInfo.outputDir, 'big-cube.glb');
  mkdirSync(testInfo.outputDir, { recursive: true });
  writeFileSync(big, withPadding(CUBE, 6_000_000));
  await openSceneFile(editor, big);
  await expect(editor.status).toContainText('Opened "big-cube.glb"');
  // A slow uplink (4 MB/s) so the upload takes about 1.5 s.
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Network.enable');
  await cdp.send('Network.emulateNetworkConditions', { offline: false, latency: 0, downloadThroughput: -1, uploadThroughput: 4_000_000 });
  await editor.button('Publish').click();
  const dialog = page.getByRole('dialog', { name: 'Publish' });
  await expect(dialog).toContainText('Uploading the scene "big-cube.glb"');
  await expect(dialog.getByText(/^[1-9]\d?\.\d of 6\.\d MB \([1-9]\d? %\)$/)).toBeVisible();
  await page.screenshot({ path: testInfo.outputPath('upload-progress.png') });
  await expect(dialog.getByRole('textbox', { name: 'Shot link' })).toBeVisible({ timeout: 30_000 });
});

test('the delete link deletes the shot after asking; the shot link then says so', async ({ page, browser }) => {
  const editor = await openEditor(page);
  await editor.button('Add keyframe').click();
  const { url, deleteUrl } = await publish(editor);
  await editor.page.getByRole('button', { name: 'Done' }).click();

  const other = await freshPage(browser);
  try {
    await other.page.goto(deleteUrl);
    const ask = other.page.getByRole('dialog', { name: 'Delete the published shot?' });
    await expect(ask).toBeVisible();
    expect(other.page.url()).toBe(`${server.url}/`);
    await ask.getByRole('button', { name: 'Delete shot' }).click();
    const viewer = new EditorPage(other.page);
    await expect(viewer.status).toContainText('was deleted');
    await other.page.goto(url);
    await expect(viewer.status).toContainText('There is no published shot');
  } finally {
    await other.close();
  }
});

test('without the share server (npm start) Publish is disabled, and a click says why', async ({ page }) => {
  const editor = new EditorPage(page);
  await editor.open();
  const button = editor.button('Publish');
  await expect(button).toHaveAccessibleDescription(/start the editor with npm run serve/);
  await expect(button).toBeDisabled();
  await expect(button).toHaveAttribute('title', /^Publish — Publishing needs the share server/);
  await button.click({ force: true });
  await expect(editor.status).toHaveText('Publishing needs the share server: start the editor with npm run serve (this page was started without it, e.g. by npm start).');
  await expect(page.getByRole('dialog')).toHaveCount(0);
});

/** The cube GLB with `extra` bytes appended to its binary chunk (same geometry, larger file). */
function withPadding(glb: Buffer, extra: number): Buffer {
  const jsonLength = glb.readUInt32LE(12);
  const json = JSON.parse(glb.subarray(20, 20 + jsonLength).toString('utf8'));
  const binStart = 20 + jsonLength;
  const bin = glb.subarray(binStart + 8, binStart + 8 + glb.readUInt32LE(binStart));
  return makeGlb(json, Buffer.concat([bin, Buffer.alloc(extra, 7)]));
}

test('a player link to a shot that does not exist (or was deleted) says so, not "could not start"', async ({ page }, testInfo) => {
  await page.goto(`${server.url}/s/AAAAAAAAAAAAAAAA?player`);
  await expect(page.getByRole('heading', { name: 'This shot does not exist (or was deleted)' })).toBeVisible();
  await expect(page.getByRole('alert')).toContainText('There is no published shot "AAAAAAAAAAAAAAAA" on this server.');
  await expect(page.getByText('could not start')).toHaveCount(0);
  await page.screenshot({ path: testInfo.outputPath('missing-shot-player.png') });
});
/** Share of `image` in the splat ball's orange (judged by hue; the ball is lit by its own baked shading). */
function splatOrangeShare(image: Image): number {
  let n = 0;
  const { rgba } = image;
  for (let i = 0; i < rgba.length; i += 4) if (rgba[i]! > 150 && rgba[i]! > rgba[i + 1]! + 40 && rgba[i + 1]! > rgba[i + 2]! + 20) n++;
  return n / (rgba.length / 4);
}

test('a splat scene (.spz, SPZ v4) → Publish → a fresh browser opens the link with the same keyframes and the splats rendered', async ({ page, browser, pageErrors }, testInfo) => {
  test.setTimeout(240_000);
  const spz = join(FIXTURES, 'splats', 'ball.spz');
  const editor = await openEditor(page);
  await openSceneFile(editor, spz);
  await expect(editor.status).toContainText('Opened "ball.spz"', { timeout: 60_000 });
  await editor.clearKeyframes();
  await editor.orbit(40, 10);
  await editor.button('Add keyframe').click();
  await editor.orbit(-80, -10);
  await editor.button('Add keyframe').click();
  const published = await editor.document();
  expect(published.scene).toMatchObject({ kind: 'file', name: 'ball.spz' });
  const { url } = await publish(editor);
  await expect(editor.page.getByRole('dialog', { name: 'Publish' })).toContainText('The scene "ball.spz" was uploaded with it.');
  await editor.page.getByRole('button', { name: 'Done' }).click();
  const stored = await server.service.index.scene((published.scene as { sha256: string }).sha256);
  expect(stored).toMatchObject({ format: 'spz', bytes: readFileSync(spz).length });

  const other = await freshPage(browser);
  try {
    const viewer = await openEditor(other.page, new URL(url).pathname);
    await expect(viewer.status).toContainText('Opened the published shot', { timeout: 60_000 });
    expect(await viewer.document()).toEqual(published);
    await expect
      .poll(async () => {
        await viewer.nextFrame();
        return splatOrangeShare((await screenshotImage(viewer.canvas, testInfo.outputPath('published-splat.png'))).image);
      }, { message: 'the splat ball is rendered in the opened shot', timeout: 30_000 })
      .toBeGreaterThan(0.02);
  } finally {
    await other.close();
  }
  expect(pageErrors).toEqual([]);
});

test('a splat scene with an added glTF → Publish uploads both → a fresh browser opens the link with the whole scene, in the editor and the player', async ({ page, browser, pageErrors }, testInfo) => {
  test.setTimeout(240_000);
  const box = testInfo.outputPath('green-box.glb');
  await writeGreenBox(box);
  const editor = await openEditor(page);
  await openSceneFile(editor, join(FIXTURES, 'splats', 'ball.spz'));
  await expect(editor.status).toContainText('Opened "ball.spz"', { timeout: 60_000 });
  const chooser = editor.page.waitForEvent('filechooser');
  await editor.button('Add to scene…').click();
  await (await chooser).setFiles(box);
  await expect(editor.status).toContainText('Added "green-box.glb"', { timeout: 60_000 });
  await editor.button('Frame scene').click();
  await editor.clearKeyframes();
  await editor.button('Add keyframe').click();
  await editor.orbit(30, 0);
  await editor.button('Add keyframe').click();
  const published = await editor.document();
  expect(published).toMatchObject({ version: 3, scene: { kind: 'file', name: 'ball.spz', parts: [{ name: 'green-box.glb' }] } });
  const { url } = await publish(editor);
  // The box is new to the server; the ball may be there already (the splat test before this one published it).
  const dialog = editor.page.getByRole('dialog', { name: 'Publish' });
  await expect(dialog).toContainText(/Uploaded with it: (?:"[^"]*", )*"green-box\.glb"/);
  await expect(dialog).toContainText('"ball.spz"');
  await editor.page.getByRole('button', { name: 'Done' }).click();
  const id = new URL(url).pathname.split('/').pop()!;
  const parts = published.scene.kind === 'file' ? published.scene.parts ?? [] : [];
  for (const sha256 of [(published.scene as { sha256: string }).sha256, ...parts.map((p) => p.sha256)]) expect(await server.service.index.scene(sha256), `scene ${sha256} on the server`).toBeDefined();
  expect(await server.service.index.shot(id)).toMatchObject({ partSha256s: parts.map((p) => p.sha256) });

  const other = await freshPage(browser);
  try {
    const viewer = await openEditor(other.page, new URL(url).pathname);
    await expect(viewer.status).toContainText('Opened the published shot', { timeout: 60_000 });
    expect(await viewer.document()).toEqual(published);
    await expect(viewer.page.getByRole('list', { name: 'Scene parts' }).getByRole('listitem')).toHaveText(['ball.spz', 'green-box.glb']);
    await viewer.button('Frame scene').click();
    await expect
      .poll(async () => {
        await viewer.nextFrame();
        const { orange, green } = orangeAndGreen((await screenshotImage(viewer.canvas, testInfo.outputPath('published-parts.png'))).image);
        return orange > 0.005 && green > 0.005;
      }, { message: 'the splat ball and the added box in the opened shot', timeout: 30_000 })
      .toBe(true);

    await other.page.goto(`${url}?player`);
    const canvas = other.page.getByTestId('player-canvas');
    await expect(canvas).toBeVisible({ timeout: 60_000 });
    await expect(other.page.getByRole('note')).toHaveCount(0);
    await expect
      .poll(async () => {
        const { orange, green } = orangeAndGreen((await screenshotImage(canvas, testInfo.outputPath('published-parts-player.png'))).image);
        return orange > 0.005 && green > 0.005;
      }, { message: 'the player shows the splat ball and the added box', timeout: 30_000 })
      .toBe(true);
  } finally {
    await other.close();
  }
  expect(pageErrors).toEqual([]);
});
