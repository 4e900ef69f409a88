/**
 * A real PostgreSQL for the tests: a fresh cluster in a temporary directory (initdb), started
 * with pg_ctl on a free port of 127.0.0.1, trust authentication, stopped and removed at the
 * end. The server binaries come from Debian's postgresql package (/usr/lib/postgresql/<v>/bin)
 * or PATH; as root they run as the `postgres` user (PostgreSQL refuses to run as root).
 * Without them the tests skip with what to install (CI=true: they fail; .ci/run installs it).
 */
import { spawnSync } from 'node:child_process';
import { chmodSync, chownSync, existsSync, mkdtempSync, readdirSync, rmSync } from 'node:fs';
import { userInfo } from 'node:os';
import { join } from 'node:path';
import { tmpdir } from 'node:os';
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
  stop(): void;
  start(): void;
  /** pg_ctl restart -m fast. */
  restart(): void;
  dispose(): void;
}

function runAsOwner(bin: string, args: string[], asPostgres: boolean): void {
  const run = asPostgres ? spawnSync('runuser', ['-u', 'postgres', '--', bin, ...args], { encoding: 'utf8' }) : spawnSync(bin, args, { encoding: 'utf8' });
  if (run.status !== 0) throw new Error(`${bin} ${args.join(' ')} failed (exit ${run.status}):\n${run.stdout}\n${run.stderr}`);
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
  const ctl = (...args: string[]) => runAsOwner(join(bin, 'pg_ctl'), ['-D', data, '-l', join(base, 'server.log'), '-w', '-t', '60', ...args], asPostgres);
  ctl('-o', options, 'start');
  let running = true;
  return {
    url: `postgres://optflowcam@127.0.0.1:${port}/postgres`,
    port: port!,
    stop: () => {
      ctl('-m', 'fast', 'stop');
      running = false;
    },
    start: () => {
      ctl('-o', options, 'start');
      running = true;
    },
    restart: () => ctl('-m', 'fast', '-o', options, 'restart'),
    dispose: () => {
      if (running) {
        try {
          ctl('-m', 'immediate', 'stop');
        } catch {
          // already gone
        }
      }
      rmSync(base, { recursive: true, force: true });
    },
  };
}
