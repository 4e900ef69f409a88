/**
 * The scene files this browser keeps for the autosaved document, so a reload shows its scene
 * again — the opened file and every file added with Add to scene…. IndexedDB (the only browser
 * store that holds large binary files), one record per file keyed by its SHA-256, as the
 * document names it. At startup the editor keeps only the files its restored document names
 * (`keepOnly`). Failures never throw: a store the browser refuses (private mode, full disk)
 * only means the files have to be opened again after a reload, and the caller says so.
 */

const DATABASE = 'optflowcam-scene-files';
const STORE = 'files';

interface StoredFile {
  sha256: string;
  name: string;
  type: string;
  blob: Blob;
}

export class SceneFileStore {
  private database: Promise<IDBDatabase> | null = null;

  private open(): Promise<IDBDatabase> {
    this.database ??= new Promise<IDBDatabase>((resolve, reject) => {
      if (typeof indexedDB === 'undefined') return reject(new Error('this browser has no IndexedDB'));
      const request = indexedDB.open(DATABASE, 1);
      request.onupgradeneeded = () => request.result.createObjectStore(STORE, { keyPath: 'sha256' });
      request.onsuccess = () => resolve(request.result);
      request.onerror = () => reject(request.error ?? new Error('IndexedDB refused to open'));
      request.onblocked = () => reject(new Error('IndexedDB is blocked by another tab'));
    });
    return this.database;
  }

  private async run<T>(mode: IDBTransactionMode, work: (store: IDBObjectStore) => IDBRequest<T> | null): Promise<T | undefined> {
    const db = await this.open();
    return new Promise<T | undefined>((resolve, reject) => {
      const transaction = db.transaction(STORE, mode);
      const request = work(transaction.objectStore(STORE));
      let result: T | undefined;
      if (request) request.onsuccess = () => (result = request.result);
      transaction.oncomplete = () => resolve(result);
      transaction.onerror = () => reject(transaction.error ?? new Error('the IndexedDB transaction failed'));
      transaction.onabort = () => reject(transaction.error ?? new Error('the IndexedDB transaction was aborted'));
    });
  }

  /** Keeps `file` under `sha256`; resolves to null, or the reason it could not be kept. */
  async put(sha256: string, file: File): Promise<string | null> {
    try {
      const record: StoredFile = { sha256, name: file.name, type: file.type, blob: file };
      await this.run('readwrite', (store) => store.put(record));
      return null;
    } catch (error) {
      return error instanceof Error ? (error.name === 'QuotaExceededError' ? 'the browser storage for this page is full' : error.message) : String(error);
    }
  }

  /** The file kept under `sha256`, or null (never kept, or the store cannot be read). */
  async get(sha256: string): Promise<File | null> {
    try {
      const record = (await this.run<StoredFile | undefined>('readonly', (store) => store.get(sha256) as IDBRequest<StoredFile | undefined>)) ?? null;
      return record ? new File([record.blob], record.name, { type: record.type }) : null;
    } catch {
      return null;
    }
  }

  /** Deletes every kept file whose hash is not in `sha256s`. */
  async keepOnly(sha256s: ReadonlySet<string>): Promise<void> {
    try {
      const keys = ((await this.run('readonly', (store) => store.getAllKeys())) ?? []) as string[];
      const unused = keys.filter((k) => !sha256s.has(k));
      if (unused.length > 0) await this.run('readwrite', (store) => (unused.forEach((k) => store.delete(k)), null));
    } catch {
      // Nothing to do: the store is unreadable, so it holds nothing the editor could use.
    }
  }
}
