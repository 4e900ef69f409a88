/**
 * "Open scene…" with the glTF files people have (issue 12.4) — safely (issue 10.6):
 * Draco, meshopt + quantized and KTX2 files open and render, their decoders fetched from this
 * site only when a file needs them; a .gltf opens with its .bin and texture chosen together,
 * dropped together or as a dropped folder, and a missing file is named; hostile files (remote
 * buffer and image URIs, a billion-element accessor, an unsupported required extension) are
 * refused with a message, change nothing, and make no request leave the page. The fixtures are
 * written by glTF-Transform at the start (e2e/fixtures/gltf-fixtures.ts); screenshots are kept
 * under test-results/gltf-open/.
 */
import { readFileSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { Page } from '@playwright/test';
import { cspViolations, EditorPage, expect, test } from './fixtures';
import { writeGltfFixtures, type GltfFixtures } from './fixtures/gltf-fixtures';
import { E2E_ORIGIN } from './origin';
import { differingPixels, screenshotImage, type Image } from './pixels';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const SHOTS = join(ROOT, 'test-results', 'gltf-open');
let fixtures: GltfFixtures;

test.beforeAll(async () => {
  fixtures = await writeGltfFixtures(join(ROOT, 'test-results', 'gltf-fixtures'));
});

/** Every URL the page requests from now on. */
function recordRequests(page: Page): string[] {
  const urls: string[] = [];
  page.on('request', (request) => urls.push(request.url()));
  return urls;
}

/** Requests that left this site (anything but the test server's origin, data: and blob:). */
const offSite = (urls: readonly string[]) => urls.filter((u) => !u.startsWith(`${E2E_ORIGIN}/`) && !/^(data|blob):/.test(u));

async function chooseFiles(editor: EditorPage, paths: string[]): Promise<void> {
  const chooser = editor.page.waitForEvent('filechooser');
  await editor.button('Open scene…').click();
  const picker = await chooser;
  expect(picker.isMultiple(), 'the scene chooser takes several files').toBe(true);
  await picker.setFiles(paths);
}

async function shoot(editor: EditorPage, name: string): Promise<Image> {
  await editor.nextFrame();
  return (await screenshotImage(editor.canvas, join(SHOTS, `${name}.png`))).image;
}

/** Shares of the canvas in the checkerboard's MAGENTA and GREEN (lit, so judged by hue, not exact colour). */
function checkerShares(image: Image): { magenta: number; green: number } {
  let magenta = 0;
  let green = 0;
  const n = image.width * image.height;
  for (let i = 0; i < n; i++) {
    const [r, g, b] = [image.rgba[4 * i]!, image.rgba[4 * i + 1]!, image.rgba[4 * i + 2]!];
    if (r > g + 60 && b > g + 30) magenta++;
    else if (g > r + 60 && g > b + 60) green++;
  }
  return { magenta: magenta / n, green: green / n };
}

/** The opened sphere shows both checker colours (measured 0.047–0.051 of the canvas each; an untextured or missing sphere has none). */
function expectCheckeredSphere(image: Image, label: string): void {
  const shares = checkerShares(image);
  console.log(`${label}: ${JSON.stringify(shares)}`);
  expect(shares.magenta, `${label}: magenta share`).toBeGreaterThan(0.02);
  expect(shares.green, `${label}: green share`).toBeGreaterThan(0.02);
}

const decoderRequests = (urls: readonly string[]) => urls.filter((u) => /three-decoders\/|DRACOLoader|KTX2Loader|meshopt_+decoder/.test(u));

/** The file each decoder loads (the meshopt module is bundled; vite names its chunk meshopt___decoder…). */
const DECODER_FILE = { draco: 'three-decoders/draco/draco_decoder.wasm', meshopt: 'meshopt___decoder', ktx2: 'three-decoders/basis/basis_transcoder.wasm' } as const;

test('Draco, meshopt and KTX2 files open and render, each decoder loaded from this site only when a file needs it', async ({ editor }) => {
  const requests = recordRequests(editor.page);
  // Starting the editor and opening an uncompressed file loads no decoder.
  await chooseFiles(editor, [join(ROOT, 'e2e/fixtures/orange-cube.glb')]);
  await expect(editor.status).toContainText('Opened "orange-cube.glb"');
  expect(decoderRequests(requests)).toEqual([]);

  for (const kind of ['draco', 'meshopt', 'ktx2'] as const) {
    await test.step(kind, async () => {
      const file = fixtures[kind];
      const before = requests.length;
      await chooseFiles(editor, [file]);
      await expect(editor.status).toContainText(`Opened "${basename(file)}"`);
      expect((await editor.document()).scene).toMatchObject({ kind: 'file', name: basename(file) });
      expectCheckeredSphere(await shoot(editor, kind), kind);
      const loaded = decoderRequests(requests.slice(before));
      expect(loaded.some((u) => u.includes(DECODER_FILE[kind])), `the ${kind} decoder was requested (${loaded.join(', ')})`).toBe(true);
      expect(loaded.filter((u) => Object.entries(DECODER_FILE).some(([other, f]) => other !== kind && u.includes(f))), 'other decoders').toEqual([]);
    });
  }
  expect(offSite(requests)).toEqual([]);
});

test('Undo of Open scene… shows the scene before again (the view kept), Redo the opened file', async ({ editor }) => {
  const before = await editor.document();
  await chooseFiles(editor, [join(ROOT, 'e2e/fixtures/orange-cube.glb')]);
  await expect(editor.status).toContainText('Opened "orange-cube.glb"');
  const cube = await shoot(editor, 'undo-open-0-cube');
  const pixels = cube.width * cube.height;

  await editor.button('Undo').click();
  expect((await editor.document()).scene).toEqual(before.scene);
  await expect(editor.page.getByRole('combobox', { name: 'Scene' })).toHaveValue(before.scene.kind === 'sample' ? before.scene.id : '');
  // The sample is on screen again, seen from where the view was: most of the picture changed.
  await expect.poll(async () => differingPixels(cube, await shoot(editor, 'undo-open-1-undone')) / pixels, { timeout: 30_000 }).toBeGreaterThan(0.2);

  await editor.button('Redo').click();
  expect((await editor.document()).scene).toMatchObject({ kind: 'file', name: 'orange-cube.glb' });
  // The cube again, from the same view: the picture it had.
  await expect.poll(async () => differingPixels(cube, await shoot(editor, 'undo-open-2-redone')) / pixels, { timeout: 30_000 }).toBeLessThan(0.01);
});

test('a .gltf opens with its .bin and texture chosen together; a missing .bin is named and changes nothing', async ({ editor }) => {
  const requests = recordRequests(editor.page);
  const { gltf, bin, texture } = fixtures.multi;
  const before = await editor.document();
  const tabletop = await shoot(editor, 'multi-0-tabletop');

  await chooseFiles(editor, [gltf, texture]);
  await expect(editor.status).toContainText('Could not open the scene "scene.gltf": It needs "scene.bin" (buffers[0]), which is not among the files you chose.');
  await expect(editor.status).toContainText('The current scene is unchanged.');
  expect(await editor.document()).toEqual(before);
  expect(differingPixels(tabletop, await shoot(editor, 'multi-1-missing-bin')), 'the scene changed').toBe(0);

  // The texture lies in textures/ beside the .gltf; chosen without folders it is found by name.
  await chooseFiles(editor, [gltf, bin, texture]);
  await expect(editor.status).toContainText('Opened "scene.gltf" with scene.bin and checker.png');
  expectCheckeredSphere(await shoot(editor, 'multi-2-chosen'), 'multi-file (chooser)');
  expect(offSite(requests)).toEqual([]);
});

test('a .gltf opens when its files are dropped together, and when its folder is dropped', async ({ editor }) => {
  const requests = recordRequests(editor.page);
  const { gltf, bin, texture } = fixtures.multi;
  const viewport = editor.page.getByRole('main', { name: 'Viewport' }).locator('.viewport');
  const files = [gltf, bin, texture].map((p) => ({ name: basename(p), base64: readFileSync(p).toString('base64') }));
  const transfer = await editor.page.evaluateHandle((list) => {
    const dt = new DataTransfer();
    for (const f of list) dt.items.add(new File([Uint8Array.from(atob(f.base64), (c) => c.charCodeAt(0))], f.name));
    return dt;
  }, files);
  await viewport.dispatchEvent('drop', { dataTransfer: transfer });
  await expect(editor.status).toContainText('Opened "scene.gltf" with scene.bin and checker.png');
  expectCheckeredSphere(await shoot(editor, 'multi-3-dropped-files'), 'multi-file (dropped files)');

  // Back to a sample, then drop the folder itself as the desktop does (DevTools drag events with a real path).
  await editor.page.getByRole('combobox', { name: 'Scene' }).selectOption('gallery');
  const keep = editor.page.getByRole('dialog').getByRole('button', { name: 'Keep my keyframes' });
  await keep.click();
  await expect(editor.status).toContainText('Scene Gallery loaded');
  const box = (await editor.canvas.boundingBox())!;
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  const cdp = await editor.page.context().newCDPSession(editor.page);
  const data = { items: [], files: [fixtures.multiFolder], dragOperationsMask: 1 };
  for (const type of ['dragEnter', 'dragOver', 'drop'] as const) await cdp.send('Input.dispatchDragEvent', { type, x, y, data });
  await expect(editor.status).toContainText('Opened "scene.gltf" with scene.bin and checker.png');
  expectCheckeredSphere(await shoot(editor, 'multi-4-dropped-folder'), 'multi-file (dropped folder)');
  expect(offSite(requests)).toEqual([]);
});

test('hostile glTF files are refused with a message, change nothing and make no request leave the page', async ({ editor }) => {
  const requests = recordRequests(editor.page);
  await chooseFiles(editor, [join(ROOT, 'e2e/fixtures/orange-cube.glb')]);
  await expect(editor.status).toContainText('Opened "orange-cube.glb"');
  const opened = await editor.document();
  const cube = await shoot(editor, 'hostile-0-cube');

  const cases: [string, string][] = [
    [fixtures.remoteBuffer, 'Could not open the scene "remote-buffer.gltf": It refers to "https://hostile.invalid/buffer.bin" (buffers[0]), outside the files you chose. The editor never downloads what a scene names'],
    [fixtures.remoteImage, 'It refers to "https://hostile.invalid/texture.png" (images[0]), "/api/hostile-same-origin.png" (images[1]), outside the files you chose.'],
    [fixtures.billionAccessor, 'Could not open the scene "billion-accessor.glb": Opening it would take 11.2 GiB of memory or more (the largest part: accessors[3] (1,000,000,000 × 12 bytes) without a buffer view, 11.2 GiB); the editor opens scenes of at most 2 GiB decoded.'],
    [fixtures.unsupportedExtension, 'Could not open the scene "unsupported-extension.glb": This file needs the glTF extension KHR_gaussian_splatting, which the editor does not support.'],
  ];
  for (const [file, message] of cases) {
    await chooseFiles(editor, [file]);
    await expect(editor.status).toContainText(message);
    await expect(editor.status).toContainText('The current scene is unchanged.');
    expect(await editor.document()).toEqual(opened);
    expect(differingPixels(cube, await shoot(editor, `hostile-${basename(file)}`)), `the scene changed after ${basename(file)}`).toBe(0);
  }
  expect(requests.filter((u) => u.includes('hostile')), 'requests for what hostile files name').toEqual([]);
  expect(offSite(requests)).toEqual([]);
});

test('the page carries its Content-Security-Policy, which blocks connections to other hosts', async ({ editor }) => {
  const policy = await editor.page.locator('meta[http-equiv="Content-Security-Policy"]').getAttribute('content');
  expect(policy).toContain("connect-src 'self' blob: data:");
  expect(policy).toContain("script-src 'self' 'wasm-unsafe-eval'");
  expect(policy).toContain("worker-src 'self' blob:");
  const requests = recordRequests(editor.page);
  const outcome = await editor.page.evaluate(async () => {
    try {
      await fetch('https://csp-probe.invalid/x');
      return 'fetched';
    } catch (error) {
      return String(error);
    }
  });
  expect(outcome).toContain('Failed to fetch');
  // The violation is seen by the collector every test checks (so it does work), then cleared for the fixture's check.
  expect(await cspViolations(editor.page)).toEqual([expect.stringMatching(/^connect-src blocked https:\/\/csp-probe\.invalid\/x/)]);
  expect(offSite(requests)).toEqual([]);
  await editor.page.evaluate(() => (window as unknown as { __cspViolations: string[] }).__cspViolations.splice(0));
});
