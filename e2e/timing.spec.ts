/**
 * Shot timing as a user builds it (issue 19, items 1–5): "Seconds per transition" and the
 * segment duration, a keyframe's "Hold (s)" and its bar on the timeline (dragging its end),
 * "Ease in" / "Ease out" with their strengths, Playback → "Max perceived speed", and a
 * "Loop path" whose first keyframe holds and whose seam is reached eased in. Each
 * test builds its shot through the UI, checks one undo step, plays it and exports it as a
 * baked CSV, which must hold exactly what the editor plays. Screenshots go to the test's
 * output folder.
 */
import { test, expect, type EditorPage } from './fixtures';
import { download } from './io';
import { parseBakedCsv, type BakedFrame } from '../web/headless/export/baked';
import type { CameraDocument } from '../web/headless/model/document';

const STRIDE = 13;

/** Exports the baked CSV through the Export dialog and reads it back. */
async function exportCsv(editor: EditorPage): Promise<BakedFrame[]> {
  const dialog = editor.page.getByRole('dialog', { name: 'Export camera path' });
  await editor.button('Export…').click();
  await expect(dialog).toBeVisible();
  await dialog.getByRole('radio', { name: /Baked cameras, CSV/ }).check();
  const file = await download(editor.page, dialog.getByRole('button', { name: 'Download' }));
  await expect(dialog).toBeHidden();
  const rows = parseBakedCsv(file.bytes.toString('utf8'));
  if (!rows.ok) throw new Error(rows.message);
  return rows.frames;
}

/** Playback end: the Time slider's maximum. */
async function playbackEnd(editor: EditorPage): Promise<number> {
  return Number(await editor.timeSlider.getAttribute('aria-valuemax'));
}

/** Plays from the start until the playhead passes `until` (s), then pauses. */
async function play(editor: EditorPage, until: number): Promise<void> {
  await editor.button('Go to start').click();
  await editor.button('Play').click();
  await expect.poll(() => editor.playhead(), { timeout: 30_000 }).toBeGreaterThan(until);
  await editor.button('Pause').click();
}

const field = (editor: EditorPage, name: string) => editor.page.getByRole('textbox', { name, exact: true });

async function commit(editor: EditorPage, name: string, value: string): Promise<void> {
  const input = field(editor, name);
  await input.fill(value);
  await input.press('Enter');
}

/** Frames of a playback of `seconds` at `fps`: floor(seconds·fps) + 1. */
const framesOf = (seconds: number, fps: number) => Math.floor(seconds * fps + 1e-9) + 1;
const eye = (f: BakedFrame) => f.eye.join();

test('Seconds per transition spaces every segment evenly; Segment duration moves the later keyframes', async ({ editor }, testInfo) => {
  await commit(editor, 'Seconds per transition', '1.5');
  await expect.poll(async () => (await editor.document()).keyframes.map((k) => k.time)).toEqual([0, 1.5, 3, 4.5, 6]);
  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes.map((k) => k.time)).toEqual([0, 4, 8, 11, 15]);
  await editor.button('Redo').click();

  await editor.options().nth(1).click();
  await commit(editor, 'Segment duration (s)', '3');
  await expect.poll(async () => (await editor.document()).keyframes.map((k) => k.time)).toEqual([0, 1.5, 4.5, 6, 7.5]);
  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes.map((k) => k.time)).toEqual([0, 1.5, 3, 4.5, 6]);
  await editor.button('Redo').click();
  await editor.page.screenshot({ path: testInfo.outputPath('seconds-per-transition.png') });

  await play(editor, 3);
  const frames = await exportCsv(editor);
  expect(frames).toHaveLength(framesOf(7.5, 30));
});

test('Hold (s) rests the camera at a keyframe, the bar drags, later keyframes play later', async ({ editor }, testInfo) => {
  await commit(editor, 'Seconds per transition', '1');
  await editor.options().nth(1).click();
  await commit(editor, 'Hold (s)', '1.5');
  await expect.poll(async () => (await editor.document()).keyframes[1]!.hold).toBe(1.5);
  const bar = editor.page.getByTestId('timeline-hold-B');
  await expect(bar).toBeVisible();
  await expect.poll(() => playbackEnd(editor)).toBeCloseTo(5.5, 9);
  // Later keyframes play 1.5 s later; the keyframe times themselves stay.
  expect((await editor.document()).keyframes.map((k) => k.time)).toEqual([0, 1, 2, 3, 4]);
  await expect.poll(async () => (await editor.page.evaluate(() => window.__optflowcamTest!.plotState())).keyTimes).toEqual([0, 1, 3.5, 4.5, 5.5]);
  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes[1]!.hold).toBeUndefined();
  await editor.button('Redo').click();

  // The bar's end handle, from the keyboard: a second longer (Page Up), one undo step.
  const handle = editor.page.getByRole('slider', { name: 'Hold of keyframe B' });
  await handle.focus();
  await handle.press('PageUp');
  await expect.poll(async () => (await editor.document()).keyframes[1]!.hold).toBeCloseTo(2.5, 9);
  const dragged = (await editor.document()).keyframes[1]!.hold!;
  expect(dragged * 30).toBeCloseTo(Math.round(dragged * 30), 9); // snapped to frames
  await editor.page.screenshot({ path: testInfo.outputPath('hold-bar.png') });
  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes[1]!.hold).toBe(1.5);
  await editor.button('Redo').click();
  await expect.poll(async () => (await editor.document()).keyframes[1]!.hold).toBeCloseTo(2.5, 9);

  // During the hold the display samples are one camera.
  const samples = await editor.samples();
  const during: string[] = [];
  for (let i = 0; i < samples.length / STRIDE; i++) {
    const u = samples[i * STRIDE]!;
    if (u >= 1 && u <= 1 + dragged) during.push(samples.slice(i * STRIDE + 1, (i + 1) * STRIDE).join());
  }
  expect(during.length).toBeGreaterThan(10);
  expect(new Set(during).size).toBe(1);

  await play(editor, 1 + dragged + 0.2);
  const doc: CameraDocument = await editor.document();
  const frames = await exportCsv(editor);
  expect(frames).toHaveLength(framesOf(4 + dragged, doc.settings.fps));
  const held = frames.filter((f) => f.time >= 1 && f.time <= 1 + dragged);
  expect(new Set(held.map(eye)).size).toBe(1);
  expect(held).toHaveLength(Math.round(dragged * 30) + 1);
});

test('Ease in / Ease out at a keyframe: the camera arrives and leaves at rest, the speed plot shows it', async ({ editor }, testInfo) => {
  await commit(editor, 'Seconds per transition', '2');
  await editor.options().nth(2).click();
  const easeIn = editor.page.getByRole('checkbox', { name: 'Ease in', exact: true });
  const easeOut = editor.page.getByRole('checkbox', { name: 'Ease out', exact: true });
  await easeIn.check();
  await expect.poll(async () => (await editor.document()).keyframes[2]!.easeIn).toBe(1);
  await commit(editor, 'Ease in strength (%)', '50');
  await expect.poll(async () => (await editor.document()).keyframes[2]!.easeIn).toBe(0.5);
  await easeOut.check();
  await expect.poll(async () => (await editor.document()).keyframes[2]!.easeOut).toBe(1);
  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes[2]!.easeOut).toBeUndefined();
  await expect(easeOut).not.toBeChecked();
  await editor.button('Redo').click();
  await expect(easeOut).toBeChecked();
  // Nothing arrives at the first keyframe.
  await editor.options().nth(0).click();
  await expect(easeIn).toBeDisabled();
  await editor.options().nth(2).click();

  // The speed plot: near zero at C (4 s), moving on both sides.
  const speedAt = async (u: number) =>
    editor.page.evaluate((u) => {
      const api = window.__optflowcamTest!;
      const samples = api.samples();
      const speeds = api.displaySpeeds();
      let best = 0;
      for (let i = 0; i < speeds.length; i++) if (Math.abs(samples[i * 13]! - u) < Math.abs(samples[best * 13]! - u)) best = i;
      return speeds[best]!;
    }, u);
  const cruise = Math.max(...(await editor.page.evaluate(() => window.__optflowcamTest!.displaySpeeds())));
  expect(await speedAt(4)).toBeLessThan(0.01 * cruise);
  expect(await speedAt(3)).toBeGreaterThan(0.05 * cruise);
  expect(await speedAt(6)).toBeGreaterThan(0.05 * cruise); // mid-run: the full ease out is still speeding up at 5 s
  await editor.page.screenshot({ path: testInfo.outputPath('ease-in-out.png') });

  await play(editor, 5);
  const frames = await exportCsv(editor);
  expect(frames).toHaveLength(framesOf(8, 30));
  const step = (i: number) => Math.hypot(...[0, 1, 2].map((c) => frames[i + 1]!.eye[c]! - frames[i]!.eye[c]!));
  const atC = frames.findIndex((f) => Math.abs(f.time - 4) < 1e-9);
  expect(step(atC - 1)).toBeLessThan(0.05 * step(atC - 20));
  expect(step(atC)).toBeLessThan(0.05 * step(atC + 20));
});

test('Max perceived speed slows the shot where it is faster, shades it in the speed plot and says how much longer it got', async ({ editor }, testInfo) => {
  const speeds = await editor.page.evaluate(() => window.__optflowcamTest!.displaySpeeds());
  const limit = Number((0.5 * Math.max(...speeds)).toPrecision(3));
  const before = await playbackEnd(editor);
  await commit(editor, 'Max perceived speed', String(limit));
  await expect.poll(async () => (await editor.document()).settings.timing.maxSpeed).toBe(limit);
  await expect.poll(() => playbackEnd(editor)).toBeGreaterThan(before + 0.5);
  const plot = await editor.page.evaluate(() => window.__optflowcamTest!.plotState());
  expect(plot.limit!.maxSpeed).toBe(limit);
  expect(plot.limit!.bound.length).toBeGreaterThan(0);
  const longer = plot.limit!.extension;
  expect(await playbackEnd(editor)).toBeCloseTo(before + longer, 6);
  await expect(editor.page.getByTestId('speed-limit-note')).toContainText(`the shot is ${longer.toFixed(2)} s longer`);
  const after = await editor.page.evaluate(() => window.__optflowcamTest!.displaySpeeds());
  expect(Math.max(...after)).toBeLessThanOrEqual(limit * 1.001);
  await editor.page.screenshot({ path: testInfo.outputPath('max-perceived-speed.png') });

  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).settings.timing.maxSpeed).toBeUndefined();
  await expect.poll(() => playbackEnd(editor)).toBe(before);
  await editor.button('Redo').click();
  await expect.poll(() => playbackEnd(editor)).toBeCloseTo(before + longer, 6);

  await play(editor, 2);
  const frames = await exportCsv(editor);
  expect(frames).toHaveLength(framesOf(before + longer, 30));
});

test('A loop with a hold on its first keyframe and an ease in at the seam: the held camera stands still, the seam is continuous', async ({ editor }, testInfo) => {
  await commit(editor, 'Seconds per transition', '1');
  const loop = editor.page.getByRole('checkbox', { name: 'Loop path' });
  await loop.check();
  await expect.poll(async () => (await editor.document()).settings.loop?.closing).toBeGreaterThan(0);
  const closing = (await editor.document()).settings.loop!.closing;
  const loopEnd = 4 + closing;
  await expect.poll(() => playbackEnd(editor)).toBeCloseTo(loopEnd, 9);

  // Keyframe A: held 1 s at the start, and (on a loop) its ease in is the arrival at the seam.
  await editor.options().nth(0).click();
  await commit(editor, 'Hold (s)', '1');
  await expect.poll(async () => (await editor.document()).keyframes[0]!.hold).toBe(1);
  const easeIn = editor.page.getByRole('checkbox', { name: 'Ease in', exact: true });
  await expect(easeIn).toBeEnabled();
  await easeIn.check();
  await expect.poll(async () => (await editor.document()).keyframes[0]!.easeIn).toBe(1);
  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes[0]!.easeIn).toBeUndefined();
  await expect.poll(async () => (await editor.document()).keyframes[0]!.hold).toBe(1);
  await editor.button('Redo').click();
  await expect.poll(async () => (await editor.document()).keyframes[0]!.easeIn).toBe(1);
  // Playback: the hold, then the loop to its end; the keyframe times themselves stay.
  await expect.poll(() => playbackEnd(editor)).toBeCloseTo(loopEnd + 1, 9);
  expect((await editor.document()).keyframes.map((k) => k.time)).toEqual([0, 1, 2, 3, 4]);

  // The display samples: one camera during the hold; the loop end is keyframe A again, reached at rest.
  const samples = await editor.samples();
  const cameraAt = (i: number) => samples.slice(i * STRIDE + 1, (i + 1) * STRIDE);
  const count = samples.length / STRIDE;
  const held: string[] = [];
  for (let i = 0; i < count; i++) if (samples[i * STRIDE]! <= 1) held.push(cameraAt(i).join());
  expect(held.length).toBeGreaterThan(10);
  expect(new Set(held).size).toBe(1);
  expect(samples[(count - 1) * STRIDE]).toBeCloseTo(loopEnd + 1, 9);
  // Eye, POI, scale and FOV as at the start; the orientation too (a quaternion and its negative are one rotation).
  const [end, start] = [cameraAt(count - 1), cameraAt(0)];
  for (const n of [0, 1, 2, 3, 4, 5, 10, 11]) expect(end[n]!, `component ${n} at the loop end`).toBeCloseTo(start[n]!, 6);
  expect(Math.abs([6, 7, 8, 9].reduce((dot, n) => dot + end[n]! * start[n]!, 0))).toBeCloseTo(1, 9);
  const speeds = await editor.page.evaluate(() => window.__optflowcamTest!.displaySpeeds());
  const cruise = Math.max(...speeds);
  expect(speeds[count - 2]! / cruise).toBeLessThan(0.01);
  await editor.page.screenshot({ path: testInfo.outputPath('loop-hold-ease.png') });

  // Playing passes the hold (the playhead moves while the camera stands) and goes on.
  await play(editor, 1.5);
  const frames = await exportCsv(editor);
  // A loop's frames stop one step before its end: ceil(playback · fps).
  expect(frames).toHaveLength(Math.ceil((loopEnd + 1) * 30 - 1e-6));
  const heldFrames = frames.filter((f) => f.time <= 1);
  expect(heldFrames).toHaveLength(31);
  expect(new Set(heldFrames.map(eye)).size).toBe(1);
  // On repeat the last frame leads into the first like any two consecutive frames (slower: it arrives at rest).
  const step = (a: BakedFrame, b: BakedFrame) => Math.hypot(...[0, 1, 2].map((c) => b.eye[c]! - a.eye[c]!));
  const steps = frames.slice(1).map((f, i) => step(frames[i]!, f));
  const seam = step(frames[frames.length - 1]!, frames[0]!);
  expect(seam).toBeGreaterThan(0);
  expect(seam).toBeLessThan(0.05 * Math.max(...steps));
  // Eased in: the steps shrink towards the seam.
  expect(seam).toBeLessThan(steps[steps.length - 10]!);
});
