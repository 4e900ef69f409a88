/**
 * `npm run serve`: the share server (bundled by cli/build.mjs into cli/dist/serve.mjs and
 * started by `node cli/run.mjs serve`, after `npm run serve` has built the editor into dist/).
 * Prints a short banner, then one JSON line per request on stdout. Runs until SIGINT/SIGTERM,
 * then lets uploads in flight finish (--shutdown-grace) and closes the storage cleanly.
 */
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { USAGE, parseServeArgs } from '../../server/config';
import { formatBytes } from '../../server/problem';
import { jsonLines } from '../../server/requestLog';
import { startShareServer } from '../../server/server';
import { checkoutRoot } from '../checkout';

const ROOT = checkoutRoot();

/** Resolves with the exit code: 0 after a clean shutdown, 1 when the server cannot start, 2 for bad options. */
export async function main(argv: readonly string[]): Promise<number> {
  const parsed = parseServeArgs(argv, ROOT, process.cwd(), process.env);
  if (parsed.kind === 'help') {
    console.log(USAGE);
    return 0;
  }
  if (parsed.kind === 'error') {
    console.error(`error: ${parsed.message}\n\n${USAGE}`);
    return 2;
  }
  const { config } = parsed;
  if (config.staticDir && !existsSync(join(config.staticDir, 'index.html'))) {
    console.error(`warning: the editor is not built (${join(config.staticDir, 'index.html')} is missing); only the API is served. Use npm run serve, which builds it first.`);
  }
  let server;
  try {
    server = await startShareServer(config, jsonLines(process.stdout));
  } catch (error) {
    console.error(`error: the share server cannot start: ${error instanceof Error ? error.message : String(error)}`);
    return 1;
  }
  const counts = await server.service.index.counts();
  const { limits } = config;
  console.log(`OptFlowCam editor with Publish: ${server.url}/`);
  console.log(`  shots: ${server.storage.index}; scenes: ${server.storage.blobs} (${counts.shots} shots, ${counts.scenes} scenes, ${formatBytes(counts.sceneBytes)})`);
  console.log(`  limits: scenes up to ${formatBytes(limits.maxSceneBytes)}, documents up to ${formatBytes(limits.maxDocumentBytes)}, ${limits.publish.perHour} publishes per client and hour`);
  if (config.database !== null) console.log('  rate limits count per server process (README "Several servers")');
  if (config.host === '127.0.0.1' || config.host === 'localhost') console.log('  only this machine can connect; use --host 0.0.0.0 to serve a team');
  console.log('  health: GET /api/health; one JSON line per request follows');
  const running = server;
  return new Promise<number>((resolve) => {
    const stop = (signal: string) => {
      console.log(`${signal}: closing the share server (requests in flight get ${config.shutdownGraceMs / 1000} s)…`);
      void running.close().then(() => resolve(0));
    };
    process.once('SIGINT', () => stop('SIGINT'));
    process.once('SIGTERM', () => stop('SIGTERM'));
  });
}
