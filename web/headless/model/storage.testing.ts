/** An in-memory Storage for tests, with switches to simulate a full or broken browser storage. */
import type { StorageLike } from './storage';

export class FakeStorage implements StorageLike {
  readonly items = new Map<string, string>();
  /** Keys for which setItem throws a QuotaExceededError (`'*'` = every key). */
  readonly fullFor = new Set<string>();
  /** When set, every call throws this (storage disabled). */
  brokenWith: Error | undefined;
  /** Characters (keys plus values) the storage holds at most; a write beyond it throws a QuotaExceededError. */
  capacity = Infinity;

  /** Characters stored now (keys plus values). */
  get used(): number {
    let total = 0;
    for (const [k, v] of this.items) total += k.length + v.length;
    return total;
  }

  get length(): number {
    if (this.brokenWith) throw this.brokenWith;
    return this.items.size;
  }

  key(index: number): string | null {
    if (this.brokenWith) throw this.brokenWith;
    return [...this.items.keys()][index] ?? null;
  }

  getItem(key: string): string | null {
    if (this.brokenWith) throw this.brokenWith;
    return this.items.get(key) ?? null;
  }

  setItem(key: string, value: string): void {
    if (this.brokenWith) throw this.brokenWith;
    const after = this.used - (this.items.has(key) ? key.length + this.items.get(key)!.length : 0) + key.length + String(value).length;
    if (this.fullFor.has('*') || this.fullFor.has(key) || after > this.capacity) {
      const error = new Error('The quota has been exceeded.');
      error.name = 'QuotaExceededError';
      throw error;
    }
    this.items.set(key, String(value));
  }

  removeItem(key: string): void {
    if (this.brokenWith) throw this.brokenWith;
    this.items.delete(key);
  }
}
