/**
 * Nothing breaks, nothing is lost (issue 10), as a user meets it: a full browser storage,
 * an unreadable autosave that cannot be backed up, a scene file with a hostile name, a
 * path whose interpolation breaks down, an export too long to write, a thousand problems
 * in one file, a 30 MB file, damaged share links, and links from the version-1 editor.
 */
import type { Page } from '@playwright/test';
import { deflateSync } from 'fflate';
import { test, expect, type EditorPage } from './fixtures';
import { download, importJson, openAt, triangleGltf } from './io';
import { bytesToBase64Url } from '../web/headless/export/base64';
import { encodeShareFragment } from '../web/headless/export/share';
import { createDocument, eyeOf, keyframeFromView, LIMITS, type CameraDocument } from '../web/headless/model/document';
import { testKey, versionOneDocument } from '../web/headless/model/testing';

const AUTOSAVE_KEY = 'optflowcam.autosave.v1';

/** Before the page's scripts run (once per tab): optionally seeds the autosave, then fills localStorage to its quota. */
async function fillStorageOnce(page: Page, seedAutosave: string | null): Promise<void> {
  await page.addInitScript((seed) => {
    if (sessionStorage.getItem('filled')) return;
    sessionStorage.setItem('filled', '1');
    if (seed !== null) localStorage.setItem('optflowcam.autosave.v1', seed);
    let chunk = 'x'.repeat(1 << 20);
    for (let i = 0; chunk.length >= 8; i++) {
      try {
        localStorage.setItem(`fill.${i}`, chunk);
      } catch {
        chunk = chunk.slice(0, chunk.length >> 1);
      }
    }
  }, seedAutosave);
}

async function start(page: Page): Promise<EditorPage> {
  return openAt(page, '/');
}

function freeStorage(page: Page): Promise<void> {
  return page.evaluate(() => Object.keys(localStorage).filter((k) => k.startsWith('fill.')).forEach((k) => localStorage.removeItem(k)));
}

function autosaved(page: Page): Promise<string | null> {
  return page.evaluate((key) => localStorage.getItem(key), AUTOSAVE_KEY);
}

function documentWith(times: number[], patch: Partial<CameraDocument['settings']> = {}): CameraDocument {
  const doc = createDocument({ kind: 'sample', id: 'tabletop' });
  return { ...doc, settings: { ...doc.settings, ...patch }, keyframes: times.map((t, i) => testKey(`k${i + 1}`, t)) };
}

test.describe('autosave never loses work', () => {
  test('a full storage is said once, with Export JSON, until there is room again', async ({ page }) => {
    await fillStorageOnce(page, null);
    const editor = await start(page);
    const banner = page.getByRole('alert', { name: 'Autosave problem' });
    await expect(banner).toContainText('Autosave failed: the browser storage for this page is full, so your changes are not saved in this browser.');
    expect((await banner.textContent())!.match(/Autosave failed/g)).toHaveLength(1);
    const file = await download(page, banner.getByRole('button', { name: 'Export JSON' }));
    expect(file.name).toBe('tabletop-camera.json');
    expect(JSON.parse(file.bytes.toString('utf8'))).toEqual(await editor.document());

    await freeStorage(page);
    await editor.button('Add keyframe').click();
    await expect(banner).toBeHidden();
    const saved = JSON.parse((await autosaved(page))!) as { document: CameraDocument };
    expect(saved.document).toEqual(await editor.document());
  });

  test('an unreadable autosave that cannot be backed up is never overwritten; it can be downloaded or discarded', async ({ page }) => {
    const precious = `{"savedAt": "2025-01-01", "document": {"format": "optflowcam-document", "version": 99, "note": "${'y'.repeat(20_000)}"`;
    await fillStorageOnce(page, precious);
    const editor = await start(page);
    const banner = page.getByRole('alert', { name: 'Autosave problem' });
    await expect(banner).toContainText('Autosave is paused: the earlier autosave that could not be read is still stored');
    await expect(editor.status).toContainText('left in place');

    await editor.button('Add keyframe').click();
    await editor.button('Add keyframe').click();
    expect(await autosaved(page)).toBe(precious);

    const file = await download(page, banner.getByRole('button', { name: 'Download old autosave' }));
    expect(file.bytes.toString('utf8')).toBe(precious);

    await banner.getByRole('button', { name: 'Discard old autosave' }).click();
    await page.getByRole('dialog', { name: 'Discard the unreadable autosave?' }).getByRole('button', { name: 'Discard it' }).click();
    await expect(banner).toBeHidden();
    await expect(editor.status).toContainText('Autosave works again.');
    expect(JSON.parse((await autosaved(page))!).document).toEqual(await editor.document());
  });
});

test('a scene file named with a newline and 300 characters survives reload, a share link and Export → Import JSON', async ({ page, browser }) => {
  const editor = await start(page);
  const hostile = `city\nmodel ${'x'.repeat(290)}.gltf`;
  await page.locator('input[type="file"][aria-label="Open scene file"]').setInputFiles({ name: hostile, mimeType: 'model/gltf+json', buffer: triangleGltf() });
  await expect(editor.status).toContainText('Opened "citymodel xxx');
  const doc = await editor.document();
  expect(doc.scene.kind).toBe('file');
  const name = doc.scene.kind === 'file' ? doc.scene.name : '';
  expect(name).toBe(`citymodel ${'x'.repeat(LIMITS.maxFileNameLength - 'citymodel '.length - '.gltf'.length)}.gltf`);

  await page.reload();
  await page.waitForFunction(() => window.__optflowcamTest !== undefined);
  await page.evaluate(() => window.__optflowcamTest!.ready);
  await expect(editor.status).toContainText('Restored your autosaved document');
  expect(await editor.document()).toEqual(doc);

  const other = await openAt(await (await browser.newContext({ viewport: { width: 1280, height: 720 } })).newPage(), `/${encodeShareFragment(doc)}`);
  await expect(other.status).toContainText('Opened the shared document');
  expect(await other.document()).toEqual(doc);
  await other.page.context().close();

  const file = await download(page, editor.button('Export JSON'));
  await importJson(editor, file.name, file.bytes.toString('utf8'));
  await expect(editor.status).toContainText('Imported');
  expect(await editor.document()).toEqual(doc);
});

test('a path whose interpolation breaks down (keyframes 0, 1e-5 and 1 s apart) is never drawn with NaN; the panel says why', async ({ editor }) => {
  // Three different views (the case): OptFlowCam's end extrapolation blows up with a knot ratio of 1e5.
  const views = [[[0, 1, 5], [0, 0, 0]], [[3, 0.5, 0.2], [2.8, 0.4, 0]], [[40, 30, 60], [0, 0, 0]]] as const;
  const doc = documentWith([0, 1e-5, 1]);
  doc.keyframes = doc.keyframes.map((k, i) => ({ ...k, ...keyframeFromView({ eye: [...views[i]![0]], poi: [...views[i]![1]], up: [0, 1, 0], fov: 50 }) }));
  await importJson(editor, 'uneven.json', JSON.stringify(doc));
  await expect(editor.status).toContainText('Imported');
  const samples = await editor.samples();
  expect(samples.every(Number.isFinite)).toBe(true);
  // Either the core computes a finite path (then it is drawn), or nothing is drawn and the editor says why.
  if (samples.length === 0) {
    // No finite path: the status line and the Path panel say why, and exports are refused.
    await expect(editor.status).toContainText('The path cannot be computed:');
    await expect(editor.page.getByRole('region', { name: 'Path' })).toContainText(/Cannot be computed: .+keyframes? [A-C]/);
    for (const name of ['Export…', 'Export glTF']) await expect(editor.button(name)).toBeDisabled();
  }
});

test('an export too long to write is explained in the Export dialog, which opens at once', async ({ editor }) => {
  await importJson(editor, 'long.json', JSON.stringify(documentWith([0, 1e6], { fps: 240 })));
  await expect(editor.status).toContainText('Imported');
  await editor.button('Export…').click();
  const dialog = editor.page.getByRole('dialog', { name: 'Export camera path' });
  await expect(dialog.getByRole('alert')).toHaveText('This path cannot be exported: this path is 240,000,001 frames long (1,000,000 s at 240 fps), and an export holds at most 1,000,000 frames; lower the frame rate or shorten the path.');
  await expect(dialog.getByRole('button', { name: 'Download' })).toBeDisabled();
  await expect(dialog).toContainText('240,000,001 frames at 240 fps');
});

test('a file with a thousand problems: a short status line and the first 20 problems plus a count', async ({ editor }) => {
  const before = await editor.document();
  const doc = documentWith(Array.from({ length: LIMITS.maxKeyframes }, () => 0));
  await importJson(editor, 'crowded.json', JSON.stringify(doc));
  const dialog = editor.page.getByRole('dialog', { name: 'Cannot import "crowded.json"' });
  const items = dialog.getByRole('list', { name: 'Problems' }).getByRole('listitem');
  await expect(items).toHaveCount(21);
  await expect(items.last()).toHaveText('… and 980 more problems');
  await expect(items.first()).toHaveText('keyframes[0].time: Time 0 s is also used by keyframes[1], keyframes[2], keyframes[3] and 996 others; keyframe times must all differ.');
  await expect(editor.status).toContainText('(and 997 more problems). The current document is unchanged.');
  expect((await editor.status.textContent())!.length).toBeLessThan(600);
  expect(await editor.document()).toEqual(before);
});

test('a 30 MB file is refused from its size, before it is read', async ({ editor }) => {
  const before = await editor.document();
  const [chooser] = await Promise.all([editor.page.waitForEvent('filechooser'), editor.button('Import JSON').click()]);
  await chooser.setFiles({ name: 'huge.json', mimeType: 'application/json', buffer: Buffer.alloc(30 * 1024 * 1024, 0x20) });
  await expect(editor.status).toHaveText('"huge.json" is 30.0 MiB; a camera document is at most 4.0 MiB. The current document is unchanged.');
  expect(await editor.document()).toEqual(before);
});

test('damaged share links give a message and keep the document', async ({ editor }) => {
  const before = await editor.document();
  const good = encodeShareFragment(documentWith([0, 2, 4]));
  const damaged = [
    good.slice(0, good.length - 9), // cut short
    good.slice(0, 20) + (good[20] === 'A' ? 'B' : 'A') + good.slice(21), // one character changed
    good.replace('#doc=v1.', '#doc=v9.'), // a newer link format
    '#doc=v1.%%%not-base64%%%',
  ];
  for (const hash of damaged) {
    await editor.page.evaluate((h) => (window.location.hash = h), hash);
    // The editor removes a link it has dealt with from the address bar.
    await expect.poll(() => editor.page.evaluate(() => window.location.hash)).toBe('');
    await expect(editor.status).toContainText(/share link|shared document/);
    await expect(editor.status).toContainText('Your current document was kept.');
    expect(await editor.document()).toEqual(before);
  }
});

test('a share link made by the version-1 editor still opens, migrated to POI + eye offset', async ({ browser }) => {
  const v1 = versionOneDocument([
    { time: 0, eye: [0, 2, 8], poi: [0, 0, 0] },
    { time: 3, eye: [6, 1, 2], poi: [5, 0, 0], fov: 30 },
  ]);
  const fragment = `#doc=v1.${bytesToBase64Url(deflateSync(new TextEncoder().encode(JSON.stringify(v1)), { level: 9 }))}`;
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  const other = await openAt(await context.newPage(), `/${fragment}`);
  await expect(other.status).toContainText('Opened the shared document: 2 keyframes');
  const doc = await other.document();
  expect(doc.version).toBe(3);
  expect(doc.keyframes.map((k) => [k.poi, k.eyeOffset, eyeOf(k)])).toEqual([
    [[0, 0, 0], [0, 2, 8], [0, 2, 8]],
    [[5, 0, 0], [1, 1, 2], [6, 1, 2]],
  ]);
  await context.close();
});
