/**
 * Page object for the editor (e2e). Tests act as a user — roles, names,
 * mouse and keyboard — and read state through the typed test API
 * (window.__optflowcamTest) only to assert.
 */
import { test as base, expect, type Locator, type Page } from '@playwright/test';
import type { CameraDocument, Vec3 } from '../web/headless/model/document';


export class EditorPage {
  readonly canvas: Locator;
  readonly status: Locator;
  readonly timeSlider: Locator;
  readonly keyframeList: Locator;

  constructor(readonly page: Page) {
    this.canvas = page.getByTestId('viewport-canvas');
    this.status = page.getByRole('status');
    this.timeSlider = page.getByRole('slider', { name: 'Time' });
    this.keyframeList = page.getByRole('listbox', { name: 'Keyframes' });
  }

  button(name: string): Locator {
    return this.page.getByRole('button', { name, exact: true });
  }

  /** Opens the editor and waits until it has started (collecting Content-Security-Policy violations from the first script on). */
  async open(): Promise<void> {
    await watchCspViolations(this.page);
    await this.page.goto('/');
    await this.page.waitForFunction(() => window.__optflowcamTest !== undefined);
    await this.page.evaluate(() => window.__optflowcamTest!.ready);
    await expect(this.canvas).toBeVisible();
  }

  document(): Promise<CameraDocument> {
    return this.page.evaluate(() => window.__optflowcamTest!.document());
  }

  async keyframeCount(): Promise<number> {
    return (await this.document()).keyframes.length;
  }

  samples(): Promise<number[]> {
    return this.page.evaluate(() => window.__optflowcamTest!.samples());
  }

  gapCount(): Promise<number> {
    return this.page.evaluate(() => window.__optflowcamTest!.gaps().length);
  }

  playhead(): Promise<number> {
    return this.page.evaluate(() => window.__optflowcamTest!.state().playhead);
  }

  view(): Promise<{ eye: Vec3; target: Vec3 }> {
    return this.page.evaluate(() => window.__optflowcamTest!.view());
  }

  async screenPosition(point: Vec3): Promise<{ x: number; y: number }> {
    const p = await this.page.evaluate((q) => window.__optflowcamTest!.screenPosition(q), point);
    if (!p) throw new Error(`Point ${point.join(', ')} is behind the camera`);
    return p;
  }

  /** Resolves after the page has rendered two more animation frames (UI refresh, then render). */
  async nextFrame(): Promise<void> {
    await this.page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
  }

  options(): Locator {
    return this.keyframeList.getByRole('option');
  }

  /** Deletes every keyframe through the list and the Delete keyframe button. */
  async clearKeyframes(): Promise<void> {
    while ((await this.options().count()) > 0) {
      const before = await this.options().count();
      await this.options().first().click();
      await this.button('Delete keyframe').click();
      await expect(this.options()).toHaveCount(before - 1);
    }
  }

  /** Left-drag on the viewport (orbit) from its centre by (dx, dy) CSS px. */
  async orbit(dx: number, dy: number): Promise<void> {
    const box = (await this.canvas.boundingBox())!;
    const x = box.x + box.width / 2;
    const y = box.y + box.height / 2;
    await this.page.mouse.move(x, y);
    await this.page.mouse.down();
    await this.page.mouse.move(x + dx, y + dy, { steps: 4 });
    await this.page.mouse.up();
  }

  /** Mouse wheel over the viewport centre (positive: zoom out). */
  async wheel(deltaY: number, steps = 1): Promise<void> {
    const box = (await this.canvas.boundingBox())!;
    await this.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    for (let i = 0; i < steps; i++) await this.page.mouse.wheel(0, deltaY);
  }

  /** Counts pixels of the viewport screenshot close to the given colour (RGB), decoded in the page. */
  async countPixels(rgb: Vec3, tolerance = 60): Promise<number> {
    const png = await this.canvas.screenshot();
    return this.page.evaluate(
      async ({ data, rgb, tolerance }) => {
        const blob = await (await fetch(`data:image/png;base64,${data}`)).blob();
        const bitmap = await createImageBitmap(blob);
        const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
        const ctx = canvas.getContext('2d')!;
        ctx.drawImage(bitmap, 0, 0);
        const px = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
        let n = 0;
        for (let i = 0; i < px.length; i += 4) {
          if (Math.abs(px[i]! - rgb[0]) + Math.abs(px[i + 1]! - rgb[1]) + Math.abs(px[i + 2]! - rgb[2]) < tolerance) n++;
        }
        return n;
      },
      { data: png.toString('base64'), rgb, tolerance },
    );
  }
}

const watchedPages = new WeakSet<Page>();

/**
 * Records every `securitypolicyviolation` event of the page's documents in
 * `window.__cspViolations` (read by cspViolations()). Violations inside workers fire on the
 * worker and are not seen here; a blocked decoder worker fails its own test instead.
 */
export async function watchCspViolations(page: Page): Promise<void> {
  if (watchedPages.has(page)) return;
  watchedPages.add(page);
  await page.addInitScript(() => {
    const list: string[] = [];
    Object.defineProperty(window, '__cspViolations', { value: list });
    document.addEventListener('securitypolicyviolation', (e) => list.push(`${e.effectiveDirective} blocked ${e.blockedURI || '(inline)'} at ${e.sourceFile || 'the page'}:${e.lineNumber}`));
  });
}

/** The Content-Security-Policy violations of the current document so far. */
export function cspViolations(page: Page): Promise<string[]> {
  return page.evaluate(() => [...((window as unknown as { __cspViolations?: string[] }).__cspViolations ?? [])]);
}

export const test = base.extend<{ editor: EditorPage }>({
  editor: async ({ page }, use) => {
    const editor = new EditorPage(page);
    await editor.open();
    await use(editor);
    // Every test of the suite runs under the page's Content-Security-Policy without tripping it.
    expect(await cspViolations(page), 'Content-Security-Policy violations').toEqual([]);
  },
});

export { expect };
