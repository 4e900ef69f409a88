/**
 * `npm run render` (bundled by cli/build.mjs into cli/dist/render.mjs and
 * started by `node cli/run.mjs render`): wires the file system, the wasm core (to check the path
 * before a browser starts) and the headless-Chromium driver into runRender.
 */
import { accessSync, closeSync, constants, existsSync, openSync, readFileSync, statSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { loadNodeCore } from '../checkout';
import { openSession, renderInBrowser, type RenderSession } from './renderBrowser';
import { runRender } from './renderCommand';

// The render benchmark (scripts/bench/render.mjs) serves and opens the same page.
export { launchBrowser, serveApp } from './renderBrowser';

/** Throws unless a new file can be created at `path` (the directory exists and is writable). */
function checkWritable(path: string): void {
  const dir = dirname(resolve(path));
  if (!existsSync(dir)) throw new Error(`the folder ${dir} does not exist`);
  accessSync(dir, constants.W_OK);
  if (existsSync(path)) accessSync(path, constants.W_OK);
}

export async function main(argv: readonly string[]): Promise<number> {
  const tty = process.stderr.isTTY === true;
  let shownTenth = -1;
  let session: RenderSession | null = null;
  const interrupted = () => {
    process.stderr.write(tty ? '\r\x1b[2K' : '');
    console.error('render: interrupted; nothing was written.');
    void session?.close().finally(() => process.exit(130));
  };
  process.once('SIGINT', interrupted);
  process.once('SIGTERM', interrupted);
  try {
    return await runRender(argv, {
      fileSize: (path) => statSync(path).size,
      readText: (path) => readFileSync(path, 'utf8'),
      checkReadable: (path) => closeSync(openSync(path, 'r')),
      checkWritable,
      loadCore: () => loadNodeCore(),
      render: async (job, progress) => {
        session = await openSession();
        try {
          return await renderInBrowser(session, job, progress);
        } finally {
          await session.close();
          session = null;
        }
      },
      out: (line) => console.log(line),
      err: (line) => console.error(line),
      progress: (text, fraction) => {
        // One line, rewritten in place on a terminal; in a log (CI), a line per tenth of the frames.
        if (tty) process.stderr.write(`\r\x1b[2K${text}`);
        else if (text !== '' && (fraction === null || Math.floor(10 * fraction) > shownTenth)) {
          shownTenth = fraction === null ? -1 : Math.floor(10 * fraction);
          process.stderr.write(`${text}\n`);
        }
      },
    });
  } finally {
    process.off('SIGINT', interrupted);
    process.off('SIGTERM', interrupted);
  }
}
