/**
 * Runs async tasks one at a time per key (here: per scene hash), so committing an upload and
 * collecting an unused scene never interleave for the same file. In-process only: one server
 * owns a data directory (sqliteIndex.ts takes an exclusive lock on it).
 */
export class KeyedLock {
  private readonly tails = new Map<string, Promise<unknown>>();

  run<T>(key: string, task: () => Promise<T>): Promise<T> {
    const previous = this.tails.get(key) ?? Promise.resolve();
    const result = previous.then(task, task);
    const tail = result.catch(() => undefined);
    this.tails.set(key, tail);
    void tail.then(() => {
      if (this.tails.get(key) === tail) this.tails.delete(key);
    });
    return result;
  }
}
