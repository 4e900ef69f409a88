/**
 * The Star field sample (issue 18): about a million stars open from the Scene select and render
 * at both ends of the default zoom (1.2e9) — the home star big and bright at the centre from
 * 6 AU, stars in the camera view half-way, the whole galaxy at the end — the "Point size" control changes how
 * the stars are drawn and is kept as a preference, and the page has no errors. Screenshots
 * are kept under test-results/star-field/ for a person to look at.
 */
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { EditorPage, expect, test as base } from './fixtures';
import { screenshotImage, stats, type Image } from './pixels';

const SHOTS = join(process.cwd(), 'test-results', 'star-field');

const test = base.extend<{ pageErrors: string[] }>({
  pageErrors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
    });
    await use(errors);
  },
});

async function openStarField(app: EditorPage): Promise<void> {
  await app.page.getByRole('combobox', { name: 'Scene' }).selectOption('star-field');
  const confirm = app.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' });
  const loaded = async () => {
    const scene = (await app.document()).scene;
    return scene.kind === 'sample' && scene.id === 'star-field';
  };
  await expect.poll(async () => (await confirm.isVisible()) || (await loaded()), { timeout: 120_000 }).toBe(true);
  if (await confirm.isVisible()) await confirm.click();
  await expect(app.status).toContainText('Loaded Star field with its', { timeout: 120_000 });
  await app.nextFrame();
}

/** Pixels at least `level` bright (max channel) within `radius` px of (x, y). */
function brightNear(im: Image, x: number, y: number, radius: number, level: number): number {
  let n = 0;
  for (let j = Math.max(0, Math.floor(y - radius)); j <= Math.min(im.height - 1, y + radius); j++) {
    for (let i = Math.max(0, Math.floor(x - radius)); i <= Math.min(im.width - 1, x + radius); i++) {
      const k = 4 * (j * im.width + i);
      if (Math.hypot(i - x, j - y) <= radius && Math.max(im.rgba[k]!, im.rgba[k + 1]!, im.rgba[k + 2]!) >= level) n++;
    }
  }
  return n;
}

const brightPixels = (im: Image, level: number) => brightNear(im, im.width / 2, im.height / 2, Math.hypot(im.width, im.height), level);

async function canvasImage(page: Page, name: string): Promise<Image> {
  return (await screenshotImage(page.getByTestId('viewport-canvas'), join(SHOTS, `${name}.png`))).image;
}

test('Star field: a star up close, the galaxy at the end of the zoom, Point size, no page errors', async ({ editor: app, pageErrors }) => {
  test.slow(); // a million points through SwiftShader on a shared machine
  await openStarField(app);
  const { page } = app;

  // Start of the path (the initial view is key A): the home star, 6 AU away, fills the centre.
  const start = await canvasImage(page, 'start');
  const centre = brightNear(start, start.width / 2, start.height / 2, 24, 230);
  expect(centre, 'bright pixels of the home star at the centre').toBeGreaterThan(40);
  const startStats = stats(start);
  expect(startStats.distinctColours, 'stars and the galactic band, not an empty canvas').toBeGreaterThan(30);

  // "Point size" is shown for point-cloud scenes; a bigger floor draws the far stars bigger.
  const size = page.getByRole('slider', { name: 'Point size' });
  await expect(size).toBeVisible();
  await expect(size).toHaveValue('2');
  const before = brightPixels(start, 90);
  await size.fill('8');
  await app.nextFrame();
  const bigger = await canvasImage(page, 'start-point-size-8');
  expect(brightPixels(bigger, 90), 'lit pixels with Point size 8 vs 2').toBeGreaterThan(before * 1.5);
  const saved = await page.evaluate(() => JSON.parse(localStorage.getItem('optflowcam.preferences.v1') ?? '{}') as { pointSize?: number });
  expect(saved.pointSize).toBe(8);
  await size.fill('2');

  // End of the path, through the camera view: the whole galaxy, a broad glow around its bright bulge.
  const toggle = app.button('Camera view');
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  const inset = page.getByTestId('camera-view-inset');
  // The button shows its state at once; the inset appears with the viewport's next draw.
  await expect(inset).toBeVisible();
  const box = (await inset.boundingBox())!;
  const clip = { x: box.x + 2, y: box.y + 2, width: box.width - 4, height: box.height - 4 };
  // The middle of the path (8 s of 16: between the neighbourhood and the local disc): stars, not an empty view.
  await app.timeSlider.press('Home');
  for (let i = 0; i < 8; i++) await app.timeSlider.press('PageUp');
  await expect.poll(async () => Math.round(await app.playhead())).toBe(8);
  await app.nextFrame();
  const middle = (await screenshotImage(page, join(SHOTS, 'middle-camera-view.png'), clip)).image;
  expect(stats(middle).distinctColours, 'middle: stars in the camera view').toBeGreaterThan(20);
  await app.button('Go to end').click();
  await app.nextFrame();
  const end = (await screenshotImage(page, join(SHOTS, 'end-camera-view.png'), clip)).image;
  const endStats = stats(end);
  expect(endStats.nonDominantShare, 'share of the inset the galaxy covers').toBeGreaterThan(0.1);
  expect(brightNear(end, end.width / 2, end.height / 2, end.height * 0.1, 200), 'bright bulge at the centre').toBeGreaterThan(10);
  expect(pageErrors).toEqual([]);
});
