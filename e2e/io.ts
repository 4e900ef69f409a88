/**
 * Getting files and documents in and out of the editor as a user does: downloads, the
 * Import JSON file chooser, opening the editor at a URL (a share link) in this or a fresh
 * browser context.
 */
import { readFileSync } from 'node:fs';
import type { Browser, Download, Locator, Page } from '@playwright/test';
import { EditorPage } from './fixtures';

/** Clicks `trigger` and returns the file it downloads. */
export async function download(page: Page, trigger: Locator): Promise<{ name: string; bytes: Buffer }> {
  const [file] = await Promise.all([page.waitForEvent('download'), trigger.click()]);
  return { name: (file as Download).suggestedFilename(), bytes: readFileSync((await file.path())!) };
}

/** Imports `text` as the file `name` through Import JSON. */
export async function importJson(editor: EditorPage, name: string, text: string): Promise<void> {
  const [chooser] = await Promise.all([editor.page.waitForEvent('filechooser'), editor.button('Import JSON').click()]);
  await chooser.setFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

/** Opens `url` in `page` and waits for the editor to start. */
export async function openAt(page: Page, url: string): Promise<EditorPage> {
  const editor = new EditorPage(page);
  await page.goto(url);
  await page.waitForFunction(() => window.__optflowcamTest !== undefined);
  await page.evaluate(() => window.__optflowcamTest!.ready);
  return editor;
}

/** A fresh browser context (no autosave) with the editor open at `url`. */
export async function freshEditor(browser: Browser, url: string): Promise<EditorPage> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  return openAt(await context.newPage(), url);
}


/** A .gltf of one triangle with its buffer embedded as a data URI. */
export function triangleGltf(): Buffer {
  const positions = Buffer.from(new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]).buffer);
  const gltf = {
    asset: { version: '2.0' },
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 } }] }],
    accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
    bufferViews: [{ buffer: 0, byteLength: positions.length }],
    buffers: [{ byteLength: positions.length, uri: `data:application/octet-stream;base64,${positions.toString('base64')}` }],
  };
  return Buffer.from(JSON.stringify(gltf));
}
