/**
 * The Render video dialog's look options as a user meets them (issue 21): a portrait preset
 * shows a safe frame in the camera view and enables Keep; Transparent refuses MP4 with the
 * reason; the size estimate names supersampling, motion blur and 360°; Render frame makes a
 * portrait PNG; the options are saved as the document's render settings (one undo entry) and
 * come back when the dialog opens again. Screenshots under test-results/render-look/.
 */
import { mkdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test, expect } from './fixtures';
import { decodePng } from './pixels';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const OUT = join(ROOT, 'test-results', 'render-look');
mkdirSync(OUT, { recursive: true });

test('Render video: portrait with a safe frame, transparent refuses MP4, the estimate names the look, and the options are saved', async ({ editor }) => {
  test.slow();
  const page = editor.page;
  await page.getByRole('combobox', { name: 'Scene' }).selectOption('fig4-gap');
  const confirm = page.getByRole('dialog').getByRole('button', { name: 'Load sample path' });
  // Either the sample asks to replace the path, or (no keyframes to keep) it opened at once; the
  // Tabletop the editor starts with is a sample too, so wait for this one by its id.
  const isFig4 = async () => { const scene = (await editor.document()).scene; return scene.kind === 'sample' && scene.id === 'fig4-gap'; };
  await expect.poll(async () => (await confirm.isVisible()) || (await isFig4())).toBe(true);
  if (await confirm.isVisible()) await confirm.click();
  await expect.poll(isFig4).toBe(true);
  await expect.poll(async () => (await editor.document()).keyframes.length).toBeGreaterThan(1);
  expect((await editor.document()).render).toBeUndefined();
  const cameraView = editor.button('Camera view');
  if ((await cameraView.getAttribute('aria-pressed')) !== 'true') await cameraView.click();
  await expect(cameraView).toHaveAttribute('aria-pressed', 'true');

  await editor.button('Render video').click();
  const dialog = page.getByRole('dialog', { name: 'Render video' });
  const field = (name: string) => dialog.getByRole('combobox', { name });
  await expect(field('Format')).toBeEnabled();
  // The document's own aspect: Keep does not apply, no safe frame.
  await expect(field('Keep')).toBeDisabled();
  await expect(page.getByTestId('safe-frame')).toBeHidden();

  await field('Resolution').selectOption({ label: '1080×1920 (9:16 portrait)' });
  await expect(field('Keep')).toBeEnabled();
  await expect(page.getByTestId('safe-frame')).toBeVisible();
  const safe = (await page.getByTestId('safe-frame').boundingBox())!;
  const inset = (await page.getByTestId('camera-view-inset').boundingBox())!;
  // Keeping the vertical FOV, the portrait picture is a tall strip of the 16:9 frame: 9/16 ÷ 16/9 of its width.
  expect(safe.height).toBeGreaterThan(safe.width * 1.5);
  expect(safe.width / inset.width).toBeGreaterThan(0.2);
  expect(safe.width / inset.width).toBeLessThan(0.45);
  await page.screenshot({ path: join(OUT, 'dialog-portrait-safe-frame.png') });

  // Transparent: MP4 refuses with the reason, WebM (VP9) takes it.
  await field('Background').selectOption({ label: 'Transparent' });
  await field('Format').selectOption({ label: 'MP4 (H.264)' });
  await expect(dialog.locator('.render-summary')).toHaveText('MP4 (H.264) has no alpha channel, so it cannot be transparent; choose WebM (VP9) or PNG sequence (.zip).');
  await expect(dialog.getByRole('button', { name: 'Render', exact: true })).toBeDisabled();
  await field('Format').selectOption({ label: 'PNG sequence (.zip)' });
  await field('Resolution').selectOption({ label: '1080×1920 (9:16 portrait)' });
  await field('Supersampling').selectOption({ label: '2× (4 samples per pixel)' });
  await dialog.getByRole('spinbutton', { name: 'Motion blur (shutter angle, °)' }).fill('180');
  await dialog.getByRole('spinbutton', { name: 'Sub-frames' }).fill('4');
  await expect(dialog.locator('.render-summary')).toContainText('1080×1920; transparent background, 2× supersampling, motion blur 180° × 4 sub-frames (16 draws per frame)');
  await dialog.getByRole('spinbutton', { name: 'Motion blur (shutter angle, °)' }).fill('400');
  await expect(dialog.locator('.render-summary')).toHaveText('Motion blur: the shutter angle must be from 0° to 360°.');
  await dialog.getByRole('spinbutton', { name: 'Motion blur (shutter angle, °)' }).fill('0');
  await expect(dialog.getByRole('spinbutton', { name: 'Sub-frames' })).toBeDisabled();
  await field('Supersampling').selectOption({ label: '1× (off)' });

  // 360°: the Resolution menu offers 2:1 sizes, Keep does not apply.
  await field('Projection').selectOption({ label: 'Equirectangular (360°)' });
  await expect(field('Resolution')).toHaveValue('360-4k');
  await expect(field('Keep')).toBeDisabled();
  await expect(page.getByTestId('safe-frame')).toBeHidden();
  await expect(dialog.locator('.render-summary')).toContainText('3840×1920; 360° equirectangular, transparent background');
  await field('Projection').selectOption({ label: 'Perspective (the camera)' });
  await field('Resolution').selectOption({ label: '1080×1920 (9:16 portrait)' });

  // Render frame: a transparent portrait PNG; the options become the document's render settings.
  const [download] = await Promise.all([page.waitForEvent('download', { timeout: 0 }), dialog.getByRole('button', { name: 'Render frame' }).click()]);
  const path = join(OUT, 'dialog-portrait-still.png');
  await download.saveAs(path);
  const still = decodePng(readFileSync(path));
  expect([still.width, still.height]).toEqual([1080, 1920]);
  expect(still.rgba[3], 'top-left alpha of a transparent still').toBe(0);
  const saved = (await editor.document()).render;
  expect(saved).toEqual({ size: { width: 1080, height: 1920 }, aspectKeep: 'vertical', background: 'transparent', supersample: 1, shutterAngle: 0, subframes: 4, projection: 'perspective' });
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
  // The saved portrait size keeps the safe frame in the camera view after the dialog closes.
  await expect(page.getByTestId('safe-frame')).toBeVisible();
  await page.screenshot({ path: join(OUT, 'editor-saved-safe-frame.png') });

  // Opening the dialog again starts from the saved settings.
  await editor.button('Render video').click();
  await expect(field('Format')).toBeEnabled();
  await expect(field('Resolution')).toHaveValue('9:16');
  await expect(field('Background')).toHaveValue('transparent');
  await dialog.getByRole('button', { name: 'Cancel' }).click();

  // One undo entry brings the document back to no render block.
  await editor.button('Undo').click();
  expect((await editor.document()).render).toBeUndefined();
  await expect(page.getByTestId('safe-frame')).toBeHidden();
});
