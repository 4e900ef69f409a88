/** The part of the Web Storage API (`localStorage`) the model uses; tests pass a fake. */
export interface StorageLike {
  /** Number of keys (to list the autosave backups). */
  readonly length: number;
  /** The `index`-th key, or null. */
  key(index: number): string | null;
  getItem(key: string): string | null;
  setItem(key: string, value: string): void;
  removeItem(key: string): void;
}

/** True for the errors browsers throw when storage is full (Chrome/Safari: QuotaExceededError, Firefox: NS_ERROR_DOM_QUOTA_REACHED). */
export function isQuotaError(error: unknown): boolean {
  if (typeof error !== 'object' || error === null) return false;
  const { name, code } = error as { name?: unknown; code?: unknown };
  return name === 'QuotaExceededError' || name === 'NS_ERROR_DOM_QUOTA_REACHED' || code === 22 || code === 1014;
}

/** A plain description of a storage error for the user. */
export function describeStorageError(error: unknown): string {
  if (isQuotaError(error)) return 'the browser storage for this page is full';
  if (error instanceof Error && error.message) return error.message;
  return String(error);
}
