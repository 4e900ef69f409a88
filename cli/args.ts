/**
 * What the command-line tools share: exit codes and argument checks. A UsageError is a bad
 * argument; the tools print it with their usage line and exit with EXIT_INVALID.
 */
import { errorMessage } from '../web/headless/model/errors';

export const EXIT_OK = 0;
export const EXIT_IO = 1;
export const EXIT_INVALID = 2;

export class UsageError extends Error {}

/**
 * Calls `visit` for each argument of `argv` in order; `value()` takes the argument after it
 * (the flag's value), a UsageError when there is none.
 */
export function eachArg(argv: readonly string[], visit: (arg: string, value: () => string) => void): void {
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i]!;
    visit(arg, () => {
      const v = argv[++i];
      if (v === undefined) throw new UsageError(`${arg} needs a value`);
      return v;
    });
  }
}

/** A plain decimal number: digits, an optional fraction and exponent (no hex, no Infinity, no spaces). */
const DECIMAL = /^\+?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$/;

/** A positive plain decimal (`0x10`, `1e`, `Infinity` are refused), within `[min, max]` when they are given. */
export function positiveNumber(flag: string, raw: string | undefined, min?: number, max?: number): number {
  const text = raw ?? '';
  const n = DECIMAL.test(text) ? Number(text) : Number.NaN;
  const ranged = min !== undefined && max !== undefined;
  if (!(n > 0 && Number.isFinite(n) && (!ranged || (n >= min && n <= max)))) {
    throw new UsageError(`${flag} needs a positive number${ranged ? ` from ${min} to ${max}` : ''} (a plain decimal), got "${text.slice(0, 40)}"`);
  }
  return n;
}

/** A whole number ≥ `min`. */
export function wholeNumber(flag: string, raw: string | undefined, min: number): number {
  const n = Number(raw);
  if (raw === undefined || !Number.isInteger(n) || n < min) throw new UsageError(`${flag} needs a whole number of at least ${min}, got "${raw ?? ''}"`);
  return n;
}

/** Runs `parse` (argument parsing); a UsageError is printed with `usage` and gives null. */
export function parsedOrExplained<T>(parse: () => T, usage: string, err: (line: string) => void): T | null {
  try {
    return parse();
  } catch (e) {
    if (!(e instanceof UsageError)) throw e;
    err(`error: ${e.message}`);
    err(usage);
    return null;
  }
}

/** Loads the wasm core; a failure is printed with how to build it and gives null. */
export function coreOrExplained<T>(load: () => T, err: (line: string) => void): T | null {
  try {
    return load();
  } catch (e) {
    err(`error: cannot load the wasm core (build it with "node scripts/build-core.mjs"): ${errorMessage(e)}`);
    return null;
  }
}
