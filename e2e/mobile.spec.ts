/**
 * Player links opened on phones (README "Player link"): at 390×844 with touch the player's
 * controls sit inside the window and are touch-sized, a tap on the time slider seeks, a
 * touch drag scrubs, a pinch on the shot neither zooms nor scrolls the page, and turning the
 * phone sideways keeps the picture at the shot's aspect. The editor at phone size says it
 * needs a larger screen and offers the player.
 */
import type { Browser, BrowserContext, CDPSession, Page } from '@playwright/test';
import { test, expect, EditorPage } from './fixtures';
import { decodePng, type Image } from './pixels';

const PHONE = { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true };
/** The smallest touch target the platform guidelines ask for, CSS px (Apple 44 pt, WCAG 2.5.5). */
const TOUCH_TARGET = 44;

interface Phone {
  context: BrowserContext;
  page: Page;
  errors: string[];
}

async function phone(browser: Browser): Promise<Phone> {
  const context = await browser.newContext(PHONE);
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(error.message));
  return { context, page, errors };
}

async function playerLink(editor: EditorPage): Promise<string> {
  await editor.page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await editor.button('Copy player link').click();
  await expect(editor.status).toContainText('Player link copied');
  return editor.page.evaluate(() => navigator.clipboard.readText());
}

function playerTime(page: Page): Promise<number> {
  return page.evaluate(() => (window as { __optflowcamPlayer?: { time: number } }).__optflowcamPlayer!.time);
}

/** What a user sees of the page: the zoom, the scroll, and whether the page is wider than the window. */
function pageView(page: Page) {
  return page.evaluate(() => ({
    scale: window.visualViewport!.scale,
    scrollX: window.scrollX,
    scrollY: window.scrollY,
    overflowX: document.documentElement.scrollWidth - document.documentElement.clientWidth,
    overflowY: document.documentElement.scrollHeight - document.documentElement.clientHeight,
  }));
}

type Point = { x: number; y: number };

const isBlack = (image: Image, x: number, y: number) => {
  const i = (y * image.width + x) * 4;
  return image.rgba[i]! + image.rgba[i + 1]! + image.rgba[i + 2]! === 0;
};

/** The span of non-black pixels along a row (`along: 'x'`) or a column of the screenshot, in device px. */
function pictureSpan(image: Image, along: 'x' | 'y', at: number): number {
  const length = along === 'x' ? image.width : image.height;
  const black = (i: number) => (along === 'x' ? isBlack(image, i, at) : isBlack(image, at, i));
  let first = 0;
  while (first < length && black(first)) first++;
  let last = length - 1;
  while (last > first && black(last)) last--;
  return last - first + 1;
}

/**
 * The picture the player draws, measured on a screenshot in CSS px: the player letterboxes it
 * in black, so its width is the non-black span across a row and its height the non-black span
 * down the centre column, both through the part of the window the control bar leaves free.
 */
async function drawnPicture(page: Page): Promise<{ width: number; height: number }> {
  const image = decodePng(await page.screenshot());
  const scale = image.width / page.viewportSize()!.width;
  const controlsTop = Math.floor((await page.getByRole('toolbar', { name: 'Player' }).boundingBox())!.y * scale) - 1;
  const above: Image = { width: image.width, height: controlsTop, rgba: image.rgba };
  return { width: pictureSpan(image, 'x', Math.floor(controlsTop / 2)) / scale, height: pictureSpan(above, 'y', Math.floor(image.width / 2)) / scale };
}

/** A touch gesture: each step lists where every finger is. */
async function touchGesture(cdp: CDPSession, steps: Point[][]): Promise<void> {
  const points = (step: Point[]) => step.map((p, id) => ({ ...p, id }));
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: points(steps[0]!) });
  for (const step of steps.slice(1)) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: points(step) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
}

async function expectInsideWindow(page: Page, name: string, box: { x: number; y: number; width: number; height: number }): Promise<void> {
  const size = page.viewportSize()!;
  expect(box.x, `${name} left edge`).toBeGreaterThanOrEqual(0);
  expect(box.y, `${name} top edge`).toBeGreaterThanOrEqual(0);
  expect(box.x + box.width, `${name} right edge`).toBeLessThanOrEqual(size.width);
  expect(box.y + box.height, `${name} bottom edge`).toBeLessThanOrEqual(size.height);
}

test('a player link on a phone: touch-sized controls in the window, tap and drag seek, a pinch does not zoom, rotation keeps the aspect', async ({ editor, browser }) => {
  const link = await playerLink(editor);
  const aspect = (await editor.document()).settings.aspect;
  const { context, page, errors } = await phone(browser);
  await page.goto(link);
  await page.waitForFunction(() => (window as { __optflowcamPlayer?: unknown }).__optflowcamPlayer !== undefined);
  const canvas = page.getByTestId('player-canvas');
  await expect(canvas).toBeVisible();
  await page.screenshot({ path: 'test-results/e2e/mobile-player-portrait.png' });
  // Upright, the picture spans the width at the shot's aspect (black bars above and below).
  const upright = await drawnPicture(page);
  expect(upright.width).toBeCloseTo(390, 0);
  expect(Math.abs(upright.height - 390 / aspect), `picture height ${upright.height} vs ${390 / aspect}`).toBeLessThan(1.5);

  // Every control inside the window and at least a fingertip tall.
  const controls = {
    Play: page.getByRole('button', { name: 'Play' }),
    Time: page.getByRole('slider', { name: 'Time' }),
    'Open in editor': page.getByRole('link', { name: 'Open in editor' }),
  };
  for (const [name, control] of Object.entries(controls)) {
    await expect(control).toBeVisible();
    const box = (await control.boundingBox())!;
    await expectInsideWindow(page, name, box);
    expect(box.height, `${name} height`).toBeGreaterThanOrEqual(TOUCH_TARGET);
  }
  await expect(page.getByText('0.00 / 15.00 s', { exact: true })).toBeVisible();
  // The slider is long enough to aim at a time on: most of the width of the window.
  const slider = (await controls.Time.boundingBox())!;
  expect(slider.width, 'time slider width').toBeGreaterThan(PHONE.viewport.width * 0.75);

  // A tap three quarters along the slider seeks to about three quarters of the shot.
  await page.touchscreen.tap(slider.x + slider.width * 0.75, slider.y + slider.height / 2);
  await expect.poll(() => playerTime(page)).toBeGreaterThan(15 * 0.75 - 1);
  expect(await playerTime(page)).toBeLessThan(15 * 0.75 + 1);
  await expect(page.getByText(/^\d+\.\d\d \/ 15\.00 s$/)).not.toHaveText('0.00 / 15.00 s');

  // A finger drawn along the slider scrubs: the time follows it.
  const cdp = await context.newCDPSession(page);
  const y = slider.y + slider.height / 2;
  await touchGesture(cdp, [0.2, 0.3, 0.4].map((f) => [{ x: slider.x + slider.width * f, y }]));
  await expect.poll(() => playerTime(page)).toBeLessThan(15 * 0.4 + 1);
  expect(await playerTime(page)).toBeGreaterThan(15 * 0.4 - 1);

  // A tap on Play plays.
  await controls.Play.tap();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await page.getByRole('button', { name: 'Pause' }).tap();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();

  // A pinch and a drag on the shot: the page stays at its size and place, the controls in reach.
  const mid = { x: PHONE.viewport.width / 2, y: PHONE.viewport.height / 3 };
  const spread = [0, 1, 2, 3, 4, 5, 6].map((i) => [{ x: mid.x - 20 - i * 20, y: mid.y }, { x: mid.x + 20 + i * 20, y: mid.y }]);
  await touchGesture(cdp, spread);
  await touchGesture(cdp, [0, 1, 2, 3, 4, 5].map((i) => [{ x: mid.x - i * 20, y: mid.y + i * 30 }]));
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  expect(await pageView(page)).toEqual({ scale: 1, scrollX: 0, scrollY: 0, overflowX: 0, overflowY: 0 });
  await expectInsideWindow(page, 'Play after the pinch', (await controls.Play.boundingBox())!);

  // Turned sideways: the canvas fills the new window, the picture keeps the shot's aspect.
  await page.setViewportSize({ width: 844, height: 390 });
  await expect.poll(async () => (await canvas.boundingBox())!.width).toBe(844);
  const drawn = await canvas.evaluate((c: HTMLCanvasElement) => ({ width: c.width, height: c.height, cssHeight: c.clientHeight }));
  expect(drawn.cssHeight).toBe(390);
  expect(drawn.width / drawn.height, 'canvas backing store aspect = window aspect').toBeCloseTo(844 / 390, 2);
  // Sideways the picture spans the height above the control bar (the bar never covers it, 8 px
  // apart): its width is that height times the shot's aspect.
  const sideways = await drawnPicture(page);
  const barTop = (await page.getByRole('toolbar', { name: 'Player' }).boundingBox())!.y;
  expect(Math.abs(sideways.height - (barTop - 8)), `picture height ${sideways.height} vs the space above the bar ${barTop - 8}`).toBeLessThan(1.5);
  expect(Math.abs(sideways.width - (barTop - 8) * aspect), `picture width ${sideways.width} vs ${(barTop - 8) * aspect}`).toBeLessThan(1.5);
  for (const [name, control] of Object.entries(controls)) await expectInsideWindow(page, `${name} sideways`, (await control.boundingBox())!);
  await page.screenshot({ path: 'test-results/e2e/mobile-player-landscape.png' });
  expect(await page.locator('body').innerText()).not.toMatch(/NaN|undefined/);
  expect(errors).toEqual([]);
  await context.close();
});

test('the editor on a phone says it needs a larger screen, and Play this shot opens the player', async ({ editor, browser }) => {
  const shot = await editor.document();
  const { context, page, errors } = await phone(browser);
  // The phone's own editor: its autosave is empty, so it opens the same default sample shot.
  const phoneEditor = new EditorPage(page);
  await phoneEditor.open();
  expect(await phoneEditor.document()).toEqual(shot);
  const notice = page.getByRole('dialog', { name: 'The editor needs a larger screen' });
  await expect(notice).toBeVisible();
  await page.screenshot({ path: 'test-results/e2e/mobile-editor-notice.png' });
  expect((await pageView(page)).overflowX).toBe(0);

  await notice.getByRole('button', { name: 'Use the editor anyway' }).tap();
  await expect(notice).toHaveCount(0);
  // One column: the viewport spans the window's width and is tall enough to see the scene.
  const viewport = (await phoneEditor.canvas.boundingBox())!;
  expect(viewport.width).toBe(PHONE.viewport.width);
  expect(viewport.height).toBeGreaterThanOrEqual(300);
  await expect(phoneEditor.keyframeList).toBeVisible();
  expect((await phoneEditor.keyframeList.boundingBox())!.height).toBeGreaterThan(0);
  await page.screenshot({ path: 'test-results/e2e/mobile-editor-anyway.png' });

  await page.reload();
  await page.getByRole('button', { name: 'Play this shot' }).tap();
  await page.waitForFunction(() => (window as { __optflowcamPlayer?: unknown }).__optflowcamPlayer !== undefined);
  expect(new URL(page.url()).search).toBe('?player');
  await expect(page.getByRole('toolbar', { name: 'Player' })).toBeVisible();
  await expect(page.getByText('0.00 / 15.00 s', { exact: true })).toBeVisible();
  expect(errors).toEqual([]);
  await context.close();
});

test('the editor in a window of 900 px and more shows no small-screen notice', async ({ editor }) => {
  await editor.page.setViewportSize({ width: 900, height: 700 });
  await expect(editor.canvas).toBeVisible();
  await expect(editor.page.getByRole('dialog', { name: 'The editor needs a larger screen' })).toHaveCount(0);
  await editor.page.setViewportSize({ width: 899, height: 700 });
  await expect(editor.page.getByRole('dialog', { name: 'The editor needs a larger screen' })).toBeVisible();
});
