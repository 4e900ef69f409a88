/**
 * Copy player link → the shot in the player: a full-window camera view with play/pause and
 * a time slider, no editing panels; it plays; "Open in editor" restores the document — in a
 * fresh browser at once, next to different autosaved work only after asking.
 */
import type { Browser, Page } from '@playwright/test';
import { test, expect, EditorPage } from './fixtures';

async function copyPlayerLink(editor: EditorPage): Promise<string> {
  await editor.page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await editor.button('Copy player link').click();
  await expect(editor.status).toContainText('Player link copied');
  return editor.page.evaluate(() => navigator.clipboard.readText());
}

async function openPlayer(page: Page, url: string): Promise<void> {
  await page.goto(url);
  await page.waitForFunction(() => (window as { __optflowcamPlayer?: unknown }).__optflowcamPlayer !== undefined);
  await expect(page.getByTestId('player-canvas')).toBeVisible();
}

async function freshPage(browser: Browser): Promise<Page> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  return context.newPage();
}

test('a player link plays the shot without editing controls, and Open in editor restores it', async ({ editor, browser }) => {
  // A shot that differs from the sample's default path (a fresh editor opens that one).
  await editor.options().nth(2).click();
  await editor.button('Delete keyframe').click();
  await expect(editor.options()).toHaveCount(4);
  const original = await editor.document();
  const link = await copyPlayerLink(editor);
  expect(link).toMatch(/\/\?player#doc=v1\./);

  const page = await freshPage(browser);
  await openPlayer(page, link);
  // The shot, and nothing to edit.
  await expect(page.getByRole('toolbar', { name: 'Player' })).toBeVisible();
  for (const name of ['Add keyframe', 'Delete keyframe', 'Fix gaps', 'Export…', 'Import JSON']) await expect(page.getByRole('button', { name })).toHaveCount(0);
  await expect(page.getByRole('listbox', { name: 'Keyframes' })).toHaveCount(0);
  const time = page.getByRole('slider', { name: 'Time' });
  await expect(time).toHaveValue('0');
  await page.screenshot({ path: 'test-results/e2e/player-start.png' });

  await page.getByRole('button', { name: 'Play' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(async () => Number(await time.inputValue())).toBeGreaterThan(0.5);
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  expect(await page.evaluate(() => (window as { __optflowcamPlayer?: { playing: boolean } }).__optflowcamPlayer!.playing)).toBe(false);
  await time.fill('8');
  await expect(page.getByText('8.00 / 15.00 s', { exact: true })).toBeVisible();
  await page.screenshot({ path: 'test-results/e2e/player-8s.png' });

  await page.getByRole('link', { name: 'Open in editor' }).click();
  const opened = new EditorPage(page);
  await page.waitForFunction(() => window.__optflowcamTest !== undefined);
  await page.evaluate(() => window.__optflowcamTest!.ready);
  await expect(opened.status).toContainText('Opened the shared document');
  expect(await opened.document()).toEqual(original);
  await page.context().close();
});

test('Open in editor asks before replacing different autosaved work', async ({ editor }) => {
  const link = await copyPlayerLink(editor);
  // Different work in this browser's autosave.
  await editor.timeSlider.press('End');
  await editor.orbit(80, -10);
  await editor.button('Add keyframe').click();
  const work = await editor.document();
  await openPlayer(editor.page, link);
  await editor.page.getByRole('link', { name: 'Open in editor' }).click();
  const ask = editor.page.getByRole('dialog', { name: 'Open the shared camera path?' });
  await expect(ask).toBeVisible();
  await ask.getByRole('button', { name: 'Keep my work' }).click();
  await expect(editor.status).toContainText('Kept your work');
  expect(await editor.document()).toEqual(work);
});

test('a damaged player link says so', async ({ page }) => {
  await page.goto('/?player#doc=v1.garbage!!');
  await expect(page.getByRole('alert')).toContainText('The player link is damaged');
});
