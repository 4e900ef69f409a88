/**
 * Opens the storage the configuration names: the shot index (SQLite under --data, or
 * PostgreSQL with --database) and the scene store (files under --data, or an S3 bucket with
 * --blobs). Whenever something lives in the data directory the server takes its lock
 * (dataLock.ts): one process per directory. Holding it, the server knows that uploads left in
 * `tmp/` are from a server that died, and removes them at once.
 */
import { mkdir } from 'node:fs/promises';
import { redact } from './backendUrls';
import type { ServerConfig } from './config';
import { lockDataDir, type DataDirLock } from './dataLock';
import { FileSceneBlobs } from './fileBlobs';
import { PgShotIndex } from './pgIndex';
import { S3SceneBlobs } from './s3Blobs';
import { SqliteShotIndex } from './sqliteIndex';
import type { SceneBlobs, ShotIndex } from './storage';

export interface Backends {
  index: ShotIndex;
  blobs: SceneBlobs;
  /** "SQLite in /srv/data", "PostgreSQL at db:5432/shots", … for the start banner. */
  describe: { index: string; blobs: string };
  close(): Promise<void>;
}

export async function openBackends(config: ServerConfig, log: (message: string) => void = () => undefined): Promise<Backends> {
  const local = config.database === null || config.blobs === null;
  let lock: DataDirLock | null = null;
  const opened: { close(): Promise<void> }[] = [];
  const closeAll = async () => {
    for (const part of opened.reverse()) await part.close().catch(() => undefined);
    lock?.release();
  };
  try {
    if (local) {
      await mkdir(config.dataDir, { recursive: true });
      lock = lockDataDir(config.dataDir);
    }
    const index: ShotIndex = config.database === null ? new SqliteShotIndex(config.dataDir) : await PgShotIndex.connect(config.database, log);
    opened.push(index);
    let blobs: SceneBlobs;
    if (config.blobs === null) {
      const files = await FileSceneBlobs.create(config.dataDir);
      // The lock is ours: nobody else is writing to tmp/.
      await files.discardStale(Infinity);
      blobs = files;
    } else {
      blobs = await S3SceneBlobs.connect(config.blobs);
    }
    opened.push(blobs);
    const s3 = config.blobs;
    return {
      index,
      blobs,
      describe: {
        index: config.database === null ? `SQLite in ${config.dataDir}` : `PostgreSQL ${redact(config.database)}`,
        blobs: s3 === null ? `files in ${config.dataDir}` : `s3://${s3.bucket}/${s3.prefix}${s3.endpoint ? ` at ${s3.endpoint}` : ''}`,
      },
      close: closeAll,
    };
  } catch (error) {
    await closeAll();
    throw error;
  }
}
