/**
 * The share server's storage, as two small interfaces so each half can be replaced on its own
 * when a team outgrows one machine (README "Running the share server for a team"):
 *
 * - {@link SceneBlobs}: scene files addressed by their SHA-256 (the same scene uploaded twice
 *   is stored once). Embedded: files under `<data>/scenes/` (fileBlobs.ts). Replacement: an
 *   S3-compatible bucket with the hash as object key (upload to a temporary key, then copy).
 * - {@link ShotIndex}: the published shots and which scenes exist. Embedded: SQLite
 *   (sqliteIndex.ts). Replacement: a server database with the same two tables.
 *
 * Durability contract (both halves): a call resolves only once its effect survives a crash
 * (fsync / committed transaction); a crash before that leaves nothing visible. A scene's bytes
 * are committed before its index row, and a shot row only references a scene row, so the
 * index never points at bytes that are not there.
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
  /** SHA-256 (hex) of the delete token. */
  deleteTokenDigest: string;
  createdAt: number;
}

/** An upload being written: bytes go to a temporary place until {@link SceneBlobs.commit}. */
export interface PendingBlob {
  write(chunk: Uint8Array): Promise<void>;
  /** Reads back `length` bytes at `offset` of what was written (for the content check). */
  read(offset: number, length: number): Promise<Uint8Array>;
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
  close(): Promise<void>;
}
