/**
 * Autosave of the document in browser storage, as JSON `{ savedAt, document }`
 * (`savedAt`: ISO 8601 UTC time of the save) under {@link AUTOSAVE_KEY}.
 *
 * It never loses data:
 * - Anything under the autosave key that cannot be restored (corrupt JSON, an invalid
 *   document, a document from a newer editor) is first copied verbatim to a new backup
 *   key `optflowcam.autosave.backup.<timestamp>` (an existing backup is never
 *   overwritten), and only replaced once the copy is verified.
 * - When no backup can be written (storage full), the unreadable text stays where it is
 *   and autosave is paused ({@link LoadOutcome} `held`, {@link SaveOutcome} `held`):
 *   {@link Autosave.save} checks before every write, so nothing overwrites it until it
 *   is backed up (retried on every save) or the user discards it.
 * - At most {@link MAX_AUTOSAVE_BACKUPS} backups are kept; the oldest are pruned when a
 *   new one is written (and at load), so backups cannot fill the quota. When the quota
 *   blocks a new backup and the oldest would be pruned anyway, it goes first.
 * - A full storage is reported as such (`cause: 'full'`), with a message that says the
 *   changes are not saved; the editor offers Export JSON next to it.
 */
import { parseDocument } from './document';
import { issueLine } from './parseText';
import { savedDocument } from './sceneParts';
import type { CameraDocument } from './schema';
import { describeStorageError, isQuotaError, type StorageLike } from './storage';

export const AUTOSAVE_KEY = 'optflowcam.autosave.v1';
export const AUTOSAVE_BACKUP_PREFIX = 'optflowcam.autosave.backup.';
/** Backups kept at most; older ones are removed when a new one is written. */
export const MAX_AUTOSAVE_BACKUPS = 3;

export type LoadOutcome =
  | { kind: 'empty' }
  | { kind: 'restored'; document: CameraDocument }
  /** Unreadable; copied to `backupKey` and removed from the autosave key. */
  | { kind: 'set-aside'; reason: string; backupKey: string }
  /** Unreadable, and no backup could be written: left under the autosave key, and autosave pauses until it is backed up or discarded. */
  | { kind: 'held'; reason: string };

export type SaveOutcome =
  | { ok: true }
  /** `full`: the storage quota; `held`: an unreadable autosave is in the way (see module comment); `unavailable`: any other storage error. */
  | { ok: false; cause: 'full' | 'held' | 'unavailable'; message: string };

/** What `saveAutosave` writes. */
export interface AutosaveRecord {
  savedAt: string;
  document: CameraDocument;
}

/**
 * The editor's autosave: {@link load} once at startup, then {@link save} after every
 * change. It remembers what it wrote, so it can tell its own save from anything else
 * under the key (which it checks, and backs up when unreadable, before overwriting).
 */
export class Autosave {
  private lastWritten: string | null = null;

  constructor(
    private readonly storage: StorageLike,
    private readonly now: () => Date = () => new Date(),
  ) {}

  /** Reads the autosave (see {@link loadAutosave}). */
  load(): LoadOutcome {
    const outcome = loadAutosave(this.storage, this.now());
    if (outcome.kind === 'restored') this.lastWritten = readKey(this.storage);
    return outcome;
  }

  /** Writes `doc` unless an unreadable autosave that cannot be backed up is in the way. Never throws. */
  save(doc: CameraDocument): SaveOutcome {
    const existing = readKey(this.storage);
    if (existing !== null && existing !== this.lastWritten && restore(existing).kind !== 'restored') {
      const backup = writeBackup(this.storage, existing, this.now());
      if (!backup.ok) return { ok: false, cause: 'held', message: heldMessage(backup.error) };
    }
    const outcome = saveAutosave(this.storage, doc, this.now());
    if (outcome.ok) this.lastWritten = readKey(this.storage);
    return outcome;
  }

  /** The text of an unreadable autosave still under the key (not backed up yet), or null. */
  heldText(): string | null {
    const existing = readKey(this.storage);
    return existing !== null && existing !== this.lastWritten && restore(existing).kind !== 'restored' ? existing : null;
  }

  /** Removes a held unreadable autosave (the user chose to discard it), so autosave can resume. */
  discardHeld(): void {
    if (this.heldText() === null) return;
    try {
      this.storage.removeItem(AUTOSAVE_KEY);
    } catch {
      // Storage refused; the next save reports it.
    }
  }
}

/** Writes the document. Storage errors (e.g. quota exceeded) are returned as a message, not thrown. */
export function saveAutosave(storage: StorageLike, doc: CameraDocument, now: Date = new Date()): SaveOutcome {
  const record: AutosaveRecord = { savedAt: now.toISOString(), document: savedDocument(doc) };
  try {
    storage.setItem(AUTOSAVE_KEY, JSON.stringify(record));
    return { ok: true };
  } catch (error) {
    if (isQuotaError(error)) {
      return { ok: false, cause: 'full', message: 'Autosave failed: the browser storage for this page is full, so your changes are not saved in this browser. Export JSON keeps them in a file.' };
    }
    return { ok: false, cause: 'unavailable', message: `Autosave failed: ${describeStorageError(error)}. Your changes are not saved in this browser; Export JSON keeps them in a file.` };
  }
}

/**
 * Reads the autosave. Empty (or unreadable storage) → `empty`; a valid document
 * (migrated if older) → `restored`; anything else → `set-aside` with the reason
 * and the key holding the untouched text, or `held` when no copy could be written.
 */
export function loadAutosave(storage: StorageLike, now: Date = new Date()): LoadOutcome {
  let raw: string | null;
  try {
    raw = storage.getItem(AUTOSAVE_KEY);
  } catch {
    return { kind: 'empty' }; // storage disabled (e.g. privacy settings): nothing can be restored or lost
  }
  pruneBackups(storage, MAX_AUTOSAVE_BACKUPS);
  if (raw === null || raw === '') return { kind: 'empty' };
  const problem = restore(raw);
  if (problem.kind === 'restored') return problem;
  const backup = writeBackup(storage, raw, now);
  if (!backup.ok) {
    return {
      kind: 'held',
      reason: `${problem.reason} Copying it to a backup failed (${describeStorageError(backup.error)}), so it was left in place under "${AUTOSAVE_KEY}" and autosave is paused until there is room: your changes are not saved in this browser.`,
    };
  }
  try {
    storage.removeItem(AUTOSAVE_KEY);
  } catch {
    // The copy exists; the next save replaces the original.
  }
  return { kind: 'set-aside', reason: `${problem.reason} It was kept aside, unchanged, under the storage key "${backup.key}".`, backupKey: backup.key };
}

/** Keys of the autosave backups, oldest first. */
export function backupKeys(storage: StorageLike): string[] {
  const keys: string[] = [];
  try {
    for (let i = 0; i < storage.length; i++) {
      const key = storage.key(i);
      if (key?.startsWith(AUTOSAVE_BACKUP_PREFIX)) keys.push(key);
    }
  } catch {
    return [];
  }
  return keys.sort(compareBackupKeys);
}

function readKey(storage: StorageLike): string | null {
  try {
    return storage.getItem(AUTOSAVE_KEY);
  } catch {
    return null;
  }
}

function heldMessage(error: unknown): string {
  return `Autosave is paused: the earlier autosave that could not be read is still stored, and there is no room to back it up (${describeStorageError(error)}). Your changes are not saved in this browser; Export JSON keeps them in a file.`;
}

function restore(raw: string): { kind: 'restored'; document: CameraDocument } | { kind: 'problem'; reason: string } {
  let parsed: unknown;
  try {
    parsed = JSON.parse(raw);
  } catch {
    return { kind: 'problem', reason: 'The autosaved data is not valid JSON (it may have been cut off while saving).' };
  }
  if (typeof parsed !== 'object' || parsed === null || !('document' in parsed)) {
    return { kind: 'problem', reason: 'The autosaved data does not contain a document.' };
  }
  const result = parseDocument((parsed as { document: unknown }).document);
  if (result.ok) return { kind: 'restored', document: result.document };
  const more = result.issues.length > 1 ? ` (and ${result.issues.length - 1} more problems)` : '';
  return { kind: 'problem', reason: `The autosaved document cannot be opened: ${issueLine(result.issues[0]!)}${more}` };
}

type BackupResult = { ok: true; key: string } | { ok: false; error: unknown };

/**
 * Copies `raw` to a fresh backup key and verifies it; then prunes to MAX_AUTOSAVE_BACKUPS.
 * A quota error with the maximum already kept removes the oldest first (it would be
 * pruned after the write anyway) and retries.
 */
function writeBackup(storage: StorageLike, raw: string, now: Date): BackupResult {
  try {
    const key = freeBackupKey(storage, now);
    for (;;) {
      try {
        storage.setItem(key, raw);
        break;
      } catch (error) {
        const existing = backupKeys(storage);
        if (!isQuotaError(error) || existing.length < MAX_AUTOSAVE_BACKUPS) throw error;
        storage.removeItem(existing[0]!);
      }
    }
    if (storage.getItem(key) !== raw) throw new Error('the copy read back differs from the original');
    pruneBackups(storage, MAX_AUTOSAVE_BACKUPS, key);
    return { ok: true, key };
  } catch (error) {
    return { ok: false, error };
  }
}

/** Removes the oldest backups until at most `keep` remain (never `spare`). */
function pruneBackups(storage: StorageLike, keep: number, spare?: string): void {
  try {
    const keys = backupKeys(storage).filter((k) => k !== spare);
    const excess = keys.length + (spare === undefined ? 0 : 1) - keep;
    for (const key of keys.slice(0, Math.max(0, excess))) storage.removeItem(key);
  } catch {
    // Pruning is housekeeping; a failure leaves the backups as they are.
  }
}

/** `optflowcam.autosave.backup.<ISO time>`, with `-2`, `-3`, … appended if that key is taken. */
function freeBackupKey(storage: StorageLike, now: Date): string {
  const base = `${AUTOSAVE_BACKUP_PREFIX}${now.toISOString()}`;
  let key = base;
  for (let n = 2; storage.getItem(key) !== null; n++) key = `${base}-${n}`;
  return key;
}

/** Oldest first: by timestamp, then by the `-n` counter of keys made in the same millisecond. */
function compareBackupKeys(a: string, b: string): number {
  const split = (key: string): [string, number] => {
    const match = /^(.*?)(?:-(\d+))?$/.exec(key.slice(AUTOSAVE_BACKUP_PREFIX.length))!;
    return [match[1]!, match[2] === undefined ? 1 : Number(match[2])];
  };
  const [ta, na] = split(a);
  const [tb, nb] = split(b);
  return ta < tb ? -1 : ta > tb ? 1 : na - nb;
}
