/**
 * The share server's log: one JSON object per line (for journald, Docker, a log shipper).
 * A request line has the method, the path without its query string, the status, the time in
 * milliseconds and, when the client went away before the response was complete, `aborted`
 * (status 499, the convention of nginx). Nothing from headers or bodies is ever written: no
 * delete token (sent as Authorization), no document, no client address.
 */
import type { IncomingMessage, ServerResponse } from 'node:http';

export interface LogRecord {
  level: 'info' | 'warn' | 'error';
  msg: string;
  [field: string]: unknown;
}

export type Log = (record: LogRecord) => void;

/** Status logged for a request whose client closed the connection before the response was sent. */
export const CLIENT_CLOSED = 499;

/** The line for a finished (or abandoned) request. */
export function requestRecord(req: IncomingMessage, res: ServerResponse, path: string, ms: number): LogRecord {
  const aborted = !res.writableFinished;
  return {
    level: 'info',
    msg: 'request',
    method: req.method ?? 'GET',
    path: path.slice(0, 200),
    status: aborted && !res.headersSent ? CLIENT_CLOSED : res.statusCode,
    ms: Math.round(ms * 10) / 10,
    ...(aborted ? { aborted: true } : {}),
  };
}

/** True when a request failed because its client disconnected (not the server's fault). */
export function isClientGone(req: IncomingMessage, res: ServerResponse, error: unknown): boolean {
  const code = (error as { code?: string }).code;
  if (code === 'ECONNRESET' || code === 'ERR_STREAM_PREMATURE_CLOSE' || (error as Error).message === 'aborted') return !req.complete || res.destroyed;
  return res.destroyed && !res.writableFinished;
}

/** An error for the log: its stack (or only its message). */
export function errorText(error: unknown, stack = true): string {
  if (error instanceof Error) return (stack ? error.stack : undefined) ?? `${error.name}: ${error.message || (error as { code?: string }).code || ''}`;
  return String(error);
}

/** Writes records as JSON lines to `stream` (stdout for `npm run serve`). */
export function jsonLines(stream: NodeJS.WritableStream): Log {
  return (record) => stream.write(`${JSON.stringify({ time: new Date().toISOString(), ...record })}\n`);
}
