/**
 * HTTP plumbing shared by the API and the static files: security headers, JSON and problem
 * responses, bounded body reading, the client's address, and the same-origin check that
 * keeps other web sites from using a visitor's browser against this server (CORS is closed:
 * no response ever carries Access-Control-Allow-* headers).
 */
import type { IncomingMessage, ServerResponse } from 'node:http';
import { isIP } from 'node:net';
import { Problem } from './problem';
import type { ProblemResponse } from '../web/headless/publish/shareServerApi';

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
  sendJson(res, problem.status, { error: { code: problem.code, message: problem.message, ...problem.extra } } satisfies ProblemResponse, headers);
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

/**
 * The client's address. Behind `hops` trusted reverse proxies that each append the address
 * they saw to X-Forwarded-For (nginx's `$proxy_add_x_forwarded_for`), the client is the entry
 * the outermost trusted proxy added: `hops` from the right, counting the socket's peer (the
 * nearest proxy) as the last. Entries left of it were written by the client and prove nothing.
 */
export function clientAddress(req: IncomingMessage, hops: number): string {
  const peer = req.socket.remoteAddress ?? 'unknown';
  if (hops <= 0) return peer;
  const header = req.headers['x-forwarded-for'];
  const entries = (Array.isArray(header) ? header.join(',') : (header ?? '')).split(',').map((e) => e.trim()).filter((e) => e !== '');
  const chain = [...entries, peer];
  return chain[Math.max(0, chain.length - 1 - hops)]!;
}

/** Who may send state-changing requests: the server's public origins, or (none given) its own address. */
export interface OriginPolicy {
  /** `--public-url` origins (scheme://host[:port]); empty: the Host header with the request's scheme, loopback or IP hosts only. */
  publicOrigins: readonly string[];
  /** Trusted proxy hops (`--trust-proxy`): X-Forwarded-Proto then says whether the client used https. */
  trustProxy: number;
}

/** The origin of `url` (scheme, host, port; default ports dropped), or null when it is not a URL. */
export function originOf(url: string): string | null {
  try {
    const { origin } = new URL(url);
    return origin === 'null' ? null : origin;
  } catch {
    return null;
  }
}

/** Host names that cannot be a rebound DNS name: loopback names and IP literals. */
function isAddressHost(hostname: string): boolean {
  return hostname === 'localhost' || isIP(hostname.replace(/^\[|\]$/g, '')) !== 0;
}

/** The scheme the client used: http, or what the nearest trusted proxy says in X-Forwarded-Proto. */
function requestScheme(req: IncomingMessage, trustProxy: number): string {
  if (trustProxy <= 0) return 'http';
  const header = req.headers['x-forwarded-proto'];
  const last = (Array.isArray(header) ? header.join(',') : (header ?? '')).split(',').pop()?.trim().toLowerCase();
  return last === 'https' ? 'https' : 'http';
}

/**
 * Refuses a state-changing request sent by a page of another origin. Browsers send Origin on
 * every cross-origin POST/PUT/DELETE; same-origin pages and tools such as curl are allowed.
 * Scheme, host and port are compared. Without `--public-url` the origin must be this server
 * as the request addressed it (Host) with the scheme it came in on, and the host must be an
 * IP address or localhost: a page whose DNS name was rebound to this server (Origin = Host =
 * `evil.example:port`) is refused.
 */
export function requireSameOrigin(req: IncomingMessage, policy: OriginPolicy): void {
  const origin = req.headers.origin;
  if (origin === undefined) return;
  let parsed: URL | null = null;
  try {
    parsed = new URL(origin);
  } catch {
    // refused below
  }
  const shown = origin.slice(0, 100);
  const refuse = (why: string) => new Problem(403, 'cross-origin', `Requests from other web sites are not accepted (Origin ${shown}); ${why}`);
  if (!parsed || parsed.origin === 'null') throw refuse('publish from the editor this server serves.');
  if (policy.publicOrigins.length > 0) {
    if (!policy.publicOrigins.includes(parsed.origin)) throw refuse(`this server is published as ${policy.publicOrigins.join(', ')} (its --public-url).`);
    return;
  }
  if (parsed.origin !== originOf(`${requestScheme(req, policy.trustProxy)}://${req.headers.host ?? ''}`)) throw refuse('publish from the editor this server serves.');
  if (!isAddressHost(parsed.hostname)) throw refuse(`a server reached by name needs its --public-url (e.g. --public-url ${parsed.protocol}//${parsed.host}).`);
}

/** The bearer token of an Authorization header, if any. */
export function bearerToken(req: IncomingMessage): string | undefined {
  const match = /^Bearer\s+(\S+)$/i.exec(req.headers.authorization ?? '');
  return match?.[1];
}
