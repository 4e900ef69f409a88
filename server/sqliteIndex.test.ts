import { describe, expect, it } from 'vitest';
import Database from 'better-sqlite3';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { INDEX_FILE, SqliteShotIndex } from './sqliteIndex';

describe('SqliteShotIndex schema migration', () => {
  it('opens a version-1 index (glTF scenes only) and then stores splat scenes, keeping every row', async () => {
    const dir = mkdtempSync(join(tmpdir(), 'shots-v1-'));
    try {
      const v1 = new Database(join(dir, INDEX_FILE));
      v1.exec(`CREATE TABLE scenes (sha256 TEXT PRIMARY KEY NOT NULL, format TEXT NOT NULL CHECK (format IN ('glb', 'gltf')), bytes INTEGER NOT NULL, claimed_at INTEGER NOT NULL) WITHOUT ROWID;
        CREATE TABLE shots (id TEXT PRIMARY KEY NOT NULL, document TEXT NOT NULL, scene_sha256 TEXT REFERENCES scenes(sha256), delete_token_sha256 TEXT NOT NULL, created_at INTEGER NOT NULL);
        INSERT INTO scenes VALUES ('${'a'.repeat(64)}', 'glb', 12, 1);
        INSERT INTO shots VALUES ('shot1', '{}', '${'a'.repeat(64)}', 'x', 2);`);
      v1.pragma('user_version = 1');
      v1.close();
      const index = new SqliteShotIndex(dir);
      try {
        expect(await index.scene('a'.repeat(64))).toMatchObject({ format: 'glb', bytes: 12 });
        expect(await index.shot('shot1')).toMatchObject({ id: 'shot1', partSha256s: [] });
        await index.claimScene({ sha256: 'b'.repeat(64), format: 'spz', bytes: 40, claimedAt: 3 });
        expect(await index.scene('b'.repeat(64))).toMatchObject({ format: 'spz', bytes: 40 });
      } finally {
        await index.close();
      }
      const reopened = new Database(join(dir, INDEX_FILE), { readonly: true });
      expect(reopened.pragma('user_version', { simple: true })).toBe(3);
      reopened.close();
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});
