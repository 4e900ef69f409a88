/**
 * A real PostgreSQL for the tests: a fresh cluster in a temporary directory (initdb), started
 * with pg_ctl on a free port of 127.0.0.1, trust authentication, stopped and removed at the
 * end. The server binaries come from Debian's postgresql package (/usr/lib/postgresql/<v>/bin)
 * or PATH; as root they run as the `postgres` user (PostgreSQL refuses to run as root).
 * Without them the tests skip with what to install (CI=true: they fail; .ci/run installs it).
 */
import { execFile, spawnSync } from 'node:child_process';
import { promisify } from 'node:util';
import { chmodSync, chownSync, existsSync, mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { tmpdir, userInfo } from 'node:os';
import { join } from 'node:path';
import { freePorts } from './ports';

export const POSTGRES_INSTALL_HINT = 'PostgreSQL is not installed (Debian/Ubuntu: apt-get install postgresql; or set OPTFLOWCAM_PG_BIN to the folder with initdb and pg_ctl)';

/** The folder holding initdb and pg_ctl, or null. */
export function postgresBin(): string | null {
  const candidates: string[] = [];
  if (process.env.OPTFLOWCAM_PG_BIN) candidates.push(process.env.OPTFLOWCAM_PG_BIN);
  const debian = '/usr/lib/postgresql';
  if (existsSync(debian)) {
    for (const v of readdirSync(debian).sort((a, b) => Number(b) - Number(a))) candidates.push(join(debian, v, 'bin'));
  }
  const which = spawnSync('sh', ['-c', 'command -v initdb'], { encoding: 'utf8' });
  if (which.status === 0 && which.stdout.trim()) candidates.push(join(which.stdout.trim(), '..'));
  return candidates.find((dir) => existsSync(join(dir, 'initdb')) && existsSync(join(dir, 'pg_ctl'))) ?? null;
}

export interface TestPostgres {
  /** postgres://optflowcam@127.0.0.1:<port>/postgres */
  url: string;
  port: number;
  /** pg_ctl stop (mode fast: running transactions are rolled back, connections cut). */
  stop(): Promise<void>;
  start(): Promise<void>;
  /** pg_ctl restart -m fast (asynchronous: requests keep arriving while it is down). */
  restart(): Promise<void>;
  dispose(): void;
}

function command(bin: string, args: string[], asPostgres: boolean): [string, string[]] {
  return asPostgres ? ['runuser', ['-u', 'postgres', '--', bin, ...args]] : [bin, args];
}

function runAsOwner(bin: string, args: string[], asPostgres: boolean): void {
  const run = spawnSync(...command(bin, args, asPostgres), { encoding: 'utf8' });
  if (run.status !== 0) throw new Error(`${bin} ${args.join(' ')} failed (exit ${run.status}):\n${run.stdout}\n${run.stderr}`);
}

async function runAsOwnerAsync(bin: string, args: string[], asPostgres: boolean): Promise<void> {
  try {
    await promisify(execFile)(...command(bin, args, asPostgres));
  } catch (error) {
    const e = error as { code?: number; stdout?: string; stderr?: string };
    throw new Error(`${bin} ${args.join(' ')} failed (exit ${e.code}):\n${e.stdout}\n${e.stderr}`);
  }
}

export async function startPostgres(): Promise<TestPostgres> {
  const bin = postgresBin();
  if (!bin) throw new Error(POSTGRES_INSTALL_HINT);
  const asPostgres = userInfo().uid === 0;
  const base = mkdtempSync(join(tmpdir(), 'optflowcam-pg-'));
  const data = join(base, 'data');
  if (asPostgres) {
    const id = spawnSync('id', ['-u', 'postgres'], { encoding: 'utf8' });
    const gid = spawnSync('id', ['-g', 'postgres'], { encoding: 'utf8' });
    if (id.status !== 0) throw new Error('running as root, but there is no `postgres` user to run PostgreSQL as (apt-get install postgresql creates it)');
    chownSync(base, Number(id.stdout), Number(gid.stdout));
    chmodSync(base, 0o700);
  }
  const [port] = await freePorts(1);
  runAsOwner(join(bin, 'initdb'), ['-D', data, '-U', 'optflowcam', '-A', 'trust', '-E', 'UTF8', '--no-sync', '--no-instructions'], asPostgres);
  const options = `-p ${port} -k ${base} -c listen_addresses=127.0.0.1 -c fsync=off -c max_connections=200`;
  const ctlArgs = (...args: string[]) => ['-D', data, '-l', join(base, 'server.log'), '-w', '-t', '60', ...args];
  const ctl = (...args: string[]) => runAsOwnerAsync(join(bin, 'pg_ctl'), ctlArgs(...args), asPostgres);
  await ctl('-o', options, 'start');
  let running = true;
  return {
    url: `postgres://optflowcam@127.0.0.1:${port}/postgres`,
    port: port!,
    stop: async () => {
      await ctl('-m', 'fast', 'stop');
      running = false;
    },
    start: async () => {
      await ctl('-o', options, 'start');
      running = true;
    },
    restart: () => ctl('-m', 'fast', '-o', options, 'restart'),
    dispose: () => {
      if (running) {
        try {
          runAsOwner(join(bin, 'pg_ctl'), ctlArgs('-m', 'immediate', 'stop'), asPostgres);
        } catch {
          // already gone
        }
      }
      rmSync(base, { recursive: true, force: true });
    },
  };
}
