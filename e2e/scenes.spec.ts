/**
 * Sample scenes and extreme-scale rendering, as a user meets them (issue 4):
 * every sample loads from the "Scene" select and renders a picture; the
 * camera view of Deep zoom (1e−12) and Solar system (1e17 m) shows its
 * target at the first, middle and last frames, identically on every render;
 * "Open scene…" opens a glTF file, and a corrupt one changes nothing.
 *
 * Pixels are read from PNG screenshots (decoded here with fflate). Screenshots
 * are kept under test-results/ for a person to look at.
 */
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test as base, type Locator, type Page, type TestInfo } from '@playwright/test';
import { cspViolations, EditorPage, expect } from './fixtures';
import { differingPixels, l1, screenshotImage, SPACE, stats, type Image, type PixelStats, type Rgb } from './pixels';
import type { CameraDocument } from '../web/headless/model/document';

const HERE = dirname(fileURLToPath(import.meta.url));
const ROOT = join(HERE, '..');
const FIXTURES = join(HERE, 'fixtures');

interface SceneListing { id: string; name: string }
const SCENES = JSON.parse(readFileSync(join(ROOT, 'public/scenes/index.json'), 'utf8')) as SceneListing[];
const manifestDocument = (id: string) => (JSON.parse(readFileSync(join(ROOT, `public/scenes/${id}.json`), 'utf8')) as { document: CameraDocument }).document;

// ---------------------------------------------------------------- driving the editor

const test = base.extend<{ pageErrors: string[]; app: EditorPage }>({
  pageErrors: async ({ page }, use) => {
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
    });
    await use(errors);
  },
  app: async ({ page, pageErrors }, use) => {
    expect(pageErrors).toEqual([]);
    const app = new EditorPage(page);
    await app.open();
    // A dev-server full reload (someone editing web/ during the run) loses the editor's state.
    let reloads = 0;
    page.on('framenavigated', (frame) => {
      if (frame === page.mainFrame()) reloads++;
    });
    await use(app);
    expect(await cspViolations(app.page), 'Content-Security-Policy violations').toEqual([]);
    if (reloads > 0) console.log(`NOTE: the page navigated ${reloads}× during "${test.info().title}" (a vite full reload, or a URL change); a lost editor state may come from that.`);
  },
});

const sceneSelect = (page: Page) => page.getByRole('combobox', { name: 'Scene' });

/** Picks a sample in the "Scene" select and accepts the in-page "Load sample path" dialog when the UI asks. */
async function loadSample(app: EditorPage, scene: SceneListing): Promise<void> {
  const { page } = app;
  const current = (await app.document()).scene;
  if (current.kind === 'sample' && current.id === scene.id) {
    // Re-selecting the shown scene is not a change; go through another scene so this one really loads.
    await loadSample(app, SCENES.find((s) => s.id !== scene.id)!);
  }
  await sceneSelect(page).selectOption(scene.id);
  const confirm = page.getByRole('dialog').getByRole('button', { name: 'Load sample path' });
  const isLoaded = async () => {
    const s = (await app.document()).scene;
    return s.kind === 'sample' && s.id === scene.id;
  };
  await expect.poll(async () => (await confirm.isVisible()) || (await isLoaded())).toBe(true);
  if (await confirm.isVisible()) await confirm.click();
  await expect(app.status).toContainText(`Loaded ${scene.name} with its`);
  const doc = await app.document();
  expect(doc.scene).toEqual({ kind: 'sample', id: scene.id });
  expect(doc.keyframes).toEqual(manifestDocument(scene.id).keyframes);
  await app.nextFrame();
}

/** Screenshots are kept here (not in Playwright's outputDir, which every run of any spec empties). */
const SHOTS = join(ROOT, 'test-results', 'scenes');

function shoot(target: Page | Locator, name: string, clip?: { x: number; y: number; width: number; height: number }): Promise<{ png: Buffer; image: Image }> {
  return screenshotImage(target, join(SHOTS, `${name}.png`), clip);
}

function logStats(testInfo: TestInfo, name: string, s: PixelStats): void {
  const line = `${name}: ${JSON.stringify(s, (_k, v) => (typeof v === 'number' && !Number.isInteger(v) ? Number(v.toFixed(4)) : v))}`;
  console.log(line);
  testInfo.annotations.push({ type: 'pixels', description: line });
}

// ---------------------------------------------------------------- 1. every sample renders

for (const scene of SCENES) {
  test(`sample scene "${scene.name}" loads from the Scene select and renders`, async ({ app, pageErrors }, testInfo) => {
    await loadSample(app, scene);
    await expect(sceneSelect(app.page)).toHaveValue(scene.id);
    const { image } = await shoot(app.canvas, `scene-${scene.id}`);
    const s = stats(image);
    logStats(testInfo, scene.id, s);
    // Measured (1280×720 page, SwiftShader): 147 (solar) … >1100 colours; drawn share 0.0046 (solar: stars and
    // glyphs on black) and ≥ 0.42 elsewhere. A blank canvas has 1 colour and share 0.
    expect(s.distinctColours).toBeGreaterThan(60);
    // The star field opens 6 AU from a star: a sparse picture like solar's (e2e/starField.spec.ts checks it closely).
    expect(s.nonDominantShare).toBeGreaterThan(scene.id === 'solar' || scene.id === 'star-field' ? 0.002 : 0.2);
    expect(pageErrors).toEqual([]);
  });
}

// ---------------------------------------------------------------- 2. extreme-scale camera view

const pixel = (im: Image, x: number, y: number): Rgb => {
  const i = 4 * (y * im.width + x);
  return [im.rgba[i]!, im.rgba[i + 1]!, im.rgba[i + 2]!];
};
function pixelsWhere(im: Image, keep: (c: Rgb, x: number, y: number) => boolean): { x: number; y: number }[] {
  const out: { x: number; y: number }[] = [];
  for (let y = 0; y < im.height; y++) for (let x = 0; x < im.width; x++) if (keep(pixel(im, x, y), x, y)) out.push({ x, y });
  return out;
}
/** The Sun's glow (0xffe2b0, tone-mapped): warm; the star field is neutral grey-white. */
const isWarm = ([r, , b]: Rgb) => r >= 120 && r - b >= 40;
/** The planet's glow (0xa8c8ff), faint at 1.6e11 m: bluer than the background (b − r = 9) and brighter. */
const isBluish = ([r, , b]: Rgb) => b >= 80 && b - r >= 14;

/**
 * Checks that the camera-view picture shows the scene's target at one frame of the default path.
 * Thresholds come from the screenshots (inset 237 × 132 px): see the measured values in each branch.
 */
function expectTarget(id: string, label: string, im: Image, s: PixelStats): void {
  const cx = (im.width - 1) / 2, cy = (im.height - 1) / 2;
  if (id === 'deep-zoom') {
    // The bubble of the current level fills the centre (measured centre L1 from space ≥ 390; drawn share
    // 0.32 / 0.37 / 0.62; 210–271 colours); at the deep end the parent's surface is the backdrop.
    expect(l1(s.centre, SPACE), `${label}: centre ${s.centre} is empty space`).toBeGreaterThan(200);
    expect(s.nonDominantShare).toBeGreaterThan(0.2);
    expect(s.distinctColours).toBeGreaterThan(100);
    return;
  }
  if (label === 'first') {
    // Key A looks at the Sun from 3.9 pc: its constant-size glow is a ~2 px white point exactly at the centre.
    const near = pixelsWhere(im, (c, x, y) => Math.max(...c) >= 200 && Math.hypot(x - cx, y - cy) <= 3);
    expect(near.length, 'first: no Sun at the centre of the camera view').toBeGreaterThan(0);
  } else if (label === 'middle') {
    // Half-way from the Sun (key B) to the planet (key C): the Sun's corona, 16 warm px measured.
    expect(pixelsWhere(im, isWarm).length, 'middle: no Sun glow in the camera view').toBeGreaterThanOrEqual(4);
  } else {
    // Key D looks at the midpoint of Sun and planet: the Sun (1 warm px measured) on one side of the
    // centre, the planet (2×2 faint blue px measured at 0.72× the Sun's offset) on the other.
    const sun = pixelsWhere(im, isWarm);
    expect(sun.length, 'last: no Sun in the camera view').toBeGreaterThan(0);
    const sx = sun[0]!.x - cx, sy = sun[0]!.y - cy;
    const r = Math.hypot(sx, sy);
    const planet = pixelsWhere(im, (c, x, y) => {
      const [px, py] = [x - cx, y - cy];
      const along = -(px * sx + py * sy) / r; // distance along the ray away from the Sun
      const across = Math.abs(px * sy - py * sx) / r;
      return isBluish(c) && along > 0.3 * r && along < 1.5 * r && across <= 3;
    });
    expect(planet.length, 'last: no planet opposite the Sun in the camera view').toBeGreaterThan(0);
  }
}

async function insetClip(app: EditorPage) {
  const inset = app.page.getByTestId('camera-view-inset');
  await expect(inset).toBeVisible();
  const box = (await inset.boundingBox())!;
  // Inside the 1 px frame border.
  return { x: box.x + 2, y: box.y + 2, width: box.width - 4, height: box.height - 4 };
}

async function expectPlayheadAtFrame(app: EditorPage, frame: number, fps: number): Promise<void> {
  await expect.poll(async () => Math.round((await app.playhead()) * fps)).toBe(frame);
  expect(Math.abs((await app.playhead()) * fps - frame)).toBeLessThan(1e-6);
}

for (const id of ['deep-zoom', 'solar']) {
  const scene = SCENES.find((s) => s.id === id)!;
  test(`${scene.name}: the camera view shows the target at the first, middle and last frames, without flicker`, async ({ app, pageErrors }, testInfo) => {
    test.slow(); // SwiftShader renders both views of these scenes slowly on a shared machine.
    await loadSample(app, scene);
    const doc = await app.document();
    const fps = doc.settings.fps;
    const lastFrame = Math.round(doc.keyframes.at(-1)!.time * fps);
    const middleFrame = Math.round(lastFrame / 2);

    const toggle = app.button('Camera view');
    await toggle.click();
    await expect(toggle).toHaveAttribute('aria-pressed', 'true');
    const clip = await insetClip(app);

    const steps: { label: string; frame: number; go: () => Promise<void> }[] = [
      { label: 'first', frame: 0, go: () => app.button('Go to start').click() },
      {
        label: 'middle', frame: middleFrame, go: async () => {
          await app.timeSlider.press('Home');
          for (let i = 0; i < Math.floor(middleFrame / fps); i++) await app.timeSlider.press('PageUp');
          for (let i = 0; i < middleFrame % fps; i++) await app.timeSlider.press('ArrowRight');
        },
      },
      { label: 'last', frame: lastFrame, go: () => app.button('Go to end').click() },
    ];
    for (const step of steps) {
      await step.go();
      await expectPlayheadAtFrame(app, step.frame, fps);
      await app.nextFrame();
      const first = await shoot(app.page, `${id}-camera-${step.label}-frame${step.frame}`, clip);
      const s = stats(first.image);
      logStats(testInfo, `${id} ${step.label} (frame ${step.frame})`, s);
      expectTarget(id, step.label, first.image, s);

      // Render the same frame again after showing a neighbouring one.
      await app.timeSlider.press(step.frame === lastFrame ? 'ArrowLeft' : 'ArrowRight');
      await expectPlayheadAtFrame(app, step.frame + (step.frame === lastFrame ? -1 : 1), fps);
      await app.nextFrame();
      await app.timeSlider.press(step.frame === lastFrame ? 'ArrowRight' : 'ArrowLeft');
      await expectPlayheadAtFrame(app, step.frame, fps);
      await app.nextFrame();
      const again = await shoot(app.page, `${id}-camera-${step.label}-frame${step.frame}-again`, clip);
      const changed = differingPixels(first.image, again.image);
      expect(again.png.equals(first.png), `${id} ${step.label} (frame ${step.frame}): ${changed} pixels differ between two renders`).toBe(true);
    }
    expect(pageErrors).toEqual([]);
  });
}

// ---------------------------------------------------------------- 3. the user's own glTF

/** Chooses a file through the "Open scene…" button's file chooser, as a user does. */
async function openSceneFile(app: EditorPage, file: string): Promise<void> {
  const chooser = app.page.waitForEvent('filechooser');
  await app.button('Open scene…').click();
  await (await chooser).setFiles(join(FIXTURES, file));
}

test('Open scene… opens a glTF file; a corrupt file changes neither the scene nor the document', async ({ app, pageErrors }, testInfo) => {
  const select = sceneSelect(app.page);
  await app.nextFrame();
  const original = await app.document();
  const tabletop = await shoot(app.canvas, 'open-0-tabletop');

  await openSceneFile(app, 'corrupt.glb');
  await expect(app.status).toContainText('Could not open the scene');
  await expect(app.status).toContainText('corrupt.glb');
  await expect(app.status).toContainText('The current scene is unchanged');
  expect(await app.document()).toEqual(original);
  await expect(select).toHaveValue('tabletop');
  await app.nextFrame();
  const afterCorrupt = await shoot(app.canvas, 'open-1-after-corrupt');
  expect(differingPixels(tabletop.image, afterCorrupt.image), 'the scene changed after a corrupt file').toBe(0);

  await openSceneFile(app, 'orange-cube.glb');
  await expect(app.status).toContainText('Opened "orange-cube.glb"');
  const bytes = readFileSync(join(FIXTURES, 'orange-cube.glb'));
  const opened = await app.document();
  expect(opened.scene).toEqual({ kind: 'file', name: 'orange-cube.glb', sha256: createHash('sha256').update(bytes).digest('hex') });
  expect(opened.keyframes).toEqual(original.keyframes);
  expect(opened.settings).toEqual(original.settings);
  await expect(select).toHaveValue('__current-file__');
  await app.nextFrame();
  const cube = await shoot(app.canvas, 'open-2-cube');
  const s = stats(cube.image);
  logStats(testInfo, 'cube', s);
  // The view frames the cube: 68 % of the pixels changed, centre (202, 133, 50) orange, measured.
  expect(differingPixels(tabletop.image, cube.image) / (cube.image.width * cube.image.height)).toBeGreaterThan(0.3);
  const [r, g, b] = s.centre;
  expect(r > 150 && r - b > 100 && g < r, `centre ${s.centre} is not the orange cube`).toBe(true);

  await openSceneFile(app, 'corrupt.glb');
  await expect(app.status).toContainText('Could not open the scene');
  expect(await app.document()).toEqual(opened);
  await expect(select).toHaveValue('__current-file__');
  await app.nextFrame();
  const cubeAfterCorrupt = await shoot(app.canvas, 'open-3-cube-after-corrupt');
  expect(differingPixels(cube.image, cubeAfterCorrupt.image), 'the opened file scene changed after a corrupt file').toBe(0);
  expect(pageErrors).toEqual([]);
});
