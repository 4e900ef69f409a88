/**
 * Import camera path… as a user does it: Export glTF from the editor, then import that file
 * back — the dialog names the POI rule (the scene surface), shows the recorded path as a
 * ghost, the keyframe count and worst deviation change live with the tolerance, Import is
 * one undo step, Cancel and Escape leave the document untouched, and a file that holds no
 * camera path is refused with its reason.
 */
import { readFileSync } from 'node:fs';
import type { Download, Locator, Page } from '@playwright/test';
import { test, expect, type EditorPage } from './fixtures';

async function download(page: Page, trigger: Locator): Promise<{ name: string; bytes: Buffer }> {
  const [file] = await Promise.all([page.waitForEvent('download'), trigger.click()]);
  return { name: (file as Download).suggestedFilename(), bytes: readFileSync((await file.path())!) };
}

async function chooseRecording(editor: EditorPage, name: string, buffer: Buffer): Promise<void> {
  const [chooser] = await Promise.all([editor.page.waitForEvent('filechooser'), editor.button('Import camera path…').click()]);
  await chooser.setFiles({ name, mimeType: 'application/octet-stream', buffer });
}

test('Export glTF → Import camera path: the same keyframes, live tolerance, one undo step', async ({ editor }) => {
  const page = editor.page;
  const original = await editor.document();
  const glb = await download(page, editor.button('Export glTF'));
  await chooseRecording(editor, glb.name, glb.bytes);
  const dialog = page.getByRole('dialog', { name: 'Import camera path' });
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('451 frames at 30 fps');
  await expect(dialog).toContainText('POI: the scene surface along the view ray');
  const fit = dialog.getByTestId('import-fit');
  await expect(fit).toHaveText(new RegExp(`^${original.keyframes.length} keyframes · worst deviation`));
  // The fitted path is previewed as the document; the recorded path is drawn beside it.
  await expect.poll(async () => (await editor.document()).keyframes.length).toBe(original.keyframes.length);
  await editor.nextFrame();
  await page.screenshot({ path: 'test-results/e2e/import-dialog.png' });

  // The count and the worst deviation follow the tolerance live, and the document with them.
  const slider = dialog.getByRole('slider', { name: 'Tolerance' });
  const counted = async () => Number(/^(\d+) keyframes/.exec((await fit.textContent()) ?? '')?.[1]);
  await slider.fill('-1');
  await expect(dialog).toContainText('1.00e-1 (≈ 1.9e+2 px on a 1920-px-wide frame)');
  await expect(fit).toHaveText(/worst deviation [0-9.]+e-[2-9]/);
  expect(await counted()).toBe((await editor.document()).keyframes.length);
  await slider.fill('-6');
  await expect(dialog).toContainText('1.00e-6 (≈ 1.9e-3 px');
  await expect(fit).toHaveText(/worst deviation [0-9.]+e-(7|8|9|1\d)/);
  expect(await counted()).toBe((await editor.document()).keyframes.length);

  await dialog.getByRole('button', { name: 'Import' }).click();
  await expect(dialog).toBeHidden();
  await expect(editor.status).toContainText(`Imported the camera path of "${glb.name}"`);
  const imported = await editor.document();
  expect(imported.keyframes.length).toBeGreaterThanOrEqual(original.keyframes.length);
  expect(imported.scene).toEqual(original.scene);
  await editor.button('Undo').click();
  expect(await editor.document()).toEqual(original);
});

test('Cancel and Escape leave the document as it was; a file without a camera path is refused', async ({ editor }) => {
  const page = editor.page;
  const original = await editor.document();
  const csv = Buffer.from('frame,time,eye_x,eye_y,eye_z,poi_x,poi_y,poi_z,up_x,up_y,up_z,qx,qy,qz,qw,vfov_deg\n0,0,0,1,5,0,0,0,0,1,0,0,0,0,1,50\n30,1,1,1,5,1,0,0,0,1,0,0,0,0,1,50\n');
  await chooseRecording(editor, 'two.csv', csv);
  const dialog = page.getByRole('dialog', { name: 'Import camera path' });
  await expect(dialog.getByTestId('import-fit')).toHaveText(/^2 keyframes/);
  await expect(dialog).toContainText('POI: as stored in the file.');
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
  expect(await editor.document()).toEqual(original);

  await chooseRecording(editor, 'two.csv', csv);
  await expect(dialog).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  expect(await editor.document()).toEqual(original);

  await chooseRecording(editor, 'notes.gsc', Buffer.from('hello world\n'));
  await expect(editor.status).toContainText('"notes.gsc" cannot be imported as a camera path: line 1: expected 10 values, got 2.');
  await expect(dialog).toBeHidden();
  expect(await editor.document()).toEqual(original);
});
