/**
 * A request the share server refuses: an HTTP status, a stable machine-readable code and a
 * sentence for the user. Sent as `{ "error": { "code", "message", … } }` (http.ts); the editor
 * shows the message as it is.
 */
export class Problem extends Error {
  constructor(
    readonly status: number,
    readonly code: string,
    message: string,
    readonly extra: Record<string, unknown> = {},
    readonly headers: Record<string, string> = {},
  ) {
    super(message);
    this.name = 'Problem';
  }
}

/** Bytes as a short human-readable size: 512 B, 4.5 KiB, 1 MiB, 256 MiB. */
export function formatBytes(bytes: number): string {
  if (bytes < 1024) return `${bytes} B`;
  const units = ['KiB', 'MiB', 'GiB', 'TiB'];
  let value = bytes / 1024;
  let unit = 0;
  while (value >= 1024 && unit < units.length - 1) {
    value /= 1024;
    unit++;
  }
  return `${Number(value.toFixed(value < 10 ? 1 : 0))} ${units[unit]}`;
}

/**
 * A size over a limit (undefined: found over it while reading) and the limit, as two texts that never read the same: when rounding
 * would show both as e.g. "1 MiB", both are given in exact bytes ("1,049,400 bytes" and
 * "1 MiB (1,048,576 bytes)").
 */
export function formatOverLimit(bytes: number | undefined, max: number): { size: string; max: string } {
  const limit = formatBytes(max);
  // Streamed without a declared length: only known to be over the limit.
  if (bytes === undefined) return { size: `more than ${limit}`, max: limit };
  const size = formatBytes(bytes);
  if (size !== limit) return { size, max: limit };
  return { size: `${exactBytes(bytes)} bytes`, max: `${limit} (${exactBytes(max)} bytes)` };
}

function exactBytes(bytes: number): string {
  return bytes.toLocaleString('en-US');
}

/** Seconds a client is asked to wait when a backend is unreachable. */
export const UNAVAILABLE_RETRY_SECONDS = 5;

/**
 * 503 for a backend that cannot be reached right now (a database restarting, a stopped
 * object store). Its `cause` is kept for the server's log; the client gets a sentence and
 * Retry-After.
 */
export function unavailable(what: 'database' | 'store', cause: unknown): Problem {
  const name = what === 'database' ? 'its database' : 'its scene store';
  const problem = new Problem(
    503,
    `${what}-unavailable`,
    `The share server cannot reach ${name} right now; try again in a few seconds.`,
    { retryAfterSeconds: UNAVAILABLE_RETRY_SECONDS },
    { 'Retry-After': String(UNAVAILABLE_RETRY_SECONDS) },
  );
  problem.cause = cause;
  return problem;
}
