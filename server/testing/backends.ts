/**
 * The backends the storage tests run on: SQLite + files always; PostgreSQL and SeaweedFS when
 * installed (one of each per test file, started by {@link startSharedServices}), each test on
 * a database and a key prefix of its own. Outside CI a missing server skips its tests with a
 * message naming what to install; in CI (CI=true) it fails them.
 */
import { randomBytes } from 'node:crypto';
import { mkdtemp, rm } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import pg from 'pg';
import { defaultConfig, type ServerConfig } from '../config';
import { IN_CI } from './ports';
import { POSTGRES_INSTALL_HINT, postgresBin, startPostgres, type TestPostgres } from './postgres';
import { SEAWEEDFS_INSTALL_HINT, TEST_S3_ENV, startSeaweed, weedBinary, type TestSeaweed } from './seaweedfs';

export type IndexKind = 'sqlite' | 'postgres';
export type BlobsKind = 'files' | 's3';

export interface Combo {
  name: string;
  index: IndexKind;
  blobs: BlobsKind;
}

export const COMBOS: readonly Combo[] = [
  { name: 'SQLite + files', index: 'sqlite', blobs: 'files' },
  { name: 'PostgreSQL + S3 (SeaweedFS)', index: 'postgres', blobs: 's3' },
  { name: 'PostgreSQL + files', index: 'postgres', blobs: 'files' },
  { name: 'SQLite + S3 (SeaweedFS)', index: 'sqlite', blobs: 's3' },
];

export const HAS_POSTGRES = postgresBin() !== null;
export const HAS_SEAWEEDFS = weedBinary() !== null;

/** Why `combo` cannot run here, or null. In CI nothing is skipped: the missing server fails the tests. */
export function skipReason(combo: Pick<Combo, 'index' | 'blobs'>): string | null {
  if (IN_CI) return null;
  if (combo.index === 'postgres' && !HAS_POSTGRES) return POSTGRES_INSTALL_HINT;
  if (combo.blobs === 's3' && !HAS_SEAWEEDFS) return SEAWEEDFS_INSTALL_HINT;
  return null;
}

export interface SharedServices {
  pg: TestPostgres | null;
  s3: TestSeaweed | null;
  dispose(): Promise<void>;
}

/** Starts the servers `combos` need (and can run); sets the S3 test credentials in the environment. */
export async function startSharedServices(combos: readonly Pick<Combo, 'index' | 'blobs'>[]): Promise<SharedServices> {
  const runnable = combos.filter((c) => skipReason(c) === null);
  const needPg = runnable.some((c) => c.index === 'postgres');
  const needS3 = runnable.some((c) => c.blobs === 's3');
  Object.assign(process.env, TEST_S3_ENV);
  const [pgServer, s3] = await Promise.all([needPg ? startPostgres() : null, needS3 ? startSeaweed() : null]);
  return {
    pg: pgServer,
    s3,
    dispose: async () => {
      pgServer?.dispose();
      await s3?.dispose();
    },
  };
}

/** A new, empty database on the test PostgreSQL; its URL. */
export async function freshDatabase(server: TestPostgres): Promise<string> {
  const name = `t_${randomBytes(6).toString('hex')}`;
  const admin = new pg.Client({ connectionString: server.url });
  await admin.connect();
  try {
    await admin.query(`CREATE DATABASE ${name}`);
  } finally {
    await admin.end();
  }
  return server.url.replace(/\/[^/]*$/, `/${name}`);
}

/** A server configuration on `combo` with fresh storage (a temporary data directory, database and key prefix). */
export async function freshConfig(combo: Pick<Combo, 'index' | 'blobs'>, services: SharedServices): Promise<{ config: ServerConfig; dispose(): Promise<void> }> {
  const base = await mkdtemp(join(tmpdir(), 'optflowcam-backends-'));
  const config = defaultConfig(base);
  config.dataDir = join(base, 'data');
  config.staticDir = null;
  config.port = 0;
  if (combo.index === 'postgres') {
    if (!services.pg) throw new Error(POSTGRES_INSTALL_HINT);
    config.database = await freshDatabase(services.pg);
  }
  if (combo.blobs === 's3') {
    if (!services.s3) throw new Error(SEAWEEDFS_INSTALL_HINT);
    config.blobs = { ...services.s3.location, prefix: `t-${randomBytes(6).toString('hex')}/` };
  }
  return { config, dispose: () => rm(base, { recursive: true, force: true }) };
}
