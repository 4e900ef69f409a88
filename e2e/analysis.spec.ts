/**
 * Speed analysis as a user meets it: the speed plot under the timeline (draws,
 * follows the playhead), Compare (four curves, ghost paths, OptFlowCam's speed
 * ratio the smallest on the Deep zoom sample), Constant speed (a toggle, undoable,
 * the display samples evenly spaced in perceived speed), Speed heatmap (the eye
 * path leaves plain blue), and the layout at 1280×720 and 1920×1080.
 * Screenshots go to test-results/analysis/.
 */
import type { Locator } from '@playwright/test';
import { test, expect, type EditorPage } from './fixtures';

type Rgb = [number, number, number];
const EYE_BLUE: Rgb = [0x2f, 0x7d, 0xff];
/** The current path's curve in the plot (methodStyles.ts CURRENT_PATH_CSS). */
const PLOT_BLUE: Rgb = [0x4a, 0x8d, 0xff];
/** Ghost hues (methodStyles.ts GHOST_COLORS). */
const GHOSTS: Record<string, Rgb> = { linear: [0xff, 0x9f, 0x0a], transformation: [0x64, 0xd2, 0xff], 'euclidean-catmull-rom': [0xbf, 0x5a, 0xf2] };
const SHOTS = 'test-results/analysis';

/** Pixels of an element's screenshot within `tolerance` (sum of |ΔRGB|) of `rgb`, decoded in the page. */
async function countPixels(editor: EditorPage, target: Locator, rgb: Rgb, tolerance = 60): Promise<number> {
  const png = await target.screenshot();
  return editor.page.evaluate(
    async ({ data, rgb, tolerance }) => {
      const bitmap = await createImageBitmap(await (await fetch(`data:image/png;base64,${data}`)).blob());
      const ctx = new OffscreenCanvas(bitmap.width, bitmap.height).getContext('2d')!;
      ctx.drawImage(bitmap, 0, 0);
      const px = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
      let n = 0;
      for (let i = 0; i < px.length; i += 4) if (Math.abs(px[i]! - rgb[0]) + Math.abs(px[i + 1]! - rgb[1]) + Math.abs(px[i + 2]! - rgb[2]) < tolerance) n++;
      return n;
    },
    { data: png.toString('base64'), rgb, tolerance },
  );
}

async function openSample(editor: EditorPage, id: string): Promise<void> {
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption(id);
  await editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' }).click();
  await expect(editor.page.getByRole('dialog')).toHaveCount(0);
}

const plotState = (editor: EditorPage) => editor.page.evaluate(() => window.__optflowcamTest!.plotState());
const summary = (editor: EditorPage) => editor.page.evaluate(() => window.__optflowcamTest!.speedSummary());

async function scrubTo(editor: EditorPage, fraction: number): Promise<number> {
  const box = (await editor.page.getByTestId('timeline-track').boundingBox())!;
  await editor.page.mouse.click(box.x + box.width * fraction, box.y + box.height / 2);
  await editor.nextFrame();
  return Number(await editor.timeSlider.getAttribute('aria-valuenow'));
}

test('the speed plot draws the current path and follows the playhead', async ({ editor }) => {
  const plot = editor.page.getByRole('img', { name: 'Image-flow speed plot' });
  await expect(plot).toBeVisible();
  await expect.poll(async () => (await plotState(editor)).seriesCount).toBe(1);
  await expect.poll(() => countPixels(editor, plot, PLOT_BLUE, 40)).toBeGreaterThan(100);

  const early = await scrubTo(editor, 0.25);
  await expect.poll(async () => (await plotState(editor)).playhead).toBeCloseTo(early, 3);
  const late = await scrubTo(editor, 0.7);
  expect(late).toBeGreaterThan(early + 1);
  await expect.poll(async () => (await plotState(editor)).playhead).toBeCloseTo(late, 3);
  await editor.timeSlider.press('ArrowRight');
  // The slider's value updates after the key event; read it once it has moved on from `late`.
  await expect.poll(async () => Number(await editor.timeSlider.getAttribute('aria-valuenow'))).toBeGreaterThan(late + 1e-6);
  const stepped = Number(await editor.timeSlider.getAttribute('aria-valuenow'));
  await expect.poll(async () => (await plotState(editor)).playhead).toBeCloseTo(stepped, 4);

  // Keyframe markers where the keys are reached; hover shows the value.
  const doc = await editor.document();
  expect((await plotState(editor)).keyTimes).toEqual(doc.keyframes.map((k) => k.time));
  const box = (await plot.boundingBox())!;
  await editor.page.mouse.move(box.x + box.width * 0.5, box.y + box.height * 0.5);
  await expect(editor.page.getByTestId('speed-plot-readout')).toContainText(/t = [\d.]+ s · OptFlowCam [\d.e-]+/);
  await expect(editor.page.getByRole('list', { name: 'Speed summary' }).getByRole('listitem', { name: /^OptFlowCam \(current path\): length [\d.e+]+ · speed max\/min [\d.]+$/ })).toBeVisible();
});

test('Compare on the Deep zoom sample: four curves, ghost paths, OptFlowCam varies least', async ({ editor }) => {
  await openSample(editor, 'deep-zoom');
  // The speed panel has drawn the sample's path (and re-rendered its controls) before Compare is pressed.
  await expect.poll(async () => (await plotState(editor)).seriesCount).toBe(1);
  const compare = editor.button('Compare');
  await expect(compare).toHaveAttribute('aria-pressed', 'false');
  await compare.click();
  await expect(compare).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => (await plotState(editor)).seriesCount).toBe(4);
  expect(await editor.page.evaluate(() => window.__optflowcamTest!.ghostMethods())).toEqual(['linear', 'transformation', 'euclidean-catmull-rom']);
  const rows = await summary(editor);
  expect(rows.map((r) => r.method)).toEqual(['optflowcam', 'linear', 'transformation', 'euclidean-catmull-rom']);
  const ours = rows.find((r) => r.method === 'optflowcam')!;
  for (const other of rows.filter((r) => r.method !== 'optflowcam')) expect(ours.ratio * 3, other.method).toBeLessThan(other.ratio);
  await expect(editor.page.getByRole('list', { name: 'Speed summary' }).getByRole('listitem')).toHaveCount(4);

  // Ghost paths are visible in the main view (the whole path framed). Here the three
  // baselines share one eye path (linear eye interpolation), drawn in their hues on top of each other.
  await editor.button('Frame path').click();
  await editor.nextFrame();
  await editor.page.screenshot({ path: `${SHOTS}/compare-deep-zoom.png` });
  const ghostPixels = async () => (await Promise.all(Object.values(GHOSTS).map((rgb) => countPixels(editor, editor.canvas, rgb, 45)))).reduce((a, b) => a + b);
  await expect.poll(ghostPixels).toBeGreaterThan(60);

  // A view preference: saved across reloads, not in the document's history.
  const settingsBefore = await editor.page.evaluate(() => window.__optflowcamTest!.document().settings);
  await editor.open();
  await expect(editor.button('Compare')).toHaveAttribute('aria-pressed', 'true');
  expect(await editor.page.evaluate(() => window.__optflowcamTest!.document().settings)).toEqual(settingsBefore);
  await editor.button('Compare').click();
  await expect.poll(async () => (await plotState(editor)).seriesCount).toBe(1);
  expect(await editor.page.evaluate(() => window.__optflowcamTest!.ghostMethods())).toEqual([]);
});

test('Compare on the Tabletop sample draws each ghost path in its own hue', async ({ editor }) => {
  await editor.button('Compare').click();
  await expect.poll(() => editor.page.evaluate(() => window.__optflowcamTest!.ghostMethods().length)).toBe(3);
  await editor.button('Frame path').click();
  await editor.nextFrame();
  await editor.page.screenshot({ path: `${SHOTS}/compare-tabletop.png` });
  for (const [method, rgb] of Object.entries(GHOSTS)) {
    await expect.poll(() => countPixels(editor, editor.canvas, rgb, 45), { message: method }).toBeGreaterThan(15);
  }
});

test('Constant speed is an undoable toggle that evens out the perceived speed', async ({ editor }) => {
  const spread = async () => {
    const speeds = await editor.page.evaluate(() => window.__optflowcamTest!.displaySpeeds());
    return Math.max(...speeds) / Math.min(...speeds);
  };
  const before = await spread();
  expect(before).toBeGreaterThan(1.5);
  const constant = editor.button('Constant speed');
  await expect(constant).toHaveAttribute('aria-pressed', 'false');
  await constant.click();
  await expect(constant).toHaveAttribute('aria-pressed', 'true');
  expect((await editor.document()).settings.timing).toEqual({ mode: 'constant-speed', ease: 'none' });
  await expect.poll(spread).toBeLessThanOrEqual(1.05);
  await expect(editor.status).toContainText('constant perceived speed');

  // Keyframe markers move to where the keys are reached and do not drag.
  const marker = editor.page.getByTestId('timeline-marker-B');
  await expect(marker).toHaveAttribute('title', /Dragging is off while Constant speed is on/);
  const doc = await editor.document();
  const keyTimes = (await plotState(editor)).keyTimes;
  expect(keyTimes[0]).toBe(doc.keyframes[0]!.time);
  expect(keyTimes.slice(1, -1)).not.toEqual(doc.keyframes.slice(1, -1).map((k) => k.time));
  await marker.click();
  await expect.poll(() => editor.playhead()).toBeCloseTo(keyTimes[1]!, 6);

  await editor.page.keyboard.press('Control+z');
  await expect(constant).toHaveAttribute('aria-pressed', 'false');
  expect((await editor.document()).settings.timing.mode).toBe('keyframes');
  await expect.poll(spread).toBeGreaterThan(1.5);
  await editor.button('Redo').click();
  await expect(constant).toHaveAttribute('aria-pressed', 'true');

  const ease = editor.button('Ease in/out');
  await ease.click();
  await expect(ease).toHaveAttribute('aria-pressed', 'true');
  expect((await editor.document()).settings.timing).toEqual({ mode: 'constant-speed', ease: 'in-out' });
  await editor.page.keyboard.press('Control+z');
  await expect(ease).toHaveAttribute('aria-pressed', 'false');
});

test('with Constant speed on, selecting and stepping keyframes puts the playhead where each is reached', async ({ editor }) => {
  await editor.button('Constant speed').click();
  await expect(editor.button('Constant speed')).toHaveAttribute('aria-pressed', 'true');
  await expect.poll(async () => (await plotState(editor)).keyTimes.length).toBeGreaterThan(2);
  const doc = await editor.document();
  // The button shows its state at once; the plot's markers move to the playback times when the panels refresh.
  await expect.poll(async () => (await plotState(editor)).keyTimes[2]).not.toBeCloseTo(doc.keyframes[2]!.time, 3);
  const keyTimes = (await plotState(editor)).keyTimes;
  await editor.options().nth(2).click();
  await expect.poll(() => editor.playhead()).toBeCloseTo(keyTimes[2]!, 6);
  await editor.page.keyboard.press('ArrowRight');
  await expect.poll(() => editor.playhead()).toBeCloseTo(keyTimes[3]!, 6);
  await editor.page.keyboard.press('ArrowLeft');
  await expect.poll(() => editor.playhead()).toBeCloseTo(keyTimes[2]!, 6);
});

test('Speed heatmap colours the eye path by perceived speed, with a legend', async ({ editor }) => {
  await editor.button('Frame path').click();
  await editor.nextFrame();
  const blueBefore = await countPixels(editor, editor.canvas, EYE_BLUE, 40);
  expect(blueBefore).toBeGreaterThan(100);
  const heatmap = editor.button('Speed heatmap');
  await expect(heatmap).toHaveAttribute('aria-pressed', 'false');
  await heatmap.click();
  await expect(heatmap).toHaveAttribute('aria-pressed', 'true');
  const legend = editor.page.getByTestId('speed-heatmap-legend');
  await expect(legend).toBeVisible();
  await expect(legend).toHaveAccessibleName(/Speed heatmap scale: [\d.e-]+ \(violet, slow\) to [\d.e-]+ \(yellow, fast\)/);
  await expect.poll(() => countPixels(editor, editor.canvas, EYE_BLUE, 40)).toBeLessThan(blueBefore * 0.25);
  await editor.page.screenshot({ path: `${SHOTS}/heatmap-tabletop.png` });
  await heatmap.click();
  await expect(legend).toBeHidden();
  await expect.poll(() => countPixels(editor, editor.canvas, EYE_BLUE, 40)).toBeGreaterThan(blueBefore * 0.8);
});

for (const size of [{ width: 1280, height: 720 }, { width: 1920, height: 1080 }]) {
  test(`layout at ${size.width}×${size.height}: timeline, speed panel and status line fit without overlap`, async ({ editor }) => {
    await editor.page.setViewportSize(size);
    await openSample(editor, 'solar');
    await editor.button('Compare').click();
    await editor.button('Speed heatmap').click();
    await expect.poll(async () => (await plotState(editor)).seriesCount).toBe(4);
    await editor.nextFrame();
    const boxOf = async (l: Locator) => (await l.boundingBox())!;
    const timeline = await boxOf(editor.page.getByRole('region', { name: 'Timeline' }));
    const panel = await boxOf(editor.page.getByRole('region', { name: 'Speed analysis' }));
    const plot = await boxOf(editor.page.getByRole('img', { name: 'Image-flow speed plot' }));
    const status = await boxOf(editor.status);
    const canvas = await boxOf(editor.canvas);
    const track = await boxOf(editor.page.getByTestId('timeline-track'));
    expect(canvas.y + canvas.height).toBeLessThanOrEqual(timeline.y + 1);
    expect(timeline.y + timeline.height).toBeLessThanOrEqual(panel.y + 1);
    expect(panel.y + panel.height).toBeLessThanOrEqual(status.y + 1);
    expect(status.y + status.height).toBeLessThanOrEqual(size.height + 0.5);
    expect(canvas.height).toBeGreaterThan(size.height * 0.5);
    // The plot's time axis is under the track: plot area = track ± the plot margins (52 px left, 10 px right).
    expect(plot.x + 52).toBeCloseTo(track.x, 0);
    expect(plot.x + plot.width - 10).toBeCloseTo(track.x + track.width, 0);
    // Every summary line is fully visible inside the panel.
    for (const row of await editor.page.getByRole('list', { name: 'Speed summary' }).getByRole('listitem').all()) {
      const r = await boxOf(row);
      expect(r.y + r.height).toBeLessThanOrEqual(panel.y + panel.height);
      expect(await row.evaluate((e) => [...e.children].every((c) => c.scrollWidth <= c.clientWidth + 1))).toBe(true);
    }
    await editor.page.screenshot({ path: `${SHOTS}/layout-${size.width}x${size.height}.png` });
  });
}

for (const width of [1280, 1600, 1920]) {
  test(`the timeline ruler and the speed plot show the same time steps, the last label inside the track (${width} px)`, async ({ editor }) => {
    await editor.page.setViewportSize({ width, height: 900 });
    await openSample(editor, 'solar');
    const plot = editor.page.getByTestId('speed-plot');
    const track = editor.page.getByTestId('timeline-track');
    const rulerValues = async () => (await track.locator('.tick').allTextContents()).map((t) => Number(t.replace(/\s*s$/, '')));
    // Both redraw on the next frame after the resize; wait for the plot's axis to match its width.
    const compare = async () => {
      const plotTicks = ((await plot.getAttribute('data-time-ticks')) ?? '').split(' ').map(Number);
      const ruler = await rulerValues();
      return plotTicks.join() === ruler.join() ? 'same' : `plot axis ${plotTicks.join(', ')} vs ruler ${ruler.join(', ')}`;
    };
    await expect.poll(compare).toBe('same');
    expect((await rulerValues()).length, 'ruler labels').toBeGreaterThanOrEqual(2);
    const trackRight = await track.evaluate((t) => t.getBoundingClientRect().right);
    const labels = await track.locator('.tick').evaluateAll((ticks) => ticks.map((t) => ({ text: t.textContent, right: t.getBoundingClientRect().right })));
    for (const label of labels) expect(label.right, `right edge of ruler label "${label.text}" vs the track's end`).toBeLessThanOrEqual(trackRight + 0.5);
  });
}
