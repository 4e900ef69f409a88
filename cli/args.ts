/**
 * What the command-line tools share: exit codes and argument checks. A UsageError is a bad
 * argument; the tools print it with their usage line and exit with EXIT_INVALID.
 */
export const EXIT_OK = 0;
export const EXIT_IO = 1;
export const EXIT_INVALID = 2;

export class UsageError extends Error {}

export function positiveNumber(flag: string, raw: string | undefined): number {
  const n = Number(raw);
  if (raw === undefined || raw.trim() === '' || !Number.isFinite(n) || n <= 0) throw new UsageError(`${flag} needs a positive number, got "${raw ?? ''}"`);
  return n;
}

/** A whole number ≥ `min`. */
export function wholeNumber(flag: string, raw: string | undefined, min: number): number {
  const n = Number(raw);
  if (raw === undefined || !Number.isInteger(n) || n < min) throw new UsageError(`${flag} needs a whole number of at least ${min}, got "${raw ?? ''}"`);
  return n;
}
