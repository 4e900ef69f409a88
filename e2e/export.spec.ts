/**
 * Export, import and share as a user does them: Export JSON → Import JSON round trip,
 * invalid files rejected with the field named, glTF checked by the Khronos validator,
 * baked CSV/JSON and Gaia Sky files with one row per frame, share links opened in a fresh
 * browser, next to autosaved work (confirm first), and damaged or hostile.
 */
import validator from 'gltf-validator';
import { test, expect, EditorPage } from './fixtures';
import { parseBakedCsv, parseBakedJson } from '../web/headless/export/baked';
import { parseGsc } from '../web/headless/export/gsc';
import { encodeShareFragment } from '../web/headless/export/share';
import { E2E_ORIGIN } from './origin';
import { download, freshEditor, importJson, openAt } from './io';
import { eyeOf, type CameraDocument } from '../web/headless/model/document';

/** Frames the exporters write: floor(duration·fps) + 1 (web/headless/export frameTimes, same tolerance). */
function expectedFrames(doc: CameraDocument): number {
  const keys = doc.keyframes;
  return Math.floor((keys[keys.length - 1]!.time - keys[0]!.time) * doc.settings.fps + 1e-9) + 1;
}

/** The JSON chunk of a .glb (12-byte header, then chunk length, type, data). */
function glbJson(bytes: Buffer): { cameras?: unknown[]; nodes: { camera?: number; children?: number[] }[]; animations?: { channels: unknown[] }[] } {
  expect(bytes.toString('latin1', 0, 4)).toBe('glTF');
  const length = bytes.readUInt32LE(12);
  return JSON.parse(bytes.toString('utf8', 20, 20 + length));
}

async function expectValidGlb(bytes: Buffer): Promise<void> {
  const report = await validator.validateBytes(new Uint8Array(bytes));
  expect(report.issues.numErrors, JSON.stringify(report.issues.messages.slice(0, 5))).toBe(0);
  const json = glbJson(bytes);
  expect(json.cameras).toHaveLength(1);
  expect(json.nodes.some((n) => n.camera === 0)).toBe(true);
  expect(json.animations?.[0]?.channels).toHaveLength(3);
}

/** Adds a keyframe after the last one so the document differs from the sample's default. */
async function editDocument(editor: EditorPage): Promise<CameraDocument> {
  const before = await editor.keyframeCount();
  await editor.timeSlider.press('End');
  await editor.orbit(90, -20);
  await editor.button('Add keyframe').click();
  await expect(editor.options()).toHaveCount(before + 1);
  return editor.document();
}

test('Export JSON, then Import JSON restores the same document as one undo step', async ({ editor }) => {
  const original = await editor.document();
  const file = await download(editor.page, editor.button('Export JSON'));
  expect(file.name).toBe('tabletop-camera.json');
  const text = file.bytes.toString('utf8');
  expect(text).toContain('\n  "keyframes": [');
  expect(JSON.parse(text)).toEqual(original);

  const edited = await editDocument(editor);
  expect(edited).not.toEqual(original);
  await importJson(editor, file.name, text);
  await expect(editor.status).toContainText('Imported "tabletop-camera.json"');
  await expect.poll(() => editor.document()).toEqual(original);
  await editor.button('Undo').click();
  await expect.poll(() => editor.document()).toEqual(edited);
});

test('Import JSON rejects malformed JSON and invalid documents, naming the field; the document stays', async ({ editor }, testInfo) => {
  const original = await editor.document();
  await importJson(editor, 'broken.json', '{"format": "optflowcam-document", ');
  await expect(editor.status).toContainText('"broken.json" is not valid JSON');
  await expect(editor.status).toHaveAttribute('data-tone', 'error');
  const malformed = editor.page.getByRole('dialog', { name: 'Cannot import "broken.json"' });
  await expect(malformed).toContainText('Not valid JSON');
  await malformed.getByRole('button', { name: 'Close' }).click();
  await expect(malformed).toBeHidden();
  expect(await editor.document()).toEqual(original);

  const invalid = structuredClone(original) as unknown as { keyframes: { fov: unknown }[]; settings: { fps: unknown } };
  invalid.keyframes[1]!.fov = 500;
  invalid.settings.fps = 'fast';
  await importJson(editor, 'invalid.json', JSON.stringify(invalid));
  await expect(editor.status).toContainText('"invalid.json" is not a valid camera document');
  await expect(editor.status).toContainText('keyframes[1].fov');
  await expect(editor.status).toContainText('settings.fps');
  const problems = editor.page.getByRole('dialog', { name: 'Cannot import "invalid.json"' }).getByRole('list', { name: 'Problems' });
  await expect(problems.getByRole('listitem').filter({ hasText: /^keyframes\[1\]\.fov: / })).toHaveCount(1);
  await expect(problems.getByRole('listitem').filter({ hasText: /^settings\.fps: / })).toHaveCount(1);
  await editor.page.screenshot({ path: testInfo.outputPath('import-problems.png') });
  await editor.page.keyboard.press('Escape');
  await expect(problems).toBeHidden();
  expect(await editor.document()).toEqual(original);
});

test('a dropped .json for another sample scene offers to switch to it', async ({ editor }) => {
  const original = await editor.document();
  const forGallery = { ...original, scene: { kind: 'sample', id: 'gallery' } };
  const transfer = await editor.page.evaluateHandle((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'gallery-camera.json', { type: 'application/json' }));
    return dt;
  }, JSON.stringify(forGallery));
  const viewport = editor.page.getByRole('main', { name: 'Viewport' });
  await viewport.locator('.viewport').dispatchEvent('drop', { dataTransfer: transfer });
  const confirm = editor.page.getByRole('dialog', { name: 'This document is for the Gallery scene' });
  await expect(confirm).toBeVisible();
  await confirm.getByRole('button', { name: 'Switch to Gallery' }).click();
  await expect.poll(() => editor.document()).toEqual(forGallery);
  await expect(editor.page.getByRole('combobox', { name: 'Scene' })).toHaveValue('gallery');
  await expect(editor.status).toContainText('in Gallery');
});

test('Export glTF downloads a .glb that passes the Khronos validator, with a camera and its animation', async ({ editor }) => {
  const file = await download(editor.page, editor.button('Export glTF'));
  expect(file.name).toBe('tabletop-camera.glb');
  await expectValidGlb(file.bytes);
  await expect(editor.status).toContainText(`Exported tabletop-camera.glb: ${expectedFrames(await editor.document())} frames at 30 fps`);
});

test('the export dialog writes baked CSV, baked JSON and Gaia Sky paths with one row per frame', async ({ editor }, testInfo) => {
  const doc = await editor.document();
  const frames = expectedFrames(doc);
  const fps = doc.settings.fps;
  const dialog = editor.page.getByRole('dialog', { name: 'Export camera path' });

  await editor.button('Export…').click();
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText(`${frames} frames at ${fps} fps`);
  await expect(dialog.getByRole('radio', { name: /glTF binary/ })).toBeChecked();
  await expect(dialog.getByRole('checkbox', { name: 'Origin shift' })).toBeHidden(); // tabletop fits float32
  await editor.page.screenshot({ path: testInfo.outputPath('export-dialog.png') });

  await dialog.getByRole('radio', { name: /Baked cameras, CSV/ }).check();
  await expect(dialog).toContainText('tabletop-camera.csv');
  const csv = await download(editor.page, dialog.getByRole('button', { name: 'Download' }));
  await expect(dialog).toBeHidden();
  expect(csv.name).toBe('tabletop-camera.csv');
  const rows = parseBakedCsv(csv.bytes.toString('utf8'));
  if (!rows.ok) throw new Error(rows.message);
  expect(rows.frames).toHaveLength(frames);
  const t0 = doc.keyframes[0]!.time;
  rows.frames.forEach((f, i) => expect(f.time).toBeCloseTo(t0 + i / fps, 12));
  // Frame 0 is the first keyframe, as the camera view shows it.
  rows.frames[0]!.eye.forEach((v, i) => expect(v).toBeCloseTo(eyeOf(doc.keyframes[0]!)[i]!, 9));

  await editor.button('Export…').click();
  await dialog.getByRole('radio', { name: /Baked cameras, JSON/ }).check();
  const baked = await download(editor.page, dialog.getByRole('button', { name: 'Download' }));
  expect(baked.name).toBe('tabletop-camera.baked.json');
  const bakedPath = parseBakedJson(baked.bytes.toString('utf8'));
  if (!bakedPath.ok) throw new Error(bakedPath.message);
  expect(bakedPath.path.frames).toEqual(rows.frames);

  await editor.button('Export…').click();
  await dialog.getByRole('radio', { name: /Gaia Sky/ }).check();
  const gsc = await download(editor.page, dialog.getByRole('button', { name: 'Download' }));
  expect(gsc.name).toBe('tabletop-camera.gsc');
  const path = parseGsc(gsc.bytes.toString('utf8'));
  if (!path.ok) throw new Error(path.message);
  expect(path.fps).toBe(fps);
  expect(path.rows).toHaveLength(frames);

  await editor.button('Export…').click();
  await dialog.getByRole('button', { name: 'Cancel' }).click();
  await expect(dialog).toBeHidden();
});

test('an extreme-scale path: Export glTF warns about float32 and offers the origin shift', async ({ editor }, testInfo) => {
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption('solar');
  await editor.page.getByRole('dialog').getByRole('button', { name: 'Load sample path' }).click();
  await expect.poll(async () => (await editor.document()).scene).toEqual({ kind: 'sample', id: 'solar' });

  await editor.button('Export glTF').click();
  const dialog = editor.page.getByRole('dialog', { name: 'Export camera path' });
  await expect(dialog).toBeVisible();
  await expect(dialog).toContainText('Precision warning (float32): at ');
  const shift = dialog.getByRole('checkbox', { name: 'Origin shift' });
  await expect(shift).toBeChecked();
  await editor.page.screenshot({ path: testInfo.outputPath('export-dialog-precision.png') });
  const file = await download(editor.page, dialog.getByRole('button', { name: 'Download' }));
  expect(file.name).toBe('solar-camera.glb');
  await expectValidGlb(file.bytes);
  // The origin shift hangs the camera under an "origin" node.
  expect(glbJson(file.bytes).nodes.some((n) => n.children?.length === 1)).toBe(true);
});

test.describe('share links', () => {
  test('Copy share link → a fresh browser opens the same document, and the fragment is removed', async ({ editor, browser }) => {
    // Two editors at once (this one and a fresh browser context), each drawing with SwiftShader: on a
    // loaded 2-core machine they outlast the 90 s default (both timed out at 90 s under 2 workers, 2026-12-20).
    test.slow();
    await editor.page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
    const shared = await editDocument(editor);
    await editor.button('Copy share link').click();
    await expect(editor.status).toContainText(/Share link copied \(\d[\d,]* characters\)/);
    const link = await editor.page.evaluate(() => navigator.clipboard.readText());
    expect(link.startsWith(`${E2E_ORIGIN}/#doc=v1.`)).toBe(true);
    expect(link).toMatch(/#doc=v1\.[A-Za-z0-9_-]+$/);

    const other = await freshEditor(browser, link);
    await expect.poll(() => other.document()).toEqual(shared);
    await expect(other.page.getByRole('dialog')).toHaveCount(0);
    await expect(other.status).toContainText('Opened the shared document');
    expect(await other.page.evaluate(() => window.location.hash)).toBe('');
    await other.page.context().close();
  });

  test('next to different autosaved work the link asks first; declining keeps the work, accepting opens it', async ({ editor, browser }) => {
    // Two editors at once (this one and a fresh browser context), each drawing with SwiftShader: on a
    // loaded 2-core machine they outlast the 90 s default (both timed out at 90 s under 2 workers, 2026-12-20).
    test.slow();
    const shared = await editDocument(editor);
    const link = `${E2E_ORIGIN}/${encodeShareFragment(shared)}`;

    const other = await freshEditor(browser, `${E2E_ORIGIN}/`);
    await other.clearKeyframes();
    await other.button('Add keyframe').click();
    await expect(other.options()).toHaveCount(1);
    const work = await other.document();

    await other.page.goto('about:blank');
    await openAt(other.page, link);
    const confirm = other.page.getByRole('dialog', { name: 'Open the shared camera path?' });
    await expect(confirm).toBeVisible();
    await confirm.getByRole('button', { name: 'Keep my work' }).click();
    await expect(other.status).toContainText('Kept your work');
    expect(await other.document()).toEqual(work);
    expect(await other.page.evaluate(() => window.location.hash)).toBe('');
    await other.page.reload();
    await other.page.waitForFunction(() => window.__optflowcamTest !== undefined);
    await other.page.evaluate(() => window.__optflowcamTest!.ready);
    await expect(other.status).toContainText('Restored your autosaved document');
    await expect(other.page.getByRole('dialog')).toHaveCount(0);
    expect(await other.document()).toEqual(work);

    await other.page.goto('about:blank');
    await openAt(other.page, link);
    await other.page.getByRole('dialog', { name: 'Open the shared camera path?' }).getByRole('button', { name: 'Open shared document' }).click();
    await expect.poll(() => other.document()).toEqual(shared);
    await other.button('Undo').click();
    await expect.poll(() => other.document()).toEqual(work);
    await other.page.context().close();
  });

  test('a damaged link gives a clear message and keeps the autosaved work', async ({ editor }) => {
    const work = await editDocument(editor);
    await editor.page.goto('about:blank');
    await openAt(editor.page, '/#doc=v1.garbage');
    await expect(editor.status).toContainText('The share link is damaged');
    await expect(editor.status).toContainText('Your current document was kept.');
    await expect(editor.page.getByRole('dialog')).toHaveCount(0);
    expect(await editor.document()).toEqual(work);
    expect(await editor.page.evaluate(() => window.location.hash)).toBe('');
  });

  test('a hostile link: markup in names stays text, nothing runs', async ({ editor, browser }) => {
    const doc = await editor.document();
    const name = '<img src=x onerror="window.__pwned=1">.glb';
    const hostile = { ...doc, scene: { kind: 'file' as const, name, sha256: 'a'.repeat(64) } };
    const other = await freshEditor(browser, `${E2E_ORIGIN}/${encodeShareFragment(hostile)}`);
    await expect(other.status).toContainText(`made for the scene file "${name}"`);
    expect(await other.page.evaluate(() => (window as unknown as { __pwned?: number }).__pwned)).toBeUndefined();
    await expect(other.page.locator('img')).toHaveCount(0);
    await other.page.context().close();
  });

  test('when the clipboard refuses, the link is shown in a read-only field', async ({ editor }) => {
    await editor.page.evaluate(() => {
      Object.defineProperty(navigator, 'clipboard', { value: { writeText: () => Promise.reject(new Error('denied')) }, configurable: true });
    });
    await editor.button('Copy share link').click();
    const dialog = editor.page.getByRole('dialog', { name: 'Share link' });
    await expect(dialog).toBeVisible();
    const field = dialog.getByRole('textbox', { name: 'Share link' });
    await expect(field).toHaveAttribute('readonly', '');
    await expect(field).toHaveValue(/#doc=v1\./);
    await expect(dialog).toContainText(/copy the link below \(\d[\d,]* characters\)/);
    await dialog.getByRole('button', { name: 'Close' }).click();
    await expect(dialog).toBeHidden();
  });
});
