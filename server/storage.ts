/**
 * The share server's storage, as two small interfaces so each half can be replaced on its own
 * (README "Several servers: PostgreSQL and an S3 store"):
 *
 * - {@link SceneBlobs}: scene files addressed by their SHA-256 (the same scene uploaded twice
 *   is stored once). Embedded: files under `<data>/scenes/` (fileBlobs.ts). Shared: an
 *   S3-compatible bucket with the hash as object key, uploaded to a temporary key, then
 *   copied (s3Blobs.ts).
 * - {@link ShotIndex}: the published shots and which scenes exist. Embedded: SQLite
 *   (sqliteIndex.ts). Shared: PostgreSQL with the same two tables (pgIndex.ts).
 *
 * Durability contract (both halves): a call resolves only once its effect survives a crash
 * (fsync / committed transaction); a crash before that leaves nothing visible. A scene's bytes
 * are committed before its index row, and a shot row only references a scene row, so the
 * index never points at bytes that are not there.
 *
 * Several servers may share one index and one store: every decision that must not race
 * (commit a scene or reuse the stored one; forget an unused scene and delete its bytes) runs
 * under {@link ShotIndex.lockScene}, a lock the index holds for all of them (PostgreSQL
 * advisory locks), and the index's own constraints do the rest (unique ids, a shot's foreign
 * key to its scene). Nothing relies on memory shared inside one process.
 *
 * A backend that cannot be reached throws a 503 {@link Problem} with Retry-After (problem.ts
 * `unavailable`), never a half-done change.
 */
import type { SceneFormat } from './sceneCheck';

export interface SceneRecord {
  sha256: string;
  format: SceneFormat;
  bytes: number;
  /** When the scene was last uploaded (ms since epoch); protects it from collection while a publish is under way. */
  claimedAt: number;
}

export interface ShotRecord {
  id: string;
  /** The canonical document JSON (web/headless/model parseDocument output). */
  document: string;
  /** The scene file the shot needs, or null for sample scenes / no scene. */
  sceneSha256: string | null;
  /** The files added to its scene (the document's `scene.parts`), in order; each references a scene row like `sceneSha256`. */
  partSha256s: string[];
  /** SHA-256 (hex) of the delete token. */
  deleteTokenDigest: string;
  createdAt: number;
}

/** An upload being written: bytes go to a temporary place until {@link SceneBlobs.commit}. */
export interface PendingBlob {
  write(chunk: Uint8Array): Promise<void>;
  /** Flushes to stable storage and closes; the bytes may then be committed. */
  finish(): Promise<void>;
  /** Removes the temporary bytes (after a failure or when the scene already exists). */
  discard(): Promise<void>;
}

export interface SceneBlobs {
  begin(): Promise<PendingBlob>;
  /** Makes a finished upload the content of `sha256`, atomically (a reader sees all or nothing). */
  commit(pending: PendingBlob, sha256: string): Promise<void>;
  /** The bytes of `sha256` as a stream, with their size; null when absent. */
  open(sha256: string): Promise<{ size: number; stream: NodeJS.ReadableStream } | null>;
  remove(sha256: string): Promise<void>;
  /** Every stored hash with its last modification time (for collecting orphans). */
  list(): Promise<{ sha256: string; modifiedAt: number }[]>;
  /** Deletes temporary uploads last touched before `before` (left by a crash or a dropped connection). */
  discardStale(before: number): Promise<number>;
  /** Resolves when the store answers (GET /api/health). */
  ping(): Promise<void>;
  close(): Promise<void>;
}

export interface ShotIndex {
  scene(sha256: string): Promise<SceneRecord | undefined>;
  /** Inserts or refreshes a scene row (claimedAt = now). */
  claimScene(scene: SceneRecord): Promise<void>;
  /** Inserts a shot in one transaction; 'scene-missing' when its scene row does not exist, 'id-taken' on an id clash. */
  insertShot(shot: ShotRecord): Promise<'ok' | 'scene-missing' | 'id-taken'>;
  shot(id: string): Promise<ShotRecord | undefined>;
  deleteShot(id: string): Promise<boolean>;
  /** Scenes no shot uses, claimed before `before`: candidates for collection. */
  unusedScenes(before: number): Promise<string[]>;
  /** Deletes the scene row if no shot uses it and it was claimed before `before`; true when deleted. */
  forgetScene(sha256: string, before: number): Promise<boolean>;
  counts(): Promise<{ shots: number; scenes: number; sceneBytes: number }>;
  /** Runs `task` holding scene `sha256`'s lock, exclusive across every server on this index. */
  lockScene<T>(sha256: string, task: () => Promise<T>): Promise<T>;
  /** Resolves when the database answers (GET /api/health). */
  ping(): Promise<void>;
  close(): Promise<void>;
}
