/**
 * Add to scene… (issue 18 item 1): a splat opened with Open scene… (the orange ball with its blue
 * band, radius 1 at the origin) and a glTF added to it (a green box beside it, written here by
 * glTF-Transform) show together in one world; Pick POI on the box puts the POI on the box's
 * surface; Remove takes the part away and Undo brings it back; a reload reopens both files from
 * the browser's store; a truncated point cloud given to Add to scene… says so and keeps both
 * parts; a drop with Shift held adds instead of replacing (the same file again is refused).
 * Splat fixture: e2e/fixtures/splats (splat-transform). Screenshots: test-results/addScene/.
 */
import { spawnSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { unzipSync } from 'fflate';
import { basename, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { EditorPage, expect, test } from './fixtures';
import { freshEditor } from './io';
import { seriousViolations } from './axe';
import { E2E_ORIGIN } from './origin';
import { encodeShareFragment } from '../web/headless/export/share';
import { decodePng, screenshotImage } from './pixels';
import { BOX_CENTRE, BOX_HALF, collectErrors, openSceneFile, orangeAndGreen as shares, writeGreenBox } from './sceneFiles';
import { pngRgb, rgbImage } from './media';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const SPLAT = join(ROOT, 'e2e/fixtures/splats/ball.spz');
const OUT = join(ROOT, 'test-results', 'addScene');
mkdirSync(OUT, { recursive: true });

async function shoot(editor: EditorPage, name: string): Promise<{ orange: number; green: number }> {
  // Spark sorts in a worker: let the viewport draw the sorted splats.
  await editor.nextFrame();
  await editor.nextFrame();
  const found = shares((await screenshotImage(editor.canvas, join(OUT, `${name}.png`))).image);
  console.log(`${name}: ${JSON.stringify(found)}`);
  return found;
}

/** Waits until both the ball and the box are on screen. */
async function expectBothVisible(editor: EditorPage, name: string): Promise<void> {
  await expect.poll(async () => {
    const { orange, green } = await shoot(editor, name);
    return orange > 0.005 && green > 0.005;
  }, { message: `${name}: the orange ball and the green box on screen`, timeout: 30_000 }).toBe(true);
}

async function addSceneFile(editor: EditorPage, path: string): Promise<void> {
  const chooser = editor.page.waitForEvent('filechooser');
  await editor.button('Add to scene…').click();
  await (await chooser).setFiles(path);
}

const BOX = join(OUT, 'green-box.glb');

async function openSplatAndAddBox(editor: EditorPage): Promise<void> {
  await writeGreenBox(BOX);
  await openSceneFile(editor, SPLAT);
  await expect(editor.status).toContainText('Opened "ball.spz"', { timeout: 60_000 });
  await addSceneFile(editor, BOX);
  await expect(editor.status).toContainText('Added "green-box.glb"', { timeout: 60_000 });
  await editor.button('Frame scene').click();
}

test('a glTF added to a splat scene shows with it, takes a picked POI, and Remove / Undo take it away and back', async ({ editor }) => {
  test.setTimeout(180_000);
  const errors = collectErrors(editor.page);
  await editor.open();
  await openSplatAndAddBox(editor);
  const doc = await editor.document();
  expect(doc.version).toBe(3);
  expect(doc.scene).toMatchObject({ kind: 'file', name: 'ball.spz', parts: [{ name: 'green-box.glb' }] });
  const panel = editor.page.getByRole('region', { name: 'Scene parts panel' });
  await expect(panel.getByRole('list', { name: 'Scene parts' }).getByRole('listitem')).toHaveText(['ball.spz', 'green-box.glb']);
  expect(await seriousViolations(editor.page, '.scene-parts-panel'), 'the Scene parts panel').toEqual([]);
  await expectBothVisible(editor, 'both');
  await editor.page.screenshot({ path: join(OUT, 'page.png') });

  // Pick POI on the box: the first keyframe's POI lands on the box's surface (a face is BOX_HALF from its centre).
  await editor.options().first().click();
  await editor.button('Pick POI').click();
  const at = await editor.screenPosition([...BOX_CENTRE]);
  await editor.page.mouse.click(at.x, at.y);
  await expect.poll(async () => {
    const poi = (await editor.document()).keyframes[0]!.poi;
    return Math.max(...poi.map((c, i) => Math.abs(c - BOX_CENTRE[i]!)));
  }, { message: 'the picked POI on the box surface' }).toBeCloseTo(BOX_HALF, 3);

  await panel.getByRole('button', { name: 'Remove green-box.glb from the scene' }).click();
  await expect(editor.status).toContainText('Removed "green-box.glb" from the scene');
  const removed = await editor.document();
  expect(removed.version).toBe(3);
  expect(removed.scene).not.toHaveProperty('parts');
  await expect(panel).toBeHidden();
  await expect.poll(async () => (await shoot(editor, 'removed')).green, { message: 'no green box after Remove' }).toBeLessThan(0.0005);

  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).scene).toMatchObject({ parts: [{ name: 'green-box.glb' }] });
  await expectBothVisible(editor, 'undone');
  expect(errors).toEqual([]);
});

test('a reload reopens every part, a truncated file given to Add to scene… keeps both, and a share link names every part', async ({ editor, browser }) => {
  test.setTimeout(180_000);
  const errors = collectErrors(editor.page);
  await editor.open();
  await openSplatAndAddBox(editor);
  const saved = await editor.document();

  await editor.page.reload();
  await editor.page.waitForFunction(() => window.__optflowcamTest !== undefined);
  await editor.page.evaluate(() => window.__optflowcamTest!.ready);
  expect(await editor.document()).toEqual(saved);
  await expect(editor.page.getByRole('list', { name: 'Scene parts' }).getByRole('listitem')).toHaveCount(2);
  await editor.button('Frame scene').click();
  await expectBothVisible(editor, 'reloaded');
  await expect(editor.status).not.toContainText('not in this browser');

  const ply = readFileSync(join(ROOT, 'e2e/fixtures/points/sphere.ply'));
  const truncated = join(OUT, 'cut.ply');
  writeFileSync(truncated, ply.subarray(0, ply.length - 50_000));
  await addSceneFile(editor, truncated);
  await expect(editor.status).toContainText('Could not add the file "cut.ply" to the scene', { timeout: 30_000 });
  await expect(editor.status).toContainText('truncated');
  await expect(editor.status).toContainText('The scene is unchanged.');
  expect(await editor.document()).toEqual(saved);
  await expectBothVisible(editor, 'after-truncated');

  // A drop with Shift held adds; the same file again is refused as already there.
  const viewport = editor.page.getByRole('main', { name: 'Viewport' }).locator('.viewport');
  const transfer = await editor.page.evaluateHandle(({ name, base64 }) => {
    const dt = new DataTransfer();
    dt.items.add(new File([Uint8Array.from(atob(base64), (c) => c.charCodeAt(0))], name));
    return dt;
  }, { name: basename(BOX), base64: readFileSync(BOX).toString('base64') });
  await viewport.dispatchEvent('drop', { dataTransfer: transfer, shiftKey: true });
  await expect(editor.status).toContainText('"green-box.glb" is already in the scene', { timeout: 30_000 });
  expect(await editor.document()).toEqual(saved);
  expect(errors).toEqual([]);

  // A share link carries the names, not the files: a browser without them names both, and Add to scene… says why it cannot run.
  const other = await freshEditor(browser, `${E2E_ORIGIN}/${encodeShareFragment(saved)}`);
  try {
    await expect(other.status).toContainText('made for the scene files "ball.spz", "green-box.glb", which links cannot carry', { timeout: 30_000 });
    expect(await other.document()).toEqual(saved);
    const add = other.button('Add to scene…');
    await expect(add).toHaveAttribute('aria-disabled', 'true');
    await expect(add).toHaveAttribute('aria-description', /"ball\.spz" is not open: open it with Open scene… first/);
  } finally {
    await other.page.context().close();
  }
});

test('Render frame of a combined scene shows every part (the splat sorted for the frame, the added glTF)', async ({ editor }) => {
  test.setTimeout(180_000);
  const errors = collectErrors(editor.page);
  await editor.open();
  await openSplatAndAddBox(editor);
  // A path of two keyframes at the framed view, so frame 0 sees what the viewport sees.
  await editor.clearKeyframes();
  await editor.button('Add keyframe').click();
  await editor.button('Add keyframe').click();
  await expect.poll(() => editor.keyframeCount()).toBe(2);
  await editor.button('Go to start').click();
  await editor.button('Render video').click();
  const dialog = editor.page.getByRole('dialog', { name: 'Render video' });
  await expect(dialog.getByRole('combobox', { name: 'Format' })).toBeEnabled();
  await dialog.getByRole('combobox', { name: 'Format' }).selectOption({ label: 'PNG sequence (.zip)' });
  await dialog.getByRole('combobox', { name: 'Resolution' }).selectOption({ label: '640×360 (360p)' });
  const [file] = await Promise.all([editor.page.waitForEvent('download', { timeout: 0 }), dialog.getByRole('button', { name: 'Render frame' }).click()]);
  const path = join(OUT, 'render-frame.png');
  await file.saveAs(path);
  const { width, height, rgb } = pngRgb(new Uint8Array(readFileSync(path)));
  expect([width, height]).toEqual([640, 360]);
  const found = shares(rgbImage(rgb, width, height));
  console.log(`render frame: ${JSON.stringify(found)}`);
  expect(found.orange, 'the splat ball in the rendered frame').toBeGreaterThan(0.005);
  expect(found.green, 'the added box in the rendered frame').toBeGreaterThan(0.005);
  expect(errors).toEqual([]);
});

test('npm run render takes the added files with --add and renders every part', async () => {
  test.slow(); // starts vite and Chromium for the command line
  await writeGreenBox(BOX);
  const sha = (path: string) => createHash('sha256').update(readFileSync(path)).digest('hex');
  const look = (time: number, eye: [number, number, number]) => ({ id: `k${time}`, time, poi: [1.5, 0, 0], eyeOffset: [eye[0] - 1.5, eye[1], eye[2]], up: [0, 1, 0], fov: 45, origin: 'user' });
  const doc = {
    format: 'optflowcam-document',
    version: 3,
    scene: { kind: 'file', name: 'ball.spz', sha256: sha(SPLAT), parts: [{ name: 'green-box.glb', sha256: sha(BOX) }] },
    settings: { method: 'optflowcam', parametrization: 'centripetal', rho: Math.SQRT2, fps: 30, aspect: 16 / 9, timing: { mode: 'keyframes' } },
    keyframes: [look(0, [1.5, 1.5, 8]), look(1, [2.5, 1.5, 8])],
  };
  const project = join(OUT, 'parts.json');
  writeFileSync(project, JSON.stringify(doc));
  const out = join(OUT, 'parts-cli.zip');
  const run = (args: string[]) => spawnSync(process.execPath, ['cli/run.mjs', 'render', project, ...args], { cwd: ROOT, encoding: 'utf8' });
  const missing = run(['--scene', SPLAT, '--out', out]);
  expect(missing.status).toBe(2);
  expect(missing.stderr).toContain('pass each with --add (got 0)');
  const done = run(['--scene', SPLAT, '--add', BOX, '--out', out, '--size', '320x180', '--frames', '0:0']);
  expect(done.status, done.stderr).toBe(0);
  const frames = Object.entries(unzipSync(new Uint8Array(readFileSync(out))));
  expect(frames).toHaveLength(1);
  const found = shares(decodePng(Buffer.from(frames[0]![1])));
  console.log(`cli frame: ${JSON.stringify(found)}`);
  expect(found.orange, 'the splat ball in the CLI frame').toBeGreaterThan(0.005);
  expect(found.green, 'the added box in the CLI frame').toBeGreaterThan(0.005);
});
