/**
 * The share server for browser tests: the editor built with vite into a temporary folder and
 * served with the share API on a free port over a temporary data directory — what
 * `npm run serve` runs, started in the test process so each spec gets a clean server.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { defaultConfig, type ServerConfig } from '../server/config';
import { startShareServer, type RunningServer } from '../server/server';

const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));

export interface E2eShareServer extends RunningServer {
  config: ServerConfig;
  dispose(): Promise<void>;
}

/** Builds the editor with vite into a temporary folder; its base folder (holding dist/). */
function buildEditor(): string {
  const base = mkdtempSync(join(tmpdir(), 'optflowcam-e2e-share-'));
  const outDir = join(base, 'dist');
  const built = spawnSync(process.execPath, [join(ROOT, 'node_modules', 'vite', 'bin', 'vite.js'), 'build', '--outDir', outDir, '--emptyOutDir', '--logLevel', 'error'], { cwd: ROOT, encoding: 'utf8' });
  if (built.status !== 0) throw new Error(`vite build failed (exit ${built.status}):\n${built.stdout}\n${built.stderr}`);
  return base;
}

async function startOn(base: string, patch: (config: ServerConfig) => void, own: boolean): Promise<E2eShareServer> {
  const config = defaultConfig(ROOT);
  config.dataDir = join(base, 'data');
  config.staticDir = join(base, 'dist');
  config.port = 0;
  patch(config);
  const server = await startShareServer(config, (record) => {
    if (record.level !== 'info') console.error(JSON.stringify(record));
  });
  return {
    ...server,
    config,
    dispose: async () => {
      await server.close();
      if (own) rmSync(base, { recursive: true, force: true });
    },
  };
}

export async function startE2eShareServer(patch: (config: ServerConfig) => void = () => undefined): Promise<E2eShareServer> {
  return startOn(buildEditor(), patch, true);
}

/**
 * `count` share servers serving one build of the editor, each configured by `patch` (e.g. the
 * same PostgreSQL and S3 store); disposing the last removes the build.
 */
export async function startE2eShareServers(count: number, patch: (config: ServerConfig, i: number) => void): Promise<E2eShareServer[]> {
  const base = buildEditor();
  const servers: E2eShareServer[] = [];
  for (let i = 0; i < count; i++) servers.push(await startOn(base, (c) => patch(c, i), i === count - 1));
  return servers;
}
