/**
 * The shot index in PostgreSQL (the `pg` driver), for several share servers at once: the same
 * two tables as the SQLite index (sqliteIndex.ts), created and migrated by the server at start.
 *
 * - Schema versions: `optflowcam_schema(version)` holds the version applied; {@link MIGRATIONS}
 *   are applied in order inside one transaction under an advisory lock, so servers starting
 *   together migrate once. A database written by a newer server is refused, untouched.
 * - Correctness across servers lives in the database: primary keys (a shot id, a scene hash),
 *   the shot → scene foreign key (a shot never references a scene another server just
 *   forgot: the delete then fails and the scene stays), and {@link PgShotIndex.lockScene}, a
 *   session advisory lock per scene hash held on a connection of its own.
 * - Every statement is a single autocommitted statement, so a crash or a lost connection
 *   leaves each change whole or absent. A database that cannot be reached (down, restarting,
 *   refusing connections) gives a 503 {@link Problem} with Retry-After.
 *
 * Times are milliseconds since the epoch in BIGINT columns (read back as numbers; they stay
 * far below 2^53), as in SQLite.
 */
import pg from 'pg';
import { redact } from './backendUrls';
import { unavailable } from './problem';
import type { SceneFormat } from './sceneCheck';
import type { SceneRecord, ShotIndex, ShotRecord } from './storage';

/** Each entry brings the schema from version i to i + 1. */
export const MIGRATIONS: readonly string[] = [
  `CREATE TABLE scenes (
     sha256 TEXT PRIMARY KEY,
     format TEXT NOT NULL CHECK (format IN ('glb', 'gltf')),
     bytes BIGINT NOT NULL,
     claimed_at BIGINT NOT NULL
   );
   CREATE TABLE shots (
     id TEXT PRIMARY KEY,
     document TEXT NOT NULL,
     scene_sha256 TEXT REFERENCES scenes(sha256),
     delete_token_sha256 TEXT NOT NULL,
     created_at BIGINT NOT NULL
   );
   CREATE INDEX shots_by_scene ON shots(scene_sha256);`,
  // 2: scenes may also be splat and point-cloud files (server/splatCheck.ts). PostgreSQL names the
  // column's inline CHECK scenes_format_check.
  `ALTER TABLE scenes DROP CONSTRAINT scenes_format_check;
   ALTER TABLE scenes ADD CONSTRAINT scenes_format_check CHECK (format IN ('glb', 'gltf', 'ply', 'spz', 'sog', 'pcd', 'ksplat', 'splat'));`,
  // 3: the files added to a shot's scene (Add to scene…), each referencing a scene row.
  `CREATE TABLE shot_parts (
     shot_id TEXT NOT NULL REFERENCES shots(id) ON DELETE CASCADE,
     position INTEGER NOT NULL,
     scene_sha256 TEXT NOT NULL REFERENCES scenes(sha256),
     PRIMARY KEY (shot_id, position)
   );
   CREATE INDEX shot_parts_by_scene ON shot_parts(scene_sha256);`,
];
/** A scene no shot uses, as its file or as an added part. */
const UNUSED = 'NOT EXISTS (SELECT 1 FROM shots WHERE scene_sha256 = scenes.sha256) AND NOT EXISTS (SELECT 1 FROM shot_parts WHERE scene_sha256 = scenes.sha256)';
export const SCHEMA_VERSION = MIGRATIONS.length;

/** Advisory-lock key of the migration (an arbitrary constant: "OFCmigr"). */
const MIGRATION_LOCK = 0x4f46436d696772n;
/** How long a request waits for a connection before the database counts as unreachable. */
const CONNECT_TIMEOUT_MS = 5000;
/** Statements never run longer than this (a stuck database must not hold requests forever). */
const STATEMENT_TIMEOUT_MS = 30_000;
/** Connections per server for queries, and for held scene locks. */
const POOL_SIZE = 10;
const LOCK_POOL_SIZE = 10;

/** SQLSTATE classes and codes that mean "the database is not available right now". */
const UNAVAILABLE_STATES = /^(08|57P0[1-3]|53300|53400)/;
const UNAVAILABLE_ERRNO = new Set(['ECONNREFUSED', 'ECONNRESET', 'EPIPE', 'ETIMEDOUT', 'ENOTFOUND', 'EAI_AGAIN', 'EHOSTUNREACH', 'ENETUNREACH']);

/** True when `error` says the database could not be reached (rather than refusing a statement). */
export function isConnectionError(error: unknown): boolean {
  const { code, message } = error as { code?: string; message?: string };
  if (typeof code === 'string' && (UNAVAILABLE_ERRNO.has(code) || UNAVAILABLE_STATES.test(code))) return true;
  return typeof message === 'string' && /Connection terminated|timeout exceeded when trying to connect|Client has encountered a connection error|Connection closed/i.test(message);
}

interface SceneRow {
  sha256: string;
  format: SceneFormat;
  bytes: string;
  claimed_at: string;
}

interface ShotRow {
  id: string;
  document: string;
  scene_sha256: string | null;
  delete_token_sha256: string;
  created_at: string;
}

/** The advisory-lock key of a scene: the first 64 bits of its hash, as a signed BIGINT. */
function sceneLockKey(sha256: string): string {
  return BigInt.asIntN(64, BigInt(`0x${sha256.slice(0, 16)}`)).toString();
}

export class PgShotIndex implements ShotIndex {
  private constructor(
    private readonly pool: pg.Pool,
    private readonly lockPool: pg.Pool,
  ) {}

  /** Connects, creates or migrates the schema, and returns the index. Throws a sentence when the database is unusable. */
  static async connect(url: string, log: (message: string) => void = () => undefined): Promise<PgShotIndex> {
    const options: pg.PoolConfig = { connectionString: url, connectionTimeoutMillis: CONNECT_TIMEOUT_MS, statement_timeout: STATEMENT_TIMEOUT_MS, application_name: 'optflowcam-share' };
    const pool = new pg.Pool({ ...options, max: POOL_SIZE });
    const lockPool = new pg.Pool({ ...options, max: LOCK_POOL_SIZE });
    // An idle connection dropped by the server (a restart) is an event, not a crash.
    for (const p of [pool, lockPool]) p.on('error', (error) => log(`database connection lost: ${error.message}`));
    try {
      await migrate(pool);
    } catch (error) {
      await Promise.all([pool.end(), lockPool.end()]);
      const reason = error instanceof Error ? error.message : String(error);
      throw new Error(`cannot use the database ${redact(url)}: ${reason}`);
    }
    return new PgShotIndex(pool, lockPool);
  }

  private async query<R extends pg.QueryResultRow>(text: string, values: unknown[] = []): Promise<pg.QueryResult<R>> {
    try {
      return await this.pool.query<R>(text, values);
    } catch (error) {
      if (isConnectionError(error)) throw unavailable('database', error);
      throw error;
    }
  }

  async scene(sha256: string): Promise<SceneRecord | undefined> {
    const { rows } = await this.query<SceneRow>('SELECT sha256, format, bytes, claimed_at FROM scenes WHERE sha256 = $1', [sha256]);
    const row = rows[0];
    return row && { sha256: row.sha256, format: row.format, bytes: Number(row.bytes), claimedAt: Number(row.claimed_at) };
  }

  async claimScene(scene: SceneRecord): Promise<void> {
    await this.query('INSERT INTO scenes (sha256, format, bytes, claimed_at) VALUES ($1, $2, $3, $4) ON CONFLICT (sha256) DO UPDATE SET claimed_at = GREATEST(scenes.claimed_at, excluded.claimed_at)', [scene.sha256, scene.format, scene.bytes, scene.claimedAt]);
  }

  async insertShot(shot: ShotRecord): Promise<'ok' | 'scene-missing' | 'id-taken'> {
    try {
      // One statement, so the shot and its parts go in together (or not at all).
      await this.query(
        `WITH shot AS (INSERT INTO shots (id, document, scene_sha256, delete_token_sha256, created_at) VALUES ($1, $2, $3, $4, $5) RETURNING id)
         INSERT INTO shot_parts (shot_id, position, scene_sha256) SELECT shot.id, part.ord - 1, part.sha FROM shot, unnest($6::text[]) WITH ORDINALITY AS part(sha, ord)`,
        [shot.id, shot.document, shot.sceneSha256, shot.deleteTokenDigest, shot.createdAt, shot.partSha256s],
      );
      return 'ok';
    } catch (error) {
      const code = (error as { code?: string }).code;
      if (code === '23503') return 'scene-missing'; // foreign_key_violation
      if (code === '23505') return 'id-taken'; // unique_violation
      throw error;
    }
  }

  async shot(id: string): Promise<ShotRecord | undefined> {
    const { rows } = await this.query<ShotRow>('SELECT id, document, scene_sha256, delete_token_sha256, created_at FROM shots WHERE id = $1', [id]);
    const row = rows[0];
    if (!row) return undefined;
    const parts = await this.query<{ scene_sha256: string }>('SELECT scene_sha256 FROM shot_parts WHERE shot_id = $1 ORDER BY position', [id]);
    return { id: row.id, document: row.document, sceneSha256: row.scene_sha256, partSha256s: parts.rows.map((p) => p.scene_sha256), deleteTokenDigest: row.delete_token_sha256, createdAt: Number(row.created_at) };
  }

  async deleteShot(id: string): Promise<boolean> {
    return ((await this.query('DELETE FROM shots WHERE id = $1', [id])).rowCount ?? 0) > 0;
  }

  async unusedScenes(before: number): Promise<string[]> {
    const { rows } = await this.query<{ sha256: string }>(`SELECT sha256 FROM scenes WHERE claimed_at < $1 AND ${UNUSED}`, [before]);
    return rows.map((r) => r.sha256);
  }

  async forgetScene(sha256: string, before: number): Promise<boolean> {
    try {
      const result = await this.query(`DELETE FROM scenes WHERE sha256 = $1 AND claimed_at < $2 AND ${UNUSED}`, [sha256, before]);
      return (result.rowCount ?? 0) > 0;
    } catch (error) {
      // A shot published on another server at this moment references the scene: it stays.
      if ((error as { code?: string }).code === '23503') return false;
      throw error;
    }
  }

  async counts(): Promise<{ shots: number; scenes: number; sceneBytes: number }> {
    const { rows } = await this.query<{ shots: string; scenes: string; scene_bytes: string | null }>('SELECT (SELECT count(*) FROM shots) AS shots, (SELECT count(*) FROM scenes) AS scenes, (SELECT sum(bytes) FROM scenes) AS scene_bytes');
    const row = rows[0]!;
    return { shots: Number(row.shots), scenes: Number(row.scenes), sceneBytes: Number(row.scene_bytes ?? 0) };
  }

  async lockScene<T>(sha256: string, task: () => Promise<T>): Promise<T> {
    const key = sceneLockKey(sha256);
    let client: pg.PoolClient;
    try {
      client = await this.lockPool.connect();
      await client.query('SELECT pg_advisory_lock($1)', [key]).catch((error: unknown) => {
        client.release(true);
        throw error;
      });
    } catch (error) {
      if (isConnectionError(error)) throw unavailable('database', error);
      throw error;
    }
    let broken = false;
    try {
      return await task();
    } finally {
      // Closing the connection releases the lock too, so a failed unlock only costs the connection.
      await client.query('SELECT pg_advisory_unlock($1)', [key]).catch(() => (broken = true));
      client.release(broken);
    }
  }

  async ping(): Promise<void> {
    await this.query('SELECT 1');
  }

  async close(): Promise<void> {
    await Promise.all([this.pool.end(), this.lockPool.end()]);
  }
}

/** Applies the migrations this database lacks, once, whichever server gets there first. */
async function migrate(pool: pg.Pool): Promise<void> {
  const client = await pool.connect();
  try {
    await client.query('BEGIN');
    await client.query('SELECT pg_advisory_xact_lock($1)', [MIGRATION_LOCK.toString()]);
    await client.query('CREATE TABLE IF NOT EXISTS optflowcam_schema (version INTEGER NOT NULL)');
    const { rows } = await client.query<{ version: number }>('SELECT version FROM optflowcam_schema');
    const version = rows[0]?.version ?? 0;
    if (version > SCHEMA_VERSION) {
      throw new Error(`it was written by a newer share server (schema ${version}; this one reads ${SCHEMA_VERSION}). Upgrade the server; the data is untouched.`);
    }
    for (let v = version; v < SCHEMA_VERSION; v++) await client.query(MIGRATIONS[v]!);
    if (rows.length === 0) await client.query('INSERT INTO optflowcam_schema (version) VALUES ($1)', [SCHEMA_VERSION]);
    else await client.query('UPDATE optflowcam_schema SET version = $1', [SCHEMA_VERSION]);
    await client.query('COMMIT');
  } catch (error) {
    await client.query('ROLLBACK').catch(() => undefined);
    throw error;
  } finally {
    client.release();
  }
}
