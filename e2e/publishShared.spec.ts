/**
 * Publish across several share servers (issue 22): two servers on one PostgreSQL and one
 * S3 store (SeaweedFS), as behind a load balancer. The editor publishes its own glTF on one;
 * a fresh browser context opens the link on the other and gets the same keyframes and the
 * scene rendered.
 * Needs PostgreSQL and SeaweedFS (skipped with what to install outside CI; CI fails).
 */
import { test, expect, type Page } from '@playwright/test';
import { randomBytes } from 'node:crypto';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { EditorPage } from './fixtures';
import { startE2eShareServers, type E2eShareServer } from './shareServer';
import { HAS_POSTGRES, HAS_SEAWEEDFS, freshDatabase, startSharedServices, type SharedServices } from '../server/testing/backends';
import { IN_CI } from '../server/testing/ports';
import { POSTGRES_INSTALL_HINT } from '../server/testing/postgres';
import { SEAWEEDFS_INSTALL_HINT } from '../server/testing/seaweedfs';

const FIXTURES = fileURLToPath(new URL('fixtures', import.meta.url));
/** The cube's lit orange as the viewport shows it (centre pixel measured in scenes.spec.ts). */
const CUBE_ORANGE: [number, number, number] = [202, 133, 50];

const missing = [!HAS_POSTGRES && POSTGRES_INSTALL_HINT, !HAS_SEAWEEDFS && SEAWEEDFS_INSTALL_HINT].filter(Boolean).join('; ');

let services: SharedServices;
let servers: E2eShareServer[] = [];

test.describe.configure({ mode: 'serial' });
test.skip(missing !== '' && !IN_CI, missing);
test.beforeAll(async () => {
  test.setTimeout(300_000);
  services = await startSharedServices([{ index: 'postgres', blobs: 's3' }]);
  const database = await freshDatabase(services.pg!);
  const blobs = { ...services.s3!.location, prefix: `e2e-${randomBytes(4).toString('hex')}/` };
  servers = await startE2eShareServers(2, (config) => {
    config.database = database;
    config.blobs = blobs;
  });
});
test.afterAll(async () => {
  for (const s of servers) await s.dispose();
  await services?.dispose();
});

async function openEditor(page: Page, url: string): Promise<EditorPage> {
  const editor = new EditorPage(page);
  await page.goto(url);
  await page.waitForFunction(() => window.__optflowcamTest !== undefined);
  await page.evaluate(() => window.__optflowcamTest!.ready);
  await expect(editor.canvas).toBeVisible();
  return editor;
}

test('Publish on one server; a fresh browser opens the link on the other with the same keyframes and scene', async ({ page, browser }, testInfo) => {
  const [one, other] = servers as [E2eShareServer, E2eShareServer];
  const editor = await openEditor(page, `${one.url}/`);
  const chooser = page.waitForEvent('filechooser');
  await editor.button('Open scene…').click();
  await (await chooser).setFiles(join(FIXTURES, 'orange-cube.glb'));
  await expect(editor.status).toContainText('Opened "orange-cube.glb"');
  await editor.orbit(60, 20);
  await editor.button('Add keyframe').click();
  await editor.orbit(-120, -10);
  await editor.button('Add keyframe').click();
  const published = await editor.document();

  await editor.button('Publish').click();
  const dialog = page.getByRole('dialog', { name: 'Publish' });
  const link = dialog.getByRole('textbox', { name: 'Shot link' });
  await expect(link).toBeVisible();
  const url = new URL(await link.inputValue());
  expect(url.origin).toBe(one.url);
  await expect(dialog).toContainText('The scene "orange-cube.glb" was uploaded with it.');

  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  try {
    const viewerPage = await context.newPage();
    const viewer = await openEditor(viewerPage, `${other.url}${url.pathname}`);
    await expect(viewer.status).toContainText('Opened the published shot');
    expect(await viewer.document()).toEqual(published);
    await viewer.nextFrame();
    await viewerPage.screenshot({ path: testInfo.outputPath('opened-on-the-other-server.png') });
    expect(await viewer.countPixels(CUBE_ORANGE, 60), 'the orange cube is not rendered on the other server').toBeGreaterThan(2000);
  } finally {
    await context.close();
  }
});
