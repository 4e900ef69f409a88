/**
 * A share server in a child process, as `npm run serve` runs it (`node cli/run.mjs serve`, which
 * rebuilds the cli/dist/serve.mjs bundle when stale — start the first server alone so two do
 * not build it at once), for the tests that need several servers and `kill -9`. Its stdout
 * (the banner, then one JSON line per request) is collected.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { join } from 'node:path';
import type { LogRecord } from '../requestLog';
import { REPO_ROOT, waitFor } from './ports';

export interface ServerProcess {
  url: string;
  port: number;
  child: ChildProcess;
  /** The JSON lines it has written so far. */
  records(): LogRecord[];
  /** Everything it printed (stdout and stderr). */
  output(): string;
  /** SIGKILL: no cleanup at all. */
  kill(): Promise<void>;
  /** SIGTERM and wait for a clean exit; the exit code. */
  stop(): Promise<number | null>;
}

/** Starts `npm run serve -- <args>` (without the editor build) on `port`; resolves once it listens. */
export async function spawnServer(port: number, args: readonly string[], env: Record<string, string> = {}): Promise<ServerProcess> {
  const child = spawn(process.execPath, [join(REPO_ROOT, 'cli', 'run.mjs'), 'serve', '--port', String(port), '--host', '127.0.0.1', ...args], { cwd: REPO_ROOT, env: { ...process.env, ...env }, stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '';
  child.stdout!.on('data', (b: Buffer) => (out += b.toString()));
  child.stderr!.on('data', (b: Buffer) => (out += b.toString()));
  const exited = new Promise<number | null>((resolve) => child.once('exit', (code) => resolve(code)));
  await waitFor(`the share server on port ${port}`, async () => {
    if (child.exitCode !== null) throw new Error(`the share server exited (${child.exitCode}):\n${out}`);
    return out.includes(`Publish: http://127.0.0.1:${port}/`);
  }, 120_000).catch((error: Error) => {
    child.kill('SIGKILL');
    throw new Error(`${error.message}\n${out.slice(-3000)}`);
  });
  return {
    url: `http://127.0.0.1:${port}`,
    port,
    child,
    records: () =>
      out
        .split('\n')
        .filter((line) => line.startsWith('{'))
        .map((line) => JSON.parse(line) as LogRecord),
    output: () => out,
    kill: async () => {
      child.kill('SIGKILL');
      await exited;
    },
    stop: async () => {
      child.kill('SIGTERM');
      return exited;
    },
  };
}
