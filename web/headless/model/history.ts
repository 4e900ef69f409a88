/**
 * Undo/redo over immutable document snapshots (documents are small and edits
 * share unchanged keyframes, so a snapshot per entry is cheap).
 *
 * - `apply` makes one entry; a change that returns the same document makes none.
 * - A drag is a transaction: `begin`, any number of `update`s (live, no entries),
 *   then `commit` (one entry, if anything changed) or `cancel` (back to the
 *   document from before `begin`). Starting anything else during a transaction
 *   (`apply`, `begin`, `undo`, `redo`, `replace`) cancels it first.
 * - A new entry clears the redo stack; beyond `limit` entries the oldest is dropped.
 * - No timers: entries are never merged by time.
 */
import type { CameraDocument } from './schema';

export type HistoryReason = 'apply' | 'update' | 'commit' | 'cancel' | 'undo' | 'redo' | 'replace';
export type HistoryListener = (doc: CameraDocument, reason: HistoryReason) => void;
export type DocumentChange = (d: CameraDocument) => CameraDocument;

export const DEFAULT_HISTORY_LIMIT = 200;

interface Entry {
  label: string;
  /** The document on the other side of this entry (before it for undo, after it for redo). */
  document: CameraDocument;
}

interface Transaction {
  label: string;
  start: CameraDocument;
}

export class History {
  private current: CameraDocument;
  private readonly past: Entry[] = [];
  private future: Entry[] = [];
  private transaction: Transaction | undefined;
  private readonly listeners = new Set<HistoryListener>();
  private readonly limit: number;

  /** @throws RangeError if `options.limit` is not a whole number ≥ 1. */
  constructor(initial: CameraDocument, options: { limit?: number } = {}) {
    const limit = options.limit ?? DEFAULT_HISTORY_LIMIT;
    if (!Number.isInteger(limit) || limit < 1) throw new RangeError(`History limit must be a whole number ≥ 1; got ${limit}.`);
    this.limit = limit;
    this.current = initial;
  }

  get document(): CameraDocument {
    return this.current;
  }

  get inTransaction(): boolean {
    return this.transaction !== undefined;
  }

  get canUndo(): boolean {
    return this.past.length > 0;
  }

  get canRedo(): boolean {
    return this.future.length > 0;
  }

  undoLabel(): string | undefined {
    return this.past[this.past.length - 1]?.label;
  }

  redoLabel(): string | undefined {
    return this.future[this.future.length - 1]?.label;
  }

  /** One undo entry named `label`; none if `change` returns the same document. */
  apply(label: string, change: DocumentChange): void {
    this.cancel();
    const before = this.current;
    const after = change(before);
    if (after === before) return;
    this.record(label, before);
    this.set(after, 'apply');
  }

  /** Starts a transaction (a drag) named `label`. */
  begin(label: string): void {
    this.cancel();
    this.transaction = { label, start: this.current };
  }

  /** A live change inside a transaction; makes no entry. @throws Error outside a transaction. */
  update(change: DocumentChange): void {
    if (!this.transaction) throw new Error('History.update called outside a transaction; call begin() first.');
    const after = change(this.current);
    if (after === this.current) return;
    this.set(after, 'update');
  }

  /** Ends the transaction with one entry if the document changed. No-op outside a transaction. */
  commit(): void {
    const t = this.transaction;
    if (!t) return;
    this.transaction = undefined;
    if (this.current !== t.start) this.record(t.label, t.start);
    this.notify('commit');
  }

  /** Ends the transaction and restores the document from before `begin`. No-op outside a transaction. */
  cancel(): void {
    const t = this.transaction;
    if (!t) return;
    this.transaction = undefined;
    this.set(t.start, 'cancel');
  }

  /** Steps back one entry (cancelling a transaction first). Returns whether anything was undone. */
  undo(): boolean {
    this.cancel();
    const entry = this.past.pop();
    if (!entry) return false;
    this.future.push({ label: entry.label, document: this.current });
    this.set(entry.document, 'undo');
    return true;
  }

  /** Steps forward one entry (cancelling a transaction first). Returns whether anything was redone. */
  redo(): boolean {
    this.cancel();
    const entry = this.future.pop();
    if (!entry) return false;
    this.past.push({ label: entry.label, document: this.current });
    this.set(entry.document, 'redo');
    return true;
  }

  /** Replaces the document (opened / imported): one undo entry, or a fresh history if `resetHistory`. */
  replace(label: string, doc: CameraDocument, resetHistory = false): void {
    this.cancel();
    if (resetHistory) {
      this.past.length = 0;
      this.future = [];
    } else {
      this.record(label, this.current);
    }
    this.set(doc, 'replace');
  }

  /** Calls `listener` after every change with the reason. Returns an unsubscribe function. */
  subscribe(listener: HistoryListener): () => void {
    this.listeners.add(listener);
    return () => {
      this.listeners.delete(listener);
    };
  }

  private record(label: string, before: CameraDocument): void {
    this.past.push({ label, document: before });
    if (this.past.length > this.limit) this.past.shift();
    this.future = [];
  }

  private set(doc: CameraDocument, reason: HistoryReason): void {
    this.current = doc;
    this.notify(reason);
  }

  private notify(reason: HistoryReason): void {
    for (const listener of [...this.listeners]) listener(this.current, reason);
  }
}
