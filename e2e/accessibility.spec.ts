/**
 * Accessibility as a checker sees it: axe-core (e2e/axe.ts) on the editor, every dialog it
 * opens, the player and the small-screen notice — no serious or critical violation anywhere.
 * Each failure names the rule, the element and what to fix.
 */
import { readFileSync } from 'node:fs';
import type { Download } from '@playwright/test';
import { test, expect } from './fixtures';
import { allViolations, seriousViolations } from './axe';

test('the editor, its dialogs and its keyframe list have no serious or critical axe violation', async ({ editor }) => {
  test.slow(); // seven full axe runs
  const page = editor.page;
  await editor.options().nth(1).click();
  await editor.nextFrame();
  console.log(`editor, every impact:\n  ${(await allViolations(page)).join('\n  ') || 'none'}`);
  expect(await seriousViolations(page), 'the editor with a keyframe selected').toEqual([]);

  await editor.canvas.focus();
  await page.keyboard.press('?');
  await expect(page.getByRole('dialog', { name: 'Keyboard shortcuts' })).toBeVisible();
  expect(await seriousViolations(page), 'the Keyboard shortcuts overlay').toEqual([]);
  await page.keyboard.press('Escape');

  await editor.button('Export…').click();
  await expect(page.getByRole('dialog', { name: 'Export camera path' })).toBeVisible();
  expect(await seriousViolations(page), 'the Export dialog').toEqual([]);
  await page.keyboard.press('Escape');

  await editor.button('Render video').click();
  const render = page.getByRole('dialog', { name: 'Render video' });
  await expect(render.getByRole('combobox', { name: 'Format' })).toBeEnabled();
  expect(await seriousViolations(page), 'the Render video dialog').toEqual([]);
  await page.keyboard.press('Escape');

  // Import camera path…, with the editor's own glTF export as the recording.
  const [file] = await Promise.all([page.waitForEvent('download'), editor.button('Export glTF').click()]);
  const glb = readFileSync((await (file as Download).path())!);
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), editor.button('Import camera path…').click()]);
  await chooser.setFiles({ name: 'path.glb', mimeType: 'model/gltf-binary', buffer: glb });
  const importDialog = page.getByRole('dialog', { name: 'Import camera path' });
  await expect(importDialog.getByTestId('import-fit')).toContainText('keyframes');
  expect(await seriousViolations(page), 'the Import camera path dialog').toEqual([]);
  await importDialog.getByRole('button', { name: 'Cancel' }).click();

  // Switching scenes asks what to do with the path (a confirm dialog).
  await page.getByRole('combobox', { name: 'Scene' }).selectOption('solar');
  // The question comes once the Solar sample is built (CI measured > 15 s for that under load).
  await expect(page.getByRole('dialog')).toBeVisible({ timeout: 60_000 });
  expect(await seriousViolations(page), 'the scene-switch dialog').toEqual([]);
  await page.getByRole('dialog').getByRole('button', { name: 'Load sample path' }).click();
  await expect(page.getByRole('dialog')).toHaveCount(0);
  await editor.nextFrame();
  expect(await seriousViolations(page), 'the editor on the Solar sample').toEqual([]);
});

test('the player and the small-screen notice have no serious or critical axe violation', async ({ editor, browser }) => {
  test.slow(); // a second browser context, two full axe runs
  await editor.page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await editor.button('Copy player link').click();
  await expect(editor.status).toContainText('Player link copied');
  const link = await editor.page.evaluate(() => navigator.clipboard.readText());
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const player = await context.newPage();
  await player.goto(link);
  await player.waitForFunction(() => (window as { __optflowcamPlayer?: unknown }).__optflowcamPlayer !== undefined);
  expect(await seriousViolations(player), 'the player').toEqual([]);

  await editor.page.setViewportSize({ width: 600, height: 800 });
  await expect(editor.page.getByRole('button', { name: 'Use the editor anyway' })).toBeVisible();
  expect(await seriousViolations(editor.page), 'the small-screen notice').toEqual([]);
  await context.close();
});
