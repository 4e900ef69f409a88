/**
 * A capture's cameras in and a nerfstudio camera path out, as a user does it: a COLMAP text
 * model written by pycolmap (COLMAP's own writer) chosen through Import camera path…'s file
 * chooser (cameras.txt + images.txt together) → the dialog names the model and shows how far
 * the path departs from the raw poses → Import → keyframes; then Export… → "nerfstudio camera
 * path" downloads a camera_path.json that ns-render's reader accepts (web/headless/export/nerfstudio.ts
 * checks the fields it reads). Needs pycolmap (web/headless/import/testing/pycolmap.ts): fails in CI,
 * skipped with a message elsewhere.
 */
import { readFileSync } from 'node:fs';
import type { Download, Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { parseNerfstudioCameraPath } from '../web/headless/export/nerfstudio';
import { findPycolmap, inCi, orbitSpec, writeCapture } from '../web/headless/import/testing/pycolmap';

const python = findPycolmap();
if (!python && !inCi) console.warn('capture.spec.ts skipped: no Python with pycolmap 4 (see web/headless/import/testing/pycolmap.ts)');

async function download(page: Page, trigger: Locator): Promise<{ name: string; bytes: Buffer }> {
  const [file] = await Promise.all([page.waitForEvent('download'), trigger.click()]);
  return { name: (file as Download).suggestedFilename(), bytes: readFileSync((await file.path())!) };
}

test('COLMAP text model through the file chooser → keyframes, departure shown; Export… → nerfstudio camera path', async ({ editor }, testInfo) => {
  test.skip(!python && !inCi, 'no Python with pycolmap 4');
  expect(python, 'CI=true but no Python with pycolmap 4; .ci/run installs it').not.toBeNull();
  const page = editor.page;
  // 90 hand-held photos around the table (jittered), written by pycolmap's write_text.
  const capture = writeCapture(python!, orbitSpec(90, { radius: 3, height: 1.2, jitter: { position: 0.005, angleDeg: 0.2 } }));
  const files = capture.text.filter((f) => /(cameras|images)\.txt$/.test(f.path));
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), editor.button('Import camera path…').click()]);
  expect(chooser.isMultiple()).toBe(true);
  await chooser.setFiles(files.map((f) => ({ name: f.path.split('/').pop()!, mimeType: 'text/plain', buffer: Buffer.from(f.bytes) })));

  const dialog = page.getByRole('dialog', { name: 'Import camera path' });
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('COLMAP model (capture cameras)');
  await expect(dialog).toContainText('90 frames at 30 fps');
  await expect(dialog).toContainText('COLMAP model (text): 90 registered images, 1 camera; FOV from the camera model (PINHOLE 1920×1080, f_y 1500 px).');
  await expect(dialog.getByRole('spinbutton', { name: 'Images per second' })).toHaveValue('30');
  const fit = dialog.getByTestId('import-fit');
  await expect(fit).toHaveText(/^\d+ keyframes · worst deviation/);
  await expect(dialog.getByTestId('import-departure')).toHaveText(/^The path departs from the raw poses by at most [0-9.]+e-\d+ \(≈ [0-9.]+ px\) at image frame_\d+\.jpg \([0-9.]+ s\), on average [0-9.]+e-\d+ \(≈ [0-9.e+-]+ px\)\.$/);
  await editor.nextFrame();
  await page.screenshot({ path: testInfo.outputPath('capture-import-dialog.png') });

  // Images per second re-times the capture: 90 images at 15 per second last 5.93 s.
  await dialog.getByRole('spinbutton', { name: 'Images per second' }).fill('15');
  await dialog.getByRole('spinbutton', { name: 'Images per second' }).blur();
  await expect(dialog).toContainText('90 frames at 15 fps, 0.00–5.93 s');

  const keyCount = Number(/^(\d+) keyframes/.exec((await fit.textContent()) ?? '')?.[1]);
  expect(keyCount).toBeGreaterThanOrEqual(3);
  expect(keyCount).toBeLessThan(45);
  await dialog.getByRole('button', { name: 'Import' }).click();
  await expect(dialog).toBeHidden();
  await expect(editor.status).toContainText('Imported the camera path of "COLMAP model"');
  const doc = await editor.document();
  expect(doc.keyframes).toHaveLength(keyCount);
  expect(doc.settings.fps).toBe(15);
  expect(doc.settings.aspect).toBeCloseTo(16 / 9, 12);

  await editor.button('Export…').click();
  const exportDialog = page.getByRole('dialog', { name: 'Export camera path' });
  await exportDialog.getByRole('radio', { name: /nerfstudio camera path/ }).check();
  await expect(exportDialog).toContainText('tabletop-camera_path.json');
  const file = await download(page, exportDialog.getByRole('button', { name: 'Download' }));
  expect(file.name).toBe('tabletop-camera_path.json');
  const parsed = parseNerfstudioCameraPath(file.bytes.toString('utf8'));
  if (!parsed.ok) throw new Error(parsed.message);
  const path = parsed.path;
  expect(path.camera_type).toBe('perspective');
  expect([path.render_width, path.render_height]).toEqual([1920, 1080]);
  expect(path.fps).toBe(15);
  expect(path.camera_path.length).toBe(Math.floor((doc.keyframes.at(-1)!.time - doc.keyframes[0]!.time) * 15 + 1e-9) + 1);
  expect(path.seconds).toBeCloseTo(path.camera_path.length / 15, 12);
  expect(path.keyframes).toHaveLength(keyCount);
  // The first camera is the first image's: at the orbit's first eye (jittered by ≤ 5 mm).
  const first = path.camera_path[0]!.camera_to_world;
  expect(Math.hypot(first[3]! - 3, first[7]! - 1.2, first[11]!)).toBeLessThan(0.01 * Math.sqrt(3));
});
