/**
 * The two backend addresses of `npm run serve -- --database … --blobs …` (and of the
 * OPTFLOWCAM_DATABASE / OPTFLOWCAM_BLOBS environment variables), checked before anything
 * connects so a typo gets a sentence, not a driver's stack trace:
 *
 *   postgres://user:password@host:5432/database      shots in PostgreSQL (pgIndex.ts)
 *   s3://bucket[/prefix]?endpoint=http://host:port&region=us-east-1
 *                                                     scenes in an S3-compatible store (s3Blobs.ts)
 *
 * S3 credentials come from the standard AWS environment variables (AWS_ACCESS_KEY_ID,
 * AWS_SECRET_ACCESS_KEY, AWS_SESSION_TOKEN) or the SDK's other default sources, never from the URL.
 */

export interface S3Location {
  bucket: string;
  /** Key prefix inside the bucket ('' or ending in '/'). */
  prefix: string;
  /** The store's address for S3-compatible stores (path-style requests); undefined: AWS itself. */
  endpoint: string | undefined;
  region: string;
}

/** Default region: S3-compatible stores accept any; AWS needs the bucket's own. */
export const DEFAULT_REGION = 'us-east-1';

export type Parsed<T> = { ok: true; value: T } | { ok: false; message: string };

/** Checks a PostgreSQL connection URL; the value is the URL unchanged. */
export function parseDatabaseUrl(text: string): Parsed<string> {
  let url: URL;
  try {
    url = new URL(text);
  } catch {
    return { ok: false, message: `--database must be a postgres://user:password@host:port/database URL; got "${redact(text)}".` };
  }
  if (url.protocol !== 'postgres:' && url.protocol !== 'postgresql:') {
    return { ok: false, message: `--database must be a postgres:// URL (PostgreSQL; without --database shots are kept in SQLite under --data); got "${redact(text)}".` };
  }
  if (url.hostname === '' && !url.searchParams.has('host')) return { ok: false, message: `--database needs a host: postgres://user:password@host:port/database; got "${redact(text)}".` };
  return { ok: true, value: text };
}

/** Parses an s3:// URL. */
export function parseBlobsUrl(text: string): Parsed<S3Location> {
  let url: URL;
  try {
    url = new URL(text);
  } catch {
    url = new URL('invalid:');
  }
  if (url.protocol !== 's3:' || url.hostname === '') {
    return { ok: false, message: `--blobs must be an s3://bucket?endpoint=http://host:port&region=… URL (without --blobs scenes are kept under --data); got "${text.slice(0, 200)}".` };
  }
  const endpoint = url.searchParams.get('endpoint') ?? undefined;
  if (endpoint !== undefined && !/^https?:\/\/[^/]/.test(endpoint)) return { ok: false, message: `--blobs: endpoint must be an http:// or https:// address; got "${endpoint.slice(0, 200)}".` };
  for (const key of url.searchParams.keys()) {
    if (key !== 'endpoint' && key !== 'region') return { ok: false, message: `--blobs: unknown parameter "${key.slice(0, 40)}" (known: endpoint, region).` };
  }
  const path = decodeURIComponent(url.pathname).replace(/^\/+|\/+$/g, '');
  return { ok: true, value: { bucket: url.hostname, prefix: path === '' ? '' : `${path}/`, endpoint, region: url.searchParams.get('region') ?? DEFAULT_REGION } };
}

/** A database URL with its password replaced, for messages and logs. */
export function redact(text: string): string {
  return text.replace(/(\/\/[^:/@]*:)[^@]*@/, '$1***@').slice(0, 200);
}
