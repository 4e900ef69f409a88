/**
 * Render video as a user does it (issue 9): the toolbar's Render video dialog renders the
 * Fig. 4 sample at 640×360; the MP4 download is read back by mediabunny's demuxer and
 * decoded by ffmpeg; the PNG sequence of the same frames matches it; two PNG renders are
 * byte-identical; Cancel leaves no download and a working editor; Render frame shows the
 * Deep zoom target at the first, middle and last frames.
 *
 * Small sizes and the shortest paths keep this modest: SwiftShader renders a few
 * 640×360 frames per second here. Files and decoded frames are kept under
 * test-results/render/ for a person to look at.
 */
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { unzipSync } from 'fflate';
import type { Download, Locator, Page } from '@playwright/test';
import { test, expect, type EditorPage } from './fixtures';
import { decodeFrame, demux, pngRgb, probe, psnr, requireFfmpeg, rgbImage } from './media';
import { l1, SPACE, stats } from './pixels';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const OUT = join(ROOT, 'test-results', 'render');
mkdirSync(OUT, { recursive: true });

/** Picks a sample in the Scene select, accepting the "Load sample path" question. */
async function openSample(editor: EditorPage, id: string): Promise<void> {
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption(id);
  const confirm = editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' });
  const loaded = async () => {
    const scene = (await editor.document()).scene;
    return scene.kind === 'sample' && scene.id === id;
  };
  await expect.poll(async () => (await confirm.isVisible()) || (await loaded())).toBe(true);
  if (await confirm.isVisible()) await confirm.click();
  await expect.poll(loaded).toBe(true);
}

/** Opens Render video and waits until it knows what the browser can encode. */
async function openRenderDialog(editor: EditorPage): Promise<Locator> {
  await editor.button('Render video').click();
  const dialog = editor.page.getByRole('dialog', { name: 'Render video' });
  await expect(dialog.getByRole('combobox', { name: 'Format' })).toBeEnabled();
  return dialog;
}

interface Choice {
  format: string;
  resolution: string;
  frames?: [number, number];
}

async function choose(dialog: Locator, { format, resolution, frames }: Choice): Promise<void> {
  await dialog.getByRole('combobox', { name: 'Format' }).selectOption({ label: format });
  await dialog.getByRole('combobox', { name: 'Resolution' }).selectOption({ label: resolution });
  if (frames) {
    await dialog.getByRole('combobox', { name: 'Frames' }).selectOption('range');
    await dialog.getByRole('spinbutton', { name: 'From frame' }).fill(String(frames[0]));
    await dialog.getByRole('spinbutton', { name: 'To frame' }).fill(String(frames[1]));
  }
}

/** Clicks `trigger` and saves the download it starts under test-results/render/. */
async function download(page: Page, trigger: Locator, keepAs: string): Promise<{ name: string; path: string; bytes: Uint8Array }> {
  const [file] = await Promise.all([page.waitForEvent('download', { timeout: 0 }), trigger.click()]);
  const path = join(OUT, keepAs);
  await (file as Download).saveAs(path);
  return { name: (file as Download).suggestedFilename(), path, bytes: new Uint8Array(readFileSync(path)) };
}

const FIG4_FRAMES = 101; // floor(3.333… s · 30 fps) + 1, as the exporters write them

test('Render video: Fig. 4 at 640×360 as MP4 (H.264) plays back with every frame, and its PNG sequence matches it', async ({ editor }) => {
  test.slow(); // two renders of 101 frames in SwiftShader
  requireFfmpeg();
  await openSample(editor, 'fig4-gap');
  const doc = await editor.document();
  const viewBefore = await editor.view();
  const canvasBefore = await editor.canvas.boundingBox();

  const dialog = await openRenderDialog(editor);
  const formats = await dialog.getByRole('combobox', { name: 'Format' }).locator('option').allTextContents();
  expect(formats[0]).toBe('MP4 (H.264)');
  expect(formats).toContain('PNG sequence (.zip)');
  await expect(dialog.getByRole('combobox', { name: 'Resolution' })).toHaveValue('h720');
  const resolutions = await dialog.getByRole('combobox', { name: 'Resolution' }).locator('option').allTextContents();
  expect(resolutions.slice(0, 3)).toEqual(['640×360 (360p)', '1280×720 (720p)', '1920×1080 (1080p)']);
  await expect(dialog.getByText('30 fps (the document')).toBeVisible();
  await expect(dialog.getByRole('checkbox', { name: 'Show paths and keyframes' })).not.toBeChecked();
  await choose(dialog, { format: 'MP4 (H.264)', resolution: '640×360 (360p)' });
  await expect(dialog.getByText(`${FIG4_FRAMES} frames, 3.37 s, 640×360`)).toBeVisible();

  const render = dialog.getByRole('button', { name: 'Render', exact: true });
  const progress = editor.page.getByRole('progressbar', { name: 'Render progress' });
  const [video] = await Promise.all([
    download(editor.page, render, 'fig4-gap-640x360.mp4'),
    (async () => {
      await expect(progress).toHaveAttribute('aria-valuemax', String(FIG4_FRAMES));
      await expect.poll(async () => Number(await progress.getAttribute('aria-valuenow'))).toBeGreaterThan(0);
      await expect(progress).toContainText(/\d+ \/ 101 frames · [\d.]+ fps · /);
      await editor.page.screenshot({ path: join(OUT, 'dialog-progress.png') });
    })(),
  ]);
  expect(video.name).toBe('fig4-gap-640x360.mp4');
  await expect(editor.status).toContainText('Rendered fig4-gap-640x360.mp4: 101 frames');

  // The container, as mediabunny's demuxer reads it.
  const facts = await demux(video.bytes);
  expect(facts.format).toBe('MP4');
  expect(facts.codec).toBe('avc');
  expect(facts.mimeType).toMatch(/^video\/mp4; codecs="avc1\./);
  expect([facts.width, facts.height]).toEqual([640, 360]);
  expect(facts.packets).toBe(FIG4_FRAMES);
  expect(facts.keyPackets).toBe(2); // frames 0 and 60: one every 2 s
  expect(facts.duration).toBeCloseTo(FIG4_FRAMES / 30, 6);
  // A real decoder decodes every frame.
  const probed = probe(video.path);
  expect(probed).toMatchObject({ codec: 'h264', width: 640, height: 360, frames: FIG4_FRAMES });
  expect(probed.duration).toBeCloseTo(FIG4_FRAMES / 30, 3);

  const middle = Math.floor(FIG4_FRAMES / 2);
  const first = decodeFrame(video.path, 0, 640, 360);
  const centre = decodeFrame(video.path, middle, 640, 360);
  writeFileSync(join(OUT, 'fig4-video-frame0050.rgb'), centre);
  const s = stats(rgbImage(centre, 640, 360));
  expect(s.distinctColours, 'the middle frame is blank').toBeGreaterThan(60);
  expect(s.nonDominantShare, 'the middle frame is mostly one colour').toBeGreaterThan(0.2);
  expect(psnr(first, centre), 'the middle frame looks like the first').toBeLessThan(20);

  // The editor's document (but for the render settings it saves), view and canvas did not change.
  expect(await editor.document()).toEqual({ ...doc, render: expect.objectContaining({ size: { width: 640, height: 360 } }) });
  expect(await editor.view()).toEqual(viewBefore);
  expect(await editor.canvas.boundingBox()).toEqual(canvasBefore);

  // The PNG sequence of the same frames: one PNG per frame, the middle one as in the video.
  const pngDialog = await openRenderDialog(editor);
  await choose(pngDialog, { format: 'PNG sequence (.zip)', resolution: '640×360 (360p)' });
  const zip = await download(editor.page, pngDialog.getByRole('button', { name: 'Render', exact: true }), 'fig4-gap-640x360-png.zip');
  expect(zip.name).toBe('fig4-gap-640x360-png.zip');
  const entries = unzipSync(zip.bytes);
  const names = Object.keys(entries).sort();
  expect(names).toHaveLength(FIG4_FRAMES);
  expect(names[0]).toBe('frame_0000.png');
  expect(names.at(-1)).toBe('frame_0100.png');
  const png = pngRgb(entries['frame_0050.png']!);
  expect([png.width, png.height]).toEqual([640, 360]);
  writeFileSync(join(OUT, 'fig4-png-frame0050.png'), entries['frame_0050.png']!);
  const db = psnr(png.rgb, centre);
  console.log(`fig4 frame ${middle}: PSNR(PNG, decoded H.264) = ${db.toFixed(1)} dB`);
  expect(db).toBeGreaterThanOrEqual(30);
  expect(psnr(pngRgb(entries['frame_0000.png']!).rgb, first)).toBeGreaterThanOrEqual(30);
});

test('Render video takes the focus when it opens: Escape closes it at once, and later from its first field', async ({ editor }) => {
  const renderButton = editor.button('Render video');
  await renderButton.click();
  const dialog = editor.page.getByRole('dialog', { name: 'Render video' });
  await expect(dialog).toBeVisible();
  await editor.page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await expect(renderButton).toBeFocused();

  await renderButton.click();
  await expect(dialog.getByRole('combobox', { name: 'Format' })).toBeEnabled();
  await expect(dialog.getByRole('combobox', { name: 'Resolution' })).toBeFocused();
  await editor.page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
});

test('Cancel stops a render at once: no download, the editor keeps working, and two renders after it are byte-identical', async ({ editor }) => {
  await openSample(editor, 'fig4-gap');
  const downloads: string[] = [];
  editor.page.on('download', (d) => downloads.push(d.suggestedFilename()));
  const keys = await editor.keyframeCount();

  const dialog = await openRenderDialog(editor);
  await choose(dialog, { format: 'MP4 (H.264)', resolution: '640×360 (360p)' });
  const before = (await dialog.boundingBox())!;
  await dialog.getByRole('button', { name: 'Render', exact: true }).click();
  const progress = editor.page.getByRole('progressbar', { name: 'Render progress' });
  await expect.poll(async () => Number(await progress.getAttribute('aria-valuenow')), { timeout: 60_000 }).toBeGreaterThanOrEqual(5);
  // The progress bar has its place from the start: the dialog does not jump when it appears.
  const during = (await dialog.boundingBox())!;
  expect([during.y, during.height], 'dialog top and height while rendering vs before').toEqual([before.y, before.height]);
  // While it renders, the fields are locked and a click beside the dialog does not end it.
  await expect(dialog.getByRole('combobox', { name: 'Format' })).toBeDisabled();
  await editor.page.mouse.click(5, 400);
  await expect(dialog).toBeVisible();
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog.getByRole('status')).toHaveText('Render cancelled; nothing was saved.');
  await expect(progress).toBeHidden();
  await expect(editor.page.getByRole('contentinfo').getByRole('status')).toHaveText('Render cancelled; nothing was saved.');
  await expect(dialog.getByRole('combobox', { name: 'Format' })).toBeEnabled();
  await expect(dialog.getByRole('button', { name: 'Render', exact: true })).toBeEnabled();

  // Cancel again closes the dialog; the editor works as before.
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
  await editor.button('Add keyframe').click();
  await expect(editor.options()).toHaveCount(keys + 1);
  await editor.button('Undo').click();
  await expect(editor.options()).toHaveCount(keys);
  expect(downloads).toEqual([]);

  // Renders after it work, and the same frames give the same bytes.
  const files: Uint8Array[] = [];
  for (const run of [1, 2]) {
    const again = await openRenderDialog(editor);
    await choose(again, { format: 'PNG sequence (.zip)', resolution: '640×360 (360p)', frames: [48, 52] });
    await expect(again.getByText('5 frames, 0.17 s, 640×360')).toBeVisible();
    files.push((await download(editor.page, again.getByRole('button', { name: 'Render', exact: true }), `fig4-frames-48-52-run${run}.zip`)).bytes);
  }
  expect(downloads).toEqual(['fig4-gap-640x360-png.zip', 'fig4-gap-640x360-png.zip']);
  expect(Object.keys(unzipSync(files[0]!)).sort()).toEqual(['frame_0048.png', 'frame_0049.png', 'frame_0050.png', 'frame_0051.png', 'frame_0052.png']);
  expect(Buffer.from(files[1]!).equals(Buffer.from(files[0]!)), 'two renders of the same frames differ').toBe(true);
});

test('Render frame: the Deep zoom target is in the first, middle and last frames', async ({ editor }) => {
  test.slow(); // the deep-zoom scene is heavy for SwiftShader
  await openSample(editor, 'deep-zoom');
  const doc = await editor.document();
  const fps = doc.settings.fps;
  const last = Math.floor((doc.keyframes.at(-1)!.time - doc.keyframes[0]!.time) * fps + 1e-9);
  // Every playhead move redraws the 3-million-triangle viewport in SwiftShader: one move per frame.
  const track = editor.page.getByTestId('timeline-track');
  const steps: [string, () => Promise<void>][] = [
    ['first', () => editor.button('Go to start').click()],
    ['middle', async () => track.click({ position: { x: (await track.boundingBox())!.width / 2, y: 8 } })],
    ['last', () => editor.button('Go to end').click()],
  ];
  const frames: number[] = [];
  for (const [label, go] of steps) {
    await go();
    await editor.nextFrame();
    const frame = Math.round((await editor.playhead()) * fps);
    frames.push(frame);
    const dialog = await openRenderDialog(editor);
    await choose(dialog, { format: 'PNG sequence (.zip)', resolution: '640×360 (360p)' });
    const still = await download(editor.page, dialog.getByRole('button', { name: 'Render frame' }), `deep-zoom-${label}.png`);
    expect(still.name).toBe(`deep-zoom-640x360-frame${String(frame).padStart(4, '0')}.png`);
    const { width, height, rgb } = pngRgb(still.bytes);
    expect([width, height]).toEqual([640, 360]);
    const s = stats(rgbImage(rgb, width, height));
    console.log(`deep-zoom ${label} (frame ${frame}): ${JSON.stringify(s)}`);
    // The bubble of the current level fills the centre; at the deep end the parent's surface is the backdrop.
    expect(l1(s.centre, SPACE), `${label}: centre ${s.centre} is empty space`).toBeGreaterThan(200);
    expect(s.nonDominantShare, `${label}: mostly one colour`).toBeGreaterThan(0.2);
    expect(s.distinctColours, `${label}: too few colours`).toBeGreaterThan(100);
    await dialog.getByRole('button', { name: 'Cancel' }).click();
    await expect(dialog).toBeHidden();
  }
  expect(frames[0]).toBe(0);
  expect(frames[1]! > 0.25 * last && frames[1]! < 0.75 * last, `frame ${frames[1]} is not in the middle of 0–${last}`).toBe(true);
  expect(frames[2]).toBe(last);
});
