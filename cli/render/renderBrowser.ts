/**
 * Runs one render in headless Chromium for `npm run render`: serves the app
 * from this checkout with vite on a free 127.0.0.1 port (a secure context, so
 * WebCodecs works), opens the renderer page (web/browser/renderPage/) in the
 * Chromium the e2e tests use (scripts/chromium.mjs), calls its
 * `window.__optflowcamRender.render` and saves the download it produces —
 * first under a temporary name next to the output, renamed when complete, so
 * a failed or interrupted render leaves no half-written file.
 */
import { createServer as createNetServer } from 'node:net';
import { basename, dirname, join, resolve } from 'node:path';
import { readFileSync, renameSync, rmSync } from 'node:fs';
import { createServer, type ViteDevServer } from 'vite';
import { chromium, type Browser } from '@playwright/test';
// @ts-expect-error -- plain ESM helper shared with the e2e tests (playwright.config.ts)
import { CHROMIUM_ARGS, findChromium } from '../../scripts/chromium.mjs';
import type { RenderProgress } from '../../web/headless/renderOptions/progressMeter';
import type { PageRenderInput, PageRenderResult } from '../../web/headless/renderOptions/renderPageApi';
import type { BrowserJob } from './renderCommand';
import { checkoutRoot } from '../checkout';

/** The repository root. */
export const ROOT = checkoutRoot();
const PAGE = '/web/browser/renderPage/index.html';
const SCENE_ROUTE = '/__optflowcam-render/scene/';
/** Where the files added to the scene are served: `<PART_ROUTE><i>/<path>`. */
const PART_ROUTE = '/__optflowcam-render/part/';

/**
 * The files a scene consists of, relative to its folder: a .glb alone, a .gltf with the
 * buffers and images it names by relative path (data: URIs are inside it already).
 */
export function sceneFiles(scenePath: string): string[] {
  const name = basename(scenePath);
  if (!/\.gltf$/i.test(name)) return [name];
  let json: { buffers?: { uri?: unknown }[]; images?: { uri?: unknown }[] };
  try {
    json = JSON.parse(readFileSync(scenePath, 'utf8'));
  } catch {
    return [name]; // the page's glTF check says what is wrong with it
  }
  const uris = [...(json.buffers ?? []), ...(json.images ?? [])].map((x) => x.uri).filter((u): u is string => typeof u === 'string' && !/^[a-z][a-z0-9+.-]*:/i.test(u));
  return [name, ...new Set(uris.map((u) => decodeURIComponent(u)))];
}

/** A free TCP port on 127.0.0.1. */
function freePort(): Promise<number> {
  return new Promise((ok, fail) => {
    const server = createNetServer();
    server.once('error', fail);
    server.listen(0, '127.0.0.1', () => {
      const address = server.address();
      server.close(() => (typeof address === 'object' && address ? ok(address.port) : fail(new Error('no free port'))));
    });
  });
}

/** The app served from `root` on 127.0.0.1, without file watching or hot reload. */
export async function serveApp(root = ROOT): Promise<{ server: ViteDevServer; origin: string }> {
  const port = await freePort();
  const server = await createServer({
    root,
    configFile: join(root, 'vite.config.ts'),
    logLevel: 'error',
    // Its own dependency cache, so a dev server or the e2e server running at the same time is never disturbed.
    cacheDir: join(root, 'node_modules', '.vite-render'),
    server: { host: '127.0.0.1', port, strictPort: true, hmr: false, watch: null },
  });
  await server.listen();
  return { server, origin: `http://127.0.0.1:${port}` };
}

/** Headless Chromium as the e2e tests launch it. */
export async function launchBrowser(): Promise<Browser> {
  const executablePath: string | undefined = findChromium();
  if (!executablePath) throw new Error('no Chromium found: install one (Debian/Ubuntu: apt-get install chromium) or set OPTFLOWCAM_CHROMIUM=/path/to/chrome');
  return chromium.launch({ executablePath: executablePath as string, args: CHROMIUM_ARGS as string[] });
}

/** Everything one render needs open; `close` ends it all. */
export interface RenderSession {
  origin: string;
  browser: Browser;
  close(): Promise<void>;
}

export async function openSession(): Promise<RenderSession> {
  const { server, origin } = await serveApp();
  let browser: Browser;
  try {
    browser = await launchBrowser();
  } catch (e) {
    await server.close();
    throw e;
  }
  return { origin, browser, close: async () => void (await Promise.allSettled([browser.close(), server.close()])) };
}

/** Renders `job` in `session` and writes the file to `job.out`; resolves with its size in bytes. */
export async function renderInBrowser(session: RenderSession, job: BrowserJob, progress: (p: RenderProgress) => void): Promise<number> {
  const context = await session.browser.newContext({ acceptDownloads: true });
  const part = join(dirname(resolve(job.out)), `.${basename(job.out)}.part-${process.pid}`);
  try {
    const page = await context.newPage();
    await page.exposeFunction('__optflowcamRenderProgress', (p: RenderProgress) => progress(p));
    const errors: string[] = [];
    page.on('pageerror', (e) => errors.push(e.message));
    const { scenePath, partPaths, out: _out, ...input } = job;
    /** Serves one scene file with the files it names under `route` (only those, nothing else of its folder). */
    const serve = async (file: string, route: string): Promise<{ base: string; paths: string[] }> => {
      const folder = dirname(resolve(file));
      const paths = sceneFiles(file);
      await page.route(`${session.origin}${route}**`, (r) => {
        const path = decodeURIComponent(new URL(r.request().url()).pathname.slice(route.length));
        return paths.includes(path) ? r.fulfill({ path: join(folder, path) }) : r.fulfill({ status: 404 });
      });
      return { base: route, paths };
    };
    const scene: PageRenderInput['scene'] = scenePath ? await serve(scenePath, SCENE_ROUTE) : null;
    const parts: NonNullable<PageRenderInput['parts']> = [];
    for (const [i, path] of partPaths.entries()) parts.push(await serve(path, `${PART_ROUTE}${i}/`));
    await page.goto(`${session.origin}${PAGE}`);
    await page.waitForFunction(() => window.__optflowcamRender !== undefined, undefined, { timeout: 120_000 });
    await page.evaluate(() => window.__optflowcamRender!.ready);
    const download = page.waitForEvent('download', { timeout: 0 });
    download.catch(() => undefined);
    const pageInput: PageRenderInput = { ...input, scene, parts };
    let result: PageRenderResult;
    try {
      result = await page.evaluate((i) => window.__optflowcamRender!.render(i), pageInput);
    } catch (e) {
      // Playwright prefixes the page's message with its own call site; keep the page's words.
      const message = e instanceof Error ? e.message.replace(/^page\.evaluate: (Error: )?/, '').split('\n')[0]! : String(e);
      throw new Error(errors.length > 0 ? `${message} (${errors.join('; ')})` : message);
    }
    await (await download).saveAs(part);
    renameSync(part, job.out);
    return result.bytes;
  } finally {
    rmSync(part, { force: true });
    await context.close().catch(() => undefined);
  }
}
