/**
 * The shot index in one SQLite file, `<data>/shots.sqlite` (better-sqlite3): write-ahead log
 * with `synchronous = FULL`, so a committed shot survives a crash or power loss; foreign keys
 * on, so a shot can only reference a scene row that exists. One server owns the file: the
 * caller holds the data directory's lock (dataLock.ts) while it is open, so the scene locks
 * are in-process ({@link KeyedLock}). The index stays readable for online backups (sqlite3
 * .backup, better-sqlite3's backup()).
 *
 * better-sqlite3 is synchronous; each method is one statement or one transaction and returns
 * a settled promise to fit the {@link ShotIndex} interface a networked database implements.
 */
import Database from 'better-sqlite3';
import { join } from 'node:path';
import type { SceneFormat } from './sceneCheck';
import { KeyedLock } from './keyedLock';
import type { SceneRecord, ShotIndex, ShotRecord } from './storage';

/** 2: scenes may also be splat and point-cloud files (the format list below). 3: shot_parts (files added to a shot's scene). */
const SCHEMA_VERSION = 3;

/** The `format` values the scenes table admits (SceneFormat). */
const FORMATS = "('glb', 'gltf', 'ply', 'spz', 'sog', 'pcd', 'ksplat', 'splat')";

const SCHEMA = `
CREATE TABLE IF NOT EXISTS scenes (
  sha256 TEXT PRIMARY KEY NOT NULL,
  format TEXT NOT NULL CHECK (format IN ${FORMATS}),
  bytes INTEGER NOT NULL,
  claimed_at INTEGER NOT NULL
) WITHOUT ROWID;
CREATE TABLE IF NOT EXISTS shots (
  id TEXT PRIMARY KEY NOT NULL,
  document TEXT NOT NULL,
  scene_sha256 TEXT REFERENCES scenes(sha256),
  delete_token_sha256 TEXT NOT NULL,
  created_at INTEGER NOT NULL
);
CREATE INDEX IF NOT EXISTS shots_by_scene ON shots(scene_sha256);
CREATE TABLE IF NOT EXISTS shot_parts (
  shot_id TEXT NOT NULL REFERENCES shots(id) ON DELETE CASCADE,
  position INTEGER NOT NULL,
  scene_sha256 TEXT NOT NULL REFERENCES scenes(sha256),
  PRIMARY KEY (shot_id, position)
) WITHOUT ROWID;
CREATE INDEX IF NOT EXISTS shot_parts_by_scene ON shot_parts(scene_sha256);
`;
/** A scene no shot uses, as its file or as an added part. */
const UNUSED = 'NOT EXISTS (SELECT 1 FROM shots WHERE scene_sha256 = scenes.sha256) AND NOT EXISTS (SELECT 1 FROM shot_parts WHERE scene_sha256 = scenes.sha256)';

interface SceneRow {
  sha256: string;
  format: SceneFormat;
  bytes: number;
  claimed_at: number;
}

interface ShotRow {
  id: string;
  document: string;
  scene_sha256: string | null;
  delete_token_sha256: string;
  created_at: number;
}

export const INDEX_FILE = 'shots.sqlite';
/**
 * Version 1 → 2: the scenes table's CHECK admits the splat and point formats. SQLite cannot
 * alter a CHECK, so the table is rebuilt in one transaction (rows copied, foreign keys off
 * while the table is replaced, checked after).
 */
function migrateFromVersion1(db: Database.Database): void {
  db.pragma('foreign_keys = OFF');
  try {
    db.transaction(() => {
      db.exec(`CREATE TABLE scenes_v2 (sha256 TEXT PRIMARY KEY NOT NULL, format TEXT NOT NULL CHECK (format IN ${FORMATS}), bytes INTEGER NOT NULL, claimed_at INTEGER NOT NULL) WITHOUT ROWID;
        INSERT INTO scenes_v2 SELECT sha256, format, bytes, claimed_at FROM scenes;
        DROP TABLE scenes;
        ALTER TABLE scenes_v2 RENAME TO scenes;`);
      const broken = db.pragma('foreign_key_check') as unknown[];
      if (broken.length > 0) throw new Error(`the scenes table could not be migrated: ${broken.length} shots lost their scene`);
      db.pragma('user_version = 2');
    })();
  } finally {
    db.pragma('foreign_keys = ON');
  }
}

export class SqliteShotIndex implements ShotIndex {
  private readonly db: Database.Database;
  private readonly statements;
  private readonly locks = new KeyedLock();

  /** Opens (or creates) the index of `dataDir`, whose lock (dataLock.ts) the caller holds. */
  constructor(dataDir: string) {
    const path = join(dataDir, INDEX_FILE);
    // A backup reading the index may hold it for a moment.
    this.db = new Database(path, { timeout: 5000 });
    this.db.pragma('journal_mode = WAL');
    this.db.pragma('synchronous = FULL');
    this.db.pragma('foreign_keys = ON');
    const version = this.db.pragma('user_version', { simple: true }) as number;
    if (version > SCHEMA_VERSION) {
      this.db.close();
      throw new Error(`${path} was written by a newer share server (schema ${version}; this one reads ${SCHEMA_VERSION}). Upgrade the server; the data is untouched.`);
    }
    if (version === 1) migrateFromVersion1(this.db);
    this.db.exec(SCHEMA);
    this.db.pragma(`user_version = ${SCHEMA_VERSION}`);
    const db = this.db;
    this.statements = {
      scene: db.prepare<[string], SceneRow>('SELECT sha256, format, bytes, claimed_at FROM scenes WHERE sha256 = ?'),
      claimScene: db.prepare('INSERT INTO scenes (sha256, format, bytes, claimed_at) VALUES (@sha256, @format, @bytes, @claimedAt) ON CONFLICT(sha256) DO UPDATE SET claimed_at = excluded.claimed_at'),
      sceneExists: db.prepare<[string], { one: number }>('SELECT 1 AS one FROM scenes WHERE sha256 = ?'),
      shotExists: db.prepare<[string], { one: number }>('SELECT 1 AS one FROM shots WHERE id = ?'),
      insertShot: db.prepare('INSERT INTO shots (id, document, scene_sha256, delete_token_sha256, created_at) VALUES (@id, @document, @sceneSha256, @deleteTokenDigest, @createdAt)'),
      shot: db.prepare<[string], ShotRow>('SELECT id, document, scene_sha256, delete_token_sha256, created_at FROM shots WHERE id = ?'),
      insertPart: db.prepare<[string, number, string]>('INSERT INTO shot_parts (shot_id, position, scene_sha256) VALUES (?, ?, ?)'),
      parts: db.prepare<[string], { scene_sha256: string }>('SELECT scene_sha256 FROM shot_parts WHERE shot_id = ? ORDER BY position'),
      deleteShot: db.prepare<[string]>('DELETE FROM shots WHERE id = ?'),
      unusedScenes: db.prepare<[number], { sha256: string }>(`SELECT sha256 FROM scenes WHERE claimed_at < ? AND ${UNUSED}`),
      forgetScene: db.prepare<[string, number]>(`DELETE FROM scenes WHERE sha256 = ? AND claimed_at < ? AND ${UNUSED}`),
      counts: db.prepare<[], { shots: number; scenes: number; sceneBytes: number | null }>('SELECT (SELECT count(*) FROM shots) AS shots, (SELECT count(*) FROM scenes) AS scenes, (SELECT sum(bytes) FROM scenes) AS sceneBytes'),
    };
  }

  async scene(sha256: string): Promise<SceneRecord | undefined> {
    const row = this.statements.scene.get(sha256);
    return row && { sha256: row.sha256, format: row.format, bytes: row.bytes, claimedAt: row.claimed_at };
  }

  async claimScene(scene: SceneRecord): Promise<void> {
    this.statements.claimScene.run(scene);
  }

  async insertShot(shot: ShotRecord): Promise<'ok' | 'scene-missing' | 'id-taken'> {
    const { statements } = this;
    return this.db.transaction(() => {
      const needed = shot.sceneSha256 === null ? shot.partSha256s : [shot.sceneSha256, ...shot.partSha256s];
      if (needed.some((sha) => !statements.sceneExists.get(sha))) return 'scene-missing' as const;
      if (statements.shotExists.get(shot.id)) return 'id-taken' as const;
      const { partSha256s: _parts, ...row } = shot;
      statements.insertShot.run(row);
      shot.partSha256s.forEach((sha, i) => statements.insertPart.run(shot.id, i, sha));
      return 'ok' as const;
    }).immediate();
  }

  async shot(id: string): Promise<ShotRecord | undefined> {
    const row = this.statements.shot.get(id);
    if (!row) return undefined;
    const partSha256s = this.statements.parts.all(id).map((p) => p.scene_sha256);
    return { id: row.id, document: row.document, sceneSha256: row.scene_sha256, partSha256s, deleteTokenDigest: row.delete_token_sha256, createdAt: row.created_at };
  }

  async deleteShot(id: string): Promise<boolean> {
    return this.statements.deleteShot.run(id).changes > 0;
  }

  async unusedScenes(before: number): Promise<string[]> {
    return this.statements.unusedScenes.all(before).map((r) => r.sha256);
  }

  async forgetScene(sha256: string, before: number): Promise<boolean> {
    return this.statements.forgetScene.run(sha256, before).changes > 0;
  }

  async counts(): Promise<{ shots: number; scenes: number; sceneBytes: number }> {
    const row = this.statements.counts.get()!;
    return { shots: row.shots, scenes: row.scenes, sceneBytes: row.sceneBytes ?? 0 };
  }

  lockScene<T>(sha256: string, task: () => Promise<T>): Promise<T> {
    return this.locks.run(sha256, task);
  }

  async ping(): Promise<void> {
    this.db.prepare('SELECT 1').get();
  }

  async close(): Promise<void> {
    if (this.db.open) this.db.close();
  }
}
