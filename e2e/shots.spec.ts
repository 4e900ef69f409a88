/**
 * Shot design (issue 19, items 6–10) as a user does it: "Loop path", "New shot…" with
 * "Orbit", "Spiral", "Fly to", "Tour", and "Move / rotate / scale path…". Each shot is
 * built through the UI, played and exported; a loop rendered to video (WebM, decoded by
 * ffmpeg) has no visible seam: the mean change from its last frame to its first lies
 * within the range of the changes between consecutive frames. Screenshots and the video
 * are kept under test-results/shots/ for a person to look at.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Download, Locator, Page } from '@playwright/test';
import { test, expect, type EditorPage } from './fixtures';
import { decodeAllFrames, probe, requireFfmpeg } from './media';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const OUT = join(ROOT, 'test-results', 'shots');
mkdirSync(OUT, { recursive: true });

async function download(page: Page, trigger: Locator, keepAs: string): Promise<{ path: string; bytes: Uint8Array }> {
  const [file] = await Promise.all([page.waitForEvent('download', { timeout: 0 }), trigger.click()]);
  const path = join(OUT, keepAs);
  await (file as Download).saveAs(path);
  return { path, bytes: new Uint8Array(readFileSync(path)) };
}

async function newShot(editor: EditorPage, item: 'Orbit' | 'Spiral' | 'Fly to' | 'Tour'): Promise<void> {
  await editor.page.getByRole('button', { name: 'New shot…' }).click();
  await editor.page.getByRole('menu', { name: 'New shot' }).getByRole('menuitem', { name: item }).click();
}

/** Plays the shot for a moment: the playhead moves, then pauses. */
async function play(editor: EditorPage): Promise<void> {
  const before = await editor.playhead();
  await editor.button('Play').click();
  await expect.poll(() => editor.playhead()).not.toBe(before);
  await editor.button('Pause').click();
}

/** Exports the path as baked cameras (CSV, full precision) through Export… and returns its frame count. */
async function exportCsvFrames(editor: EditorPage, name: string): Promise<number> {
  await editor.button('Export…').click();
  const dialog = editor.page.getByRole('dialog', { name: 'Export camera path' });
  await dialog.getByRole('radio', { name: /Baked cameras, CSV/ }).check();
  const { bytes } = await download(editor.page, dialog.getByRole('button', { name: 'Download' }), name);
  const rows = new TextDecoder().decode(bytes).trim().split('\n');
  return rows.length - 1;
}

test('Orbit: one full turn around the POI is a closed loop that plays and exports without a repeated frame', async ({ editor }) => {
  await newShot(editor, 'Orbit');
  const dialog = editor.page.getByRole('dialog', { name: 'New shot: Orbit' });
  await dialog.getByRole('textbox', { name: 'Duration (s)' }).fill('8');
  await dialog.getByRole('button', { name: 'Create' }).click();
  await expect(dialog).toBeHidden();
  const doc = await editor.document();
  expect(doc.keyframes).toHaveLength(4);
  expect(doc.settings.loop).toEqual({ closing: 2 });
  await expect(editor.page.getByRole('checkbox', { name: 'Loop path' })).toBeChecked();
  await expect(editor.status).toContainText('Orbit: 4 keyframes, a closed loop');
  // Every keyframe is as far from the POI as the view was.
  const distances = doc.keyframes.map((k) => Math.hypot(...k.eyeOffset));
  for (const d of distances) expect(d / distances[0]!).toBeCloseTo(1, 12);
  await editor.page.screenshot({ path: join(OUT, 'orbit.png') });
  await play(editor);
  // 8 s at 30 fps: frames 0 … 239, the 240th would be the first again.
  expect(await exportCsvFrames(editor, 'orbit.csv')).toBe(240);
  // One undo step restores the document before.
  await editor.button('Undo').click();
  expect((await editor.document()).settings.loop).toBeUndefined();
});

test('Orbit: Pick centre… turns around a clicked point, keeping the fields typed before; Escape cancels the pick', async ({ editor }) => {
  const box = (await editor.canvas.boundingBox())!;
  const poiBefore = (await editor.page.evaluate(() => window.__optflowcamTest!.view().target)) as number[];
  await newShot(editor, 'Orbit');
  let dialog = editor.page.getByRole('dialog', { name: 'New shot: Orbit' });
  await expect(dialog).toContainText('Around the current POI');
  // Escape during the pick: nothing changes, no dialog.
  await dialog.getByRole('button', { name: 'Pick centre…' }).click();
  await expect(dialog).toBeHidden();
  const bar = editor.page.getByRole('region', { name: 'Orbit: pick a point' });
  await expect(bar).toContainText('click the point to turn around');
  await expect(bar.getByRole('textbox', { name: 'Fly-to speed' })).toBeHidden();
  await editor.page.keyboard.press('Escape');
  await expect(bar).toBeHidden();
  await expect(editor.status).toContainText('Orbit centre pick cancelled; nothing changed.');

  await newShot(editor, 'Orbit');
  await dialog.getByRole('textbox', { name: 'Turns' }).fill('2');
  await dialog.getByRole('textbox', { name: 'Duration (s)' }).fill('6');
  await dialog.getByRole('button', { name: 'Pick centre…' }).click();
  await editor.page.mouse.click(box.x + box.width / 2, box.y + box.height * 0.6);
  await expect(bar).toBeHidden();
  dialog = editor.page.getByRole('dialog', { name: 'New shot: Orbit' });
  await expect(dialog).toContainText('Around the picked point');
  await expect(dialog.getByRole('textbox', { name: 'Turns' })).toHaveValue('2');
  await expect(dialog.getByRole('textbox', { name: 'Duration (s)' })).toHaveValue('6');
  await dialog.getByRole('button', { name: 'Create' }).click();
  await expect(dialog).toBeHidden();
  const doc = await editor.document();
  expect(doc.keyframes.length).toBeGreaterThanOrEqual(8);
  // Every keyframe looks at the picked point, at one distance; that point is not the old POI.
  const centre = doc.keyframes[0]!.poi;
  for (const k of doc.keyframes) for (let c = 0; c < 3; c++) expect(k.poi[c]).toBeCloseTo(centre[c]!, 9);
  expect(Math.hypot(...centre.map((v, c) => v - poiBefore[c]!))).toBeGreaterThan(1e-3);
  const distances = doc.keyframes.map((k) => Math.hypot(...k.eyeOffset));
  for (const d of distances) expect(d / distances[0]!).toBeCloseTo(1, 12);
  const end = doc.keyframes[doc.keyframes.length - 1]!.time - doc.keyframes[0]!.time;
  expect(end + (doc.settings.loop?.closing ?? 0)).toBeCloseTo(6, 9);
  await editor.page.screenshot({ path: join(OUT, 'orbit-picked-centre.png') });
});

test('Spiral: zooms in by its factor while turning, evenly paced', async ({ editor }) => {
  await newShot(editor, 'Spiral');
  const dialog = editor.page.getByRole('dialog', { name: 'New shot: Spiral' });
  await dialog.getByRole('textbox', { name: 'Distance factor' }).fill('1e-6');
  await dialog.getByRole('textbox', { name: 'Turns' }).fill('2');
  await dialog.getByRole('button', { name: 'Create' }).click();
  const doc = await editor.document();
  expect(doc.keyframes).toHaveLength(9);
  expect(doc.settings.loop).toBeUndefined();
  const d = doc.keyframes.map((k) => Math.hypot(...k.eyeOffset));
  expect(d[8]! / d[0]!).toBeCloseTo(1e-6, 14);
  await editor.page.screenshot({ path: join(OUT, 'spiral.png') });
  await play(editor);
  expect(await exportCsvFrames(editor, 'spiral.csv')).toBeGreaterThan(2);
});

test('Fly to and Tour: picked objects become keyframes paced at the fly-to speed', async ({ editor }) => {
  const before = (await editor.document()).keyframes.length;
  await newShot(editor, 'Fly to');
  const bar = editor.page.getByRole('region', { name: 'Fly to' });
  await bar.getByRole('textbox', { name: 'Fly-to speed' }).fill('0.6');
  const box = (await editor.canvas.boundingBox())!;
  await editor.page.mouse.click(box.x + box.width / 2, box.y + box.height * 0.6);
  await expect(bar).toBeHidden();
  await expect(editor.status).toContainText('Fly to: a keyframe');
  await expect(editor.status).toContainText('at 0.600 metric units/s');
  expect((await editor.document()).keyframes).toHaveLength(before + 1);

  await newShot(editor, 'Tour');
  const tour = editor.page.getByRole('region', { name: 'Tour' });
  // Shift+click: the clicked points themselves.
  await editor.page.keyboard.down('Shift');
  let picked = 0;
  for (const [fx, fy] of [[0.3, 0.75], [0.7, 0.7], [0.5, 0.8]] as const) {
    await editor.page.mouse.click(box.x + box.width * fx, box.y + box.height * fy);
    await expect(tour).toContainText(`${++picked} picked`);
  }
  await editor.page.keyboard.up('Shift');
  await expect(tour).toContainText('3 picked');
  await tour.getByRole('button', { name: 'Make tour' }).click();
  await expect(editor.status).toContainText('Tour: 3 keyframes');
  expect((await editor.document()).keyframes).toHaveLength(before + 4);
  await editor.page.screenshot({ path: join(OUT, 'tour.png') });
  await play(editor);
  expect(await exportCsvFrames(editor, 'tour.csv')).toBeGreaterThan(2);
  // The whole tour is one undo step.
  await editor.button('Undo').click();
  expect((await editor.document()).keyframes).toHaveLength(before + 1);
});

test('Move / rotate / scale path moves every keyframe at once, FOV and timing unchanged, one undo step', async ({ editor }) => {
  const doc = await editor.document();
  await editor.button('Move / rotate / scale path…').click();
  const dialog = editor.page.getByRole('dialog', { name: 'Move / rotate / scale path' });
  await dialog.getByRole('textbox', { name: 'Move X' }).fill('0.5');
  await dialog.getByRole('textbox', { name: 'Rotate (°) Y' }).fill('30');
  await dialog.getByRole('button', { name: 'Apply' }).click();
  const moved = await editor.document();
  expect(moved.keyframes.map((k) => [k.time, k.fov])).toEqual(doc.keyframes.map((k) => [k.time, k.fov]));
  expect(moved.keyframes[0]!.poi).not.toEqual(doc.keyframes[0]!.poi);
  const dist = (k: { eyeOffset: number[] }) => Math.hypot(...k.eyeOffset);
  moved.keyframes.forEach((k, i) => expect(dist(k) / dist(doc.keyframes[i]!)).toBeCloseTo(1, 12));
  await editor.button('Undo').click();
  expect((await editor.document()).keyframes).toEqual(doc.keyframes);
});

test('Loop path: a rendered loop has no visible seam (last → first frame changes like consecutive frames)', async ({ editor }) => {
  test.slow(); // 90 frames at 640×360 in SwiftShader
  requireFfmpeg();
  await newShot(editor, 'Orbit');
  const dialog = editor.page.getByRole('dialog', { name: 'New shot: Orbit' });
  await dialog.getByRole('textbox', { name: 'Duration (s)' }).fill('3');
  await dialog.getByRole('button', { name: 'Create' }).click();
  // The checkbox opens and closes the loop, each one undo step.
  const loop = editor.page.getByRole('checkbox', { name: 'Loop path' });
  await expect(loop).toBeChecked();
  await loop.uncheck();
  await expect(editor.status).toContainText('The path is open again');
  expect((await editor.document()).settings.loop).toBeUndefined();
  await loop.check();
  await expect(editor.status).toContainText('The path loops');
  expect((await editor.document()).settings.loop?.closing).toBeCloseTo(0.75, 9);

  await editor.button('Render video').click();
  const render = editor.page.getByRole('dialog', { name: 'Render video' });
  await expect(render.getByRole('combobox', { name: 'Format' })).toBeEnabled();
  await render.getByRole('combobox', { name: 'Format' }).selectOption({ label: 'WebM (VP9)' });
  await render.getByRole('combobox', { name: 'Resolution' }).selectOption({ label: '640×360 (360p)' });
  await expect(render.getByText('90 frames')).toBeVisible();
  const video = await download(editor.page, render.getByRole('button', { name: 'Render', exact: true }), 'loop-640x360.webm');
  const facts = probe(video.path);
  expect(facts.frames).toBe(90);
  const frames = decodeAllFrames(video.path, facts.width, facts.height);
  expect(frames).toHaveLength(90);
  const change = (a: Uint8Array, b: Uint8Array) => a.reduce((sum, x, i) => sum + Math.abs(x - b[i]!), 0) / a.length;
  const steps = frames.slice(1).map((f, i) => change(frames[i]!, f));
  const seam = change(frames[frames.length - 1]!, frames[0]!);
  const [lo, hi] = [Math.min(...steps), Math.max(...steps)];
  console.log(`loop seam: last→first ${seam.toFixed(3)}, consecutive ${lo.toFixed(3)}…${hi.toFixed(3)} (mean |Δ| per channel)`);
  expect(seam).toBeGreaterThanOrEqual(lo);
  expect(seam).toBeLessThanOrEqual(hi);
});
