/**
 * HTTP plumbing shared by the API and the static files: security headers, JSON and problem
 * responses, bounded body reading, the client's address, and the same-origin check that
 * keeps other web sites from using a visitor's browser against this server (CORS is closed:
 * no response ever carries Access-Control-Allow-* headers).
 */
import type { IncomingMessage, ServerResponse } from 'node:http';
import { Problem } from './problem';

/** On every response. */
export const SECURITY_HEADERS: Readonly<Record<string, string>> = {
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'same-origin',
  'X-Frame-Options': 'SAMEORIGIN',
  'Cross-Origin-Resource-Policy': 'same-origin',
};

/** On API responses and user uploads: nothing in them may ever run as a page. */
export const SANDBOX_HEADERS: Readonly<Record<string, string>> = {
  'Content-Security-Policy': "default-src 'none'; sandbox",
};

export function sendJson(res: ServerResponse, status: number, body: unknown, headers: Record<string, string> = {}): void {
  const text = JSON.stringify(body);
  res.writeHead(status, {
    ...SECURITY_HEADERS,
    ...SANDBOX_HEADERS,
    'Content-Type': 'application/json; charset=utf-8',
    'Content-Length': String(Buffer.byteLength(text)),
    'Cache-Control': 'no-store',
    ...headers,
  });
  res.end(res.req.method === 'HEAD' ? undefined : text);
}

export function sendProblem(res: ServerResponse, problem: Problem, closeConnection: boolean): void {
  const headers: Record<string, string> = { ...problem.headers };
  // The request body may be unread (refused early): close rather than read it to the end.
  if (closeConnection) headers.Connection = 'close';
  sendJson(res, problem.status, { error: { code: problem.code, message: problem.message, ...problem.extra } }, headers);
}

/** A response with no body (HEAD answers, 204, 304). */
export function sendEmpty(res: ServerResponse, status: number, headers: Record<string, string> = {}): void {
  res.writeHead(status, { ...SECURITY_HEADERS, ...SANDBOX_HEADERS, 'Cache-Control': 'no-store', ...headers });
  res.end();
}

/** The declared body length, or undefined when the client streams without one. */
export function declaredLength(req: IncomingMessage): number | undefined {
  const header = req.headers['content-length'];
  if (header === undefined) return undefined;
  const n = Number(header);
  return Number.isSafeInteger(n) && n >= 0 ? n : undefined;
}

/** Reads the whole body as UTF-8 text, refusing more than `max` bytes (before reading when declared). */
export async function readText(req: IncomingMessage, max: number, tooLarge: (bytes: number | undefined) => Problem): Promise<string> {
  const declared = declaredLength(req);
  if (declared !== undefined && declared > max) throw tooLarge(declared);
  const chunks: Buffer[] = [];
  let size = 0;
  for await (const chunk of req as AsyncIterable<Buffer>) {
    size += chunk.length;
    if (size > max) throw tooLarge(undefined);
    chunks.push(chunk);
  }
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(Buffer.concat(chunks));
  } catch {
    throw new Problem(400, 'invalid-text', 'The request body is not valid UTF-8 text.');
  }
}

/** The client's address (the first X-Forwarded-For entry when the server sits behind a trusted proxy). */
export function clientAddress(req: IncomingMessage, trustProxy: boolean): string {
  if (trustProxy) {
    const forwarded = req.headers['x-forwarded-for'];
    const first = (Array.isArray(forwarded) ? forwarded[0] : forwarded)?.split(',')[0]?.trim();
    if (first) return first;
  }
  return req.socket.remoteAddress ?? 'unknown';
}

/**
 * Refuses a state-changing request sent by a page of another origin. Browsers send Origin on
 * every cross-origin POST/PUT/DELETE; same-origin pages and tools such as curl are allowed.
 */
export function requireSameOrigin(req: IncomingMessage): void {
  const origin = req.headers.origin;
  if (origin === undefined) return;
  let host: string;
  try {
    host = new URL(origin).host;
  } catch {
    host = '';
  }
  if (host === '' || host !== req.headers.host) {
    throw new Problem(403, 'cross-origin', `Requests from other web sites are not accepted (Origin ${origin.slice(0, 100)}); publish from the editor this server serves.`);
  }
}

/** The bearer token of an Authorization header, if any. */
export function bearerToken(req: IncomingMessage): string | undefined {
  const match = /^Bearer\s+(\S+)$/i.exec(req.headers.authorization ?? '');
  return match?.[1];
}
