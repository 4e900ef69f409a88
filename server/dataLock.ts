/**
 * The data directory's lock: `<data>/server.lock`, an SQLite file held in exclusive locking
 * mode for the server's lifetime, so a second server on the same directory fails at start
 * instead of racing this one. Taken whenever something lives in the directory (the SQLite
 * index or the scene files). The OS releases it when the process ends, however it ends — so
 * whoever holds it knows no other process is writing there (uploads left in tmp/ by a killed
 * server can go at once).
 */
import Database from 'better-sqlite3';
import { join } from 'node:path';

export const LOCK_FILE = 'server.lock';

export interface DataDirLock {
  release(): void;
}

/** Takes the data directory's lock, or throws a message saying another server has it. */
export function lockDataDir(dataDir: string): DataDirLock {
  const path = join(dataDir, LOCK_FILE);
  // No busy wait: the only other holder of the lock would be another server.
  const lock = new Database(path, { timeout: 0 });
  try {
    lock.pragma('locking_mode = EXCLUSIVE');
    lock.exec('CREATE TABLE IF NOT EXISTS held (pid INTEGER); BEGIN EXCLUSIVE; DELETE FROM held; INSERT INTO held VALUES (' + process.pid + '); COMMIT;');
  } catch (error) {
    lock.close();
    if ((error as { code?: string }).code === 'SQLITE_BUSY') throw new Error(`The data directory ${dataDir} is in use by another share server (${path} is locked).`);
    throw error;
  }
  return {
    release: () => {
      if (lock.open) lock.close();
    },
  };
}
