/**
 * The editor as a user meets it: navigate, add keyframes from three views, see
 * the blue eye path and red POI path, scrub, play, undo/redo, drag a keyframe
 * with the gizmo, reload with the document intact, and fix the Fig. 4 gap.
 */
import { test, expect, type EditorPage } from './fixtures';
import { eyeOf } from '../web/headless/model/keyframeCamera';
import { triangleGltf } from './io';

const BLUE: [number, number, number] = [0x2f, 0x7d, 0xff];
const RED: [number, number, number] = [0xff, 0x3b, 0x30];

async function addThreeKeyframes(editor: EditorPage): Promise<void> {
  await editor.clearKeyframes();
  await editor.timeSlider.press('Home');
  await expect(editor.timeSlider).toHaveAttribute('aria-valuenow', '0.0000');
  await editor.button('Add keyframe').click();
  await editor.orbit(160, 0);
  await editor.page.keyboard.press('k');
  await editor.orbit(140, -40);
  await editor.wheel(-200, 2);
  await editor.button('Add keyframe').click();
  await expect(editor.options()).toHaveCount(3);
}

test('navigates the view with the mouse', async ({ editor }) => {
  const start = await editor.view();
  await editor.orbit(120, 30);
  const orbited = await editor.view();
  expect(orbited.eye).not.toEqual(start.eye);
  const distance = (v: { eye: number[]; target: number[] }) => Math.hypot(...v.eye.map((e, i) => e - v.target[i]!));
  const before = distance(orbited);
  await editor.wheel(300, 3);
  await expect.poll(async () => distance(await editor.view())).toBeGreaterThan(before * 1.5);
  await editor.wheel(-300, 6);
  await expect.poll(async () => distance(await editor.view())).toBeLessThan(before);
});

test('adds three keyframes from three views and draws blue and red paths', async ({ editor }, testInfo) => {
  await addThreeKeyframes(editor);
  const doc = await editor.document();
  expect(doc.keyframes.map((k) => k.time)).toEqual([0, 2, 4]);
  expect(eyeOf(doc.keyframes[0]!)).not.toEqual(eyeOf(doc.keyframes[1]!));
  await expect(editor.options().nth(2)).toHaveAccessibleName(/Keyframe C at 4.00 s/);
  await expect.poll(async () => (await editor.samples()).length).toBeGreaterThan(13 * 100);
  await editor.button('Frame scene').click();
  await editor.page.screenshot({ path: testInfo.outputPath('three-keyframes.png') });
  await expect.poll(() => editor.countPixels(BLUE)).toBeGreaterThan(50);
  await expect.poll(() => editor.countPixels(RED)).toBeGreaterThan(20);
});

test('scrubs, plays and pauses', async ({ editor }) => {
  const track = editor.page.getByTestId('timeline-track');
  const box = (await track.boundingBox())!;
  await editor.page.mouse.click(box.x + box.width * 0.4, box.y + box.height / 2);
  await expect.poll(async () => Number(await editor.timeSlider.getAttribute('aria-valuenow'))).toBeGreaterThan(1);
  const scrubbed = Number(await editor.timeSlider.getAttribute('aria-valuenow'));
  await editor.timeSlider.press('ArrowRight');
  await expect.poll(async () => Number(await editor.timeSlider.getAttribute('aria-valuenow'))).toBeCloseTo(Math.floor(scrubbed * 30 + 1e-6) / 30 + 1 / 30, 3);

  await editor.button('Play').click();
  await expect(editor.button('Pause')).toBeVisible();
  const t0 = await editor.playhead();
  await expect.poll(() => editor.playhead()).toBeGreaterThan(t0 + 0.2);
  await editor.button('Pause').click();
  await expect(editor.button('Play')).toBeVisible();
  const paused = await editor.playhead();
  await editor.page.keyboard.press('Shift+ArrowRight');
  await expect.poll(() => editor.playhead()).toBeGreaterThan(paused);
});

test('Space plays while the Time slider has the focus (after stepping with the arrow keys)', async ({ editor }) => {
  await editor.timeSlider.focus();
  await editor.timeSlider.press('ArrowRight');
  await expect(editor.timeSlider).toBeFocused();
  await editor.page.keyboard.press('Space');
  await expect(editor.button('Pause')).toBeVisible();
  await editor.page.keyboard.press('Space');
  await expect(editor.button('Play')).toBeVisible();
});

test('the viewport shows a focus ring when reached with Tab', async ({ editor }) => {
  await editor.keyframeList.focus();
  await editor.page.keyboard.press('Tab');
  await expect(editor.canvas).toBeFocused();
  const outline = await editor.canvas.evaluate((canvas) => {
    const style = getComputedStyle(canvas);
    return { style: style.outlineStyle, width: style.outlineWidth };
  });
  expect(outline.style, 'outline style of the focused viewport').not.toBe('none');
  expect(parseFloat(outline.width), 'outline width of the focused viewport (px)').toBeGreaterThan(0);
});

test('the timeline track stays put while the playhead moves past 10 s', async ({ editor }) => {
  const track = editor.page.getByTestId('timeline-track');
  await editor.timeSlider.press('Home');
  await expect(editor.timeSlider).toHaveAttribute('aria-valuenow', '0.0000');
  const atStart = (await track.boundingBox())!;
  await editor.timeSlider.press('End');
  // aria-valuenow is written in the same refresh as the readout beside the track.
  await expect(editor.timeSlider).toHaveAttribute('aria-valuenow', '15.0000');
  const atEnd = (await track.boundingBox())!;
  expect(atEnd.x, 'track left edge at the end vs at 0 s').toBe(atStart.x);
  expect(atEnd.width, 'track width at the end vs at 0 s').toBe(atStart.width);
});

test('undo and redo every change, by button and keyboard', async ({ editor }) => {
  const initial = await editor.keyframeCount();
  await editor.button('Add keyframe').click();
  await expect(editor.options()).toHaveCount(initial + 1);
  await editor.button('Undo').click();
  await expect(editor.options()).toHaveCount(initial);
  await editor.button('Redo').click();
  await expect(editor.options()).toHaveCount(initial + 1);
  await editor.canvas.focus();
  await editor.page.keyboard.press('Control+z');
  await expect(editor.options()).toHaveCount(initial);
  await editor.page.keyboard.press('Control+Shift+z');
  await expect(editor.options()).toHaveCount(initial + 1);
});

test('drags a keyframe eye with the gizmo: live path, one undo entry, Escape cancels', async ({ editor }) => {
  await editor.options().nth(1).click();
  await expect(editor.page.getByRole('heading', { name: 'Keyframe B' })).toBeVisible();
  await editor.nextFrame();
  const before = await editor.document();
  const key = before.keyframes[1]!;
  const samplesBefore = await editor.samples();
  const p = await editor.screenPosition(eyeOf(key));
  const mouse = editor.page.mouse;

  // Escape during a drag restores the keyframe.
  await mouse.move(p.x, p.y);
  await mouse.down();
  await mouse.move(p.x + 40, p.y + 10, { steps: 4 });
  await expect.poll(async () => (await editor.document()).keyframes[1]!.eyeOffset).not.toEqual(key.eyeOffset);
  await editor.page.keyboard.press('Escape');
  await mouse.up();
  await expect.poll(async () => (await editor.document()).keyframes[1]!.eyeOffset).toEqual(key.eyeOffset);

  // A real drag moves the eye and the path follows.
  await mouse.move(p.x, p.y);
  await mouse.down();
  await mouse.move(p.x + 30, p.y, { steps: 3 });
  const live = await editor.samples();
  expect(live).not.toEqual(samplesBefore);
  await mouse.move(p.x + 70, p.y + 20, { steps: 5 });
  await mouse.up();
  const after = await editor.document();
  expect(after.keyframes[1]!.eyeOffset).not.toEqual(key.eyeOffset);
  expect(after.keyframes[1]!.poi).toEqual(key.poi);
  expect(await editor.samples()).not.toEqual(samplesBefore);
  await expect(editor.status).toContainText(/Keyframe|Move|Ready|Orbit/);

  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes[1]!.eyeOffset).toEqual(key.eyeOffset);
});

test('validates numeric edits inline', async ({ editor }) => {
  await editor.options().first().click();
  const fov = editor.page.getByRole('textbox', { name: 'FOV', exact: true });
  await fov.fill('-5');
  await fov.press('Enter');
  await expect(editor.page.locator('#inspector-fov-error')).toBeVisible();
  await expect(editor.page.locator('#inspector-fov-error')).toContainText(/fov|field of view|FOV/i);
  await fov.fill('42');
  await fov.press('Enter');
  await expect(editor.page.locator('#inspector-fov-error')).toBeHidden();
  await expect.poll(async () => (await editor.document()).keyframes[0]!.fov).toBe(42);
});

test('reload restores the document exactly', async ({ editor }) => {
  await editor.orbit(90, 0);
  await editor.button('Add keyframe').click();
  await expect(editor.options()).toHaveCount(6);
  await editor.page.getByRole('combobox', { name: 'Interpolation' }).selectOption('transformation');
  const saved = await editor.document();
  await editor.page.reload();
  await editor.page.waitForFunction(() => window.__optflowcamTest !== undefined);
  await editor.page.evaluate(() => window.__optflowcamTest!.ready);
  expect(await editor.document()).toEqual(saved);
  await expect(editor.options()).toHaveCount(6);
  await expect(editor.page.getByRole('combobox', { name: 'Interpolation' })).toHaveValue('transformation');
});

test('loads the Fig. 4 sample and fixes its gap as one undoable step', async ({ editor }, testInfo) => {
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption('fig4-gap');
  await editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' }).click();
  await expect.poll(() => editor.gapCount()).toBeGreaterThan(0);
  const keysBefore = await editor.keyframeCount();
  await editor.page.screenshot({ path: testInfo.outputPath('fig4-gap.png') });
  await editor.button('Fix gaps').click();
  await expect.poll(() => editor.gapCount()).toBe(0);
  await expect(editor.status).toContainText(/inserted \d+ keyframe/);
  await expect(editor.status).toContainText('Undo removes');
  const doc = await editor.document();
  expect(doc.keyframes.length).toBeGreaterThan(keysBefore);
  expect(doc.keyframes.some((k) => k.origin === 'inserted')).toBe(true);
  await expect(editor.options().filter({ hasText: /^a/ })).toHaveCount(1);
  await editor.page.screenshot({ path: testInfo.outputPath('fig4-fixed.png') });
  await editor.button('Undo').click();
  await expect.poll(() => editor.keyframeCount()).toBe(keysBefore);
  await expect.poll(() => editor.gapCount()).toBeGreaterThan(0);
});

test('reviews each inserted keyframe: keep one, remove another and see its gap return', async ({ editor }, testInfo) => {
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption('fig4-gap');
  await editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' }).click();
  await expect.poll(() => editor.gapCount()).toBeGreaterThan(0);
  await editor.button('Fix gaps').click();
  await expect.poll(() => editor.gapCount()).toBe(0);
  const inserted = editor.page.getByRole('list', { name: 'Inserted keyframes' });
  await expect(inserted.getByRole('listitem')).toHaveCount((await editor.document()).keyframes.filter((k) => k.origin === 'inserted').length);
  // Each insertion says why it is there.
  await expect(inserted.getByRole('listitem').first()).toContainText(/the gap at \d+\.\d+ s/);
  await editor.page.screenshot({ path: testInfo.outputPath('inserted-review.png') });
  await editor.button('Keep inserted keyframe a').click();
  await expect(editor.button('Keep inserted keyframe a')).toHaveCount(0);
  await expect(editor.button('Remove inserted keyframe a')).toBeVisible();
  const before = (await editor.document()).keyframes.length;
  await editor.button('Remove inserted keyframe a').click();
  await expect.poll(async () => (await editor.document()).keyframes.length).toBe(before - 1);
  await expect.poll(() => editor.gapCount()).toBeGreaterThan(0);
  await expect(editor.status).toContainText('Removed inserted keyframe a');
  await editor.button('Undo').click();
  await expect.poll(() => editor.gapCount()).toBe(0);
});

test('marks where the eye path passes through scene geometry (gallery, as in the paper\'s Fig. 7)', async ({ editor }, testInfo) => {
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption('gallery');
  await editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' }).click();
  const items = editor.page.getByRole('list', { name: 'Collisions with the scene' }).getByRole('button');
  await expect(items.first()).toContainText(/Eye passes through the scene \d+\.\d+ s/);
  await editor.page.screenshot({ path: testInfo.outputPath('gallery-collision.png') });
  await items.first().click();
  const playhead = (await editor.page.evaluate(() => window.__optflowcamTest!.state())).playhead;
  expect(playhead).toBeGreaterThan(0);
  // A path that stays in the open has none: the tabletop default.
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption('tabletop');
  await editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' }).click();
  await expect(items).toHaveCount(0);
});

test('camera view and keyboard help', async ({ editor }, testInfo) => {
  const toggle = editor.button('Camera view');
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  await expect(editor.page.getByTestId('camera-view-inset')).toBeVisible();
  await editor.page.screenshot({ path: testInfo.outputPath('camera-view.png') });
  await editor.canvas.focus();
  await editor.page.keyboard.press('?');
  const help = editor.page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(help).toBeVisible();
  await expect(help).toContainText('Add keyframe');
  await editor.page.keyboard.press('Escape');
  await expect(help).toBeHidden();
});

test('opens a glTF file; a broken file leaves the scene untouched', async ({ editor }) => {
  const chooser = editor.page.locator('input[type="file"]');
  await chooser.setInputFiles({ name: 'broken.glb', mimeType: 'model/gltf-binary', buffer: Buffer.from('definitely not a glb') });
  await expect(editor.status).toContainText('Could not open the scene');
  expect((await editor.document()).scene).toEqual({ kind: 'sample', id: 'tabletop' });

  const keys = await editor.keyframeCount();
  await chooser.setInputFiles({ name: 'triangle.gltf', mimeType: 'model/gltf+json', buffer: triangleGltf() });
  await expect(editor.status).toContainText('Opened "triangle.gltf"');
  const scene = (await editor.document()).scene;
  expect(scene.kind).toBe('file');
  if (scene.kind === 'file') {
    expect(scene.name).toBe('triangle.gltf');
    expect(scene.sha256).toMatch(/^[0-9a-f]{64}$/);
  }
  expect(await editor.keyframeCount()).toBe(keys);
  await expect(editor.page.getByRole('combobox', { name: 'Scene' })).toHaveValue('__current-file__');
});

test.describe('failures are explained in the page', () => {
  test('a corrupt autosave is set aside and the user is told', async ({ page }) => {
    await page.addInitScript(() => {
      if (!sessionStorage.getItem('seeded')) {
        localStorage.setItem('optflowcam.autosave.v1', '{ this is not json');
        sessionStorage.setItem('seeded', '1');
      }
    });
    await page.goto('/');
    await page.waitForFunction(() => window.__optflowcamTest !== undefined);
    await page.evaluate(() => window.__optflowcamTest!.ready);
    await expect(page.getByRole('status')).toContainText('kept aside');
    const backups = await page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('optflowcam.autosave.backup')));
    expect(backups.length).toBe(1);
  });

  test('a core that fails to load leaves a working editor with a clear banner', async ({ page }) => {
    await page.route('**/*.wasm', (route) => route.abort());
    await page.goto('/');
    await page.waitForFunction(() => window.__optflowcamTest !== undefined);
    await page.evaluate(() => window.__optflowcamTest!.ready);
    await expect(page.getByRole('alert')).toContainText('interpolation core (WebAssembly) failed to load');
    await expect(page.getByRole('button', { name: 'Add keyframe', exact: true })).toBeEnabled();
  });
});

test('the viewport navigates with the keyboard: arrows orbit, Shift+arrows pan, + and − zoom', async ({ editor }) => {
  await editor.options().nth(1).click();
  await expect(editor.options().nth(1)).toHaveAttribute('aria-selected', 'true');
  await editor.canvas.focus();
  const distance = (v: { eye: number[]; target: number[] }) => Math.hypot(...v.eye.map((e, i) => e - v.target[i]!));
  const start = await editor.view();

  await editor.page.keyboard.press('ArrowLeft');
  const orbited = await editor.view();
  expect(orbited.target, 'an orbit keeps the target').toEqual(start.target);
  expect(orbited.eye, 'an orbit moves the eye').not.toEqual(start.eye);
  expect(Math.abs(distance(orbited) / distance(start) - 1), 'an orbit keeps the distance (relative change)').toBeLessThan(1e-9);
  await expect(editor.options().nth(1), 'the arrows do not step keyframes while the viewport has the focus').toHaveAttribute('aria-selected', 'true');

  const timeBefore = await editor.timeSlider.getAttribute('aria-valuenow');
  await editor.page.keyboard.press('Shift+ArrowUp');
  const panned = await editor.view();
  expect(panned.target, 'a pan moves the target').not.toEqual(orbited.target);
  const offset = (v: { eye: number[]; target: number[] }) => v.eye.map((e, i) => e - v.target[i]!);
  offset(panned).forEach((c, i) => expect(c, `a pan keeps the eye offset (component ${i})`).toBeCloseTo(offset(orbited)[i]!, 9));
  await expect(editor.timeSlider, 'Shift+arrows do not step frames while the viewport has the focus').toHaveAttribute('aria-valuenow', timeBefore!);

  await editor.page.keyboard.press('+');
  const zoomedIn = await editor.view();
  expect(distance(zoomedIn), 'the distance after + (zoom in)').toBeLessThan(distance(panned) * 0.95);
  await editor.page.keyboard.press('-');
  await editor.page.keyboard.press('-');
  const zoomedOut = await editor.view();
  expect(distance(zoomedOut), 'the distance after − twice (zoom out)').toBeGreaterThan(distance(zoomedIn) * 1.3);

  await editor.page.keyboard.press('?');
  const help = editor.page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(help).toContainText('Orbit (while the viewport has the focus)');
  await expect(help).toContainText('Ctrl+Y');
  await editor.page.keyboard.press('Escape');
});

test('selects a keyframe by clicking its glyph in the scene, and steps with the arrow keys', async ({ editor }) => {
  await editor.page.getByRole('button', { name: 'Select keyframe B in the scene' }).click();
  await expect(editor.options().nth(1)).toHaveAttribute('aria-selected', 'true');
  // The arrows step keyframes from anywhere but the viewport (which orbits with them, next test).
  await editor.keyframeList.focus();
  await editor.page.keyboard.press('ArrowRight');
  await expect(editor.options().nth(2)).toHaveAttribute('aria-selected', 'true');
  await editor.page.keyboard.press('ArrowLeft');
  await expect(editor.options().nth(1)).toHaveAttribute('aria-selected', 'true');
  const keys = await editor.keyframeCount();
  await editor.page.keyboard.press('Delete');
  await expect(editor.options()).toHaveCount(keys - 1);
});

test('a keyframe that makes the path flip says so: the status names the new gaps, Fix gaps and Undo', async ({ editor }) => {
  // The Tabletop's own path has no gap; a keyframe from the start view, appended at its end, makes two.
  expect(await editor.gapCount()).toBe(0);
  await editor.button('Add keyframe').click();
  await expect.poll(() => editor.gapCount()).toBe(2);
  await expect(editor.status).toHaveText('Added keyframe F at 17.00 s. It makes 2 gaps (sudden flips of the view): Fix gaps repairs them, or Undo.');
  await editor.button('Undo').click();
  await expect.poll(() => editor.gapCount()).toBe(0);
});

test('Go to keyframe and Set to current view', async ({ editor }) => {
  await editor.options().first().click();
  const a = (await editor.document()).keyframes[0]!;
  await editor.orbit(100, 20);
  await editor.button('Go to keyframe').click();
  await expect.poll(async () => (await editor.view()).eye.map((v, i) => Math.abs(v - eyeOf(a)[i]!)).every((d) => d < 1e-9)).toBe(true);
  await editor.orbit(-150, 0);
  const moved = (await editor.view()).eye;
  await editor.button('Set to current view').click();
  await expect.poll(async () => eyeOf((await editor.document()).keyframes[0]!).map((v, i) => Math.abs(v - moved[i]!)).every((d) => d < 1e-12)).toBe(true);
  await editor.button('Undo').click();
  await expect.poll(async () => (await editor.document()).keyframes[0]!).toEqual(a);
});

test('opens a glTF file dropped on the viewport', async ({ editor }) => {
  const positions = Buffer.from(new Float32Array([0, 0, 0, 2, 0, 0, 0, 2, 0]).buffer).toString('base64');
  await editor.page.evaluate((b64) => {
    const gltf = {
      asset: { version: '2.0' }, scene: 0, scenes: [{ nodes: [0] }], nodes: [{ mesh: 0 }],
      meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
      accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [2, 2, 0] }],
      bufferViews: [{ buffer: 0, byteLength: 36 }],
      buffers: [{ byteLength: 36, uri: `data:application/octet-stream;base64,${b64}` }],
    };
    const transfer = new DataTransfer();
    transfer.items.add(new File([JSON.stringify(gltf)], 'dropped.gltf', { type: 'model/gltf+json' }));
    const target = document.querySelector('[data-testid="viewport-canvas"]')!;
    target.dispatchEvent(new DragEvent('dragover', { dataTransfer: transfer, bubbles: true, cancelable: true }));
    target.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, positions);
  await expect(editor.status).toContainText('Opened "dropped.gltf"');
  await expect.poll(async () => (await editor.document()).scene).toMatchObject({ kind: 'file', name: 'dropped.gltf' });
});

test('Pick POI: a clear mode, Escape cancels, a click on a surface sets the POI', async ({ editor }) => {
  await editor.options().first().click();
  const before = (await editor.document()).keyframes[0]!.poi;
  const pick = editor.button('Pick POI');
  await pick.click();
  await expect(pick).toHaveAttribute('aria-pressed', 'true');
  await expect(editor.page.getByText('Click a surface to set the POI · Esc cancels', { exact: true })).toBeVisible();
  await editor.page.keyboard.press('Escape');
  await expect(pick).toHaveAttribute('aria-pressed', 'false');
  expect((await editor.document()).keyframes[0]!.poi).toEqual(before);

  await pick.click();
  // The table top fills the lower middle of the default view.
  const box = (await editor.canvas.boundingBox())!;
  await editor.page.mouse.click(box.x + box.width * 0.5, box.y + box.height * 0.8);
  await expect(editor.status).toContainText('set to the picked surface point');
  await expect(pick).toHaveAttribute('aria-pressed', 'false');
  expect((await editor.document()).keyframes[0]!.poi).not.toEqual(before);
});
