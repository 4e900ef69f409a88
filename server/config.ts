/**
 * The share server's settings, their defaults, and `npm run serve -- …` option parsing.
 * Sizes accept the suffixes K, M, G (binary: ×1024, so 256M = 256 MiB).
 */
import { resolve } from 'node:path';
import { parseBlobsUrl, parseDatabaseUrl, type S3Location } from './backendUrls';
import { originOf } from './httpKit';
import type { RateRule } from './rateLimit';

export interface ServerLimits {
  /** Largest scene upload, bytes (--max-upload). */
  maxSceneBytes: number;
  /** Largest camera document, bytes of JSON (--max-document). */
  maxDocumentBytes: number;
  /** Publishes (POST /api/shots) and deletes per client (--publish-limit sets perHour). */
  publish: RateRule;
  /** Scene uploads per client. */
  upload: RateRule;
  /** API reads (shots, scenes, existence checks) per client. */
  read: RateRule;
}

export interface ServerConfig {
  dataDir: string;
  host: string;
  /** 0 picks a free port. */
  port: number;
  /** The built editor (vite build output), or null to serve the API only. */
  staticDir: string | null;
  limits: ServerLimits;
  /** An unused scene is kept this long after its last upload (ms). */
  sceneGraceMs: number;
  /** How often unused scenes and stale uploads are collected (ms). */
  collectEveryMs: number;
  /** Reverse proxies in front of the server whose X-Forwarded-For entries are trusted (0: none; --trust-proxy). */
  trustProxy: number;
  /** Origins the editor is published under (--public-url); state-changing requests must come from one. */
  publicOrigins: string[];
  /** PostgreSQL URL for the shot index (--database), or null for SQLite under dataDir. */
  database: string | null;
  /** The S3 bucket for scenes (--blobs), or null for files under dataDir. */
  blobs: S3Location | null;
  /** On SIGTERM/SIGINT, requests in flight (uploads) get this long to finish before connections are cut (ms). */
  shutdownGraceMs: number;
}

export const MiB = 1024 * 1024;

export const DEFAULT_LIMITS: ServerLimits = {
  // A 500 MB capture (.ply) fits; the editor opens splat files up to 1 GiB (web/headless/splat/limits.ts).
  maxSceneBytes: 1024 * MiB,
  // The same cap as a share link's unpacked document (web/headless/export/share.ts MAX_INFLATED_BYTES).
  maxDocumentBytes: 1 * MiB,
  publish: { burst: 60, perHour: 120 },
  upload: { burst: 60, perHour: 120 },
  read: { burst: 600, perHour: 36_000 },
};

export const DEFAULT_PORT = 8080;
export const DEFAULT_HOST = '127.0.0.1';

export function defaultConfig(root: string): ServerConfig {
  return {
    dataDir: resolve(root, 'data'),
    host: DEFAULT_HOST,
    port: DEFAULT_PORT,
    staticDir: resolve(root, 'dist'),
    limits: { ...DEFAULT_LIMITS },
    sceneGraceMs: 60 * 60 * 1000,
    collectEveryMs: 10 * 60 * 1000,
    trustProxy: 0,
    publicOrigins: [],
    database: null,
    blobs: null,
    shutdownGraceMs: 30_000,
  };
}

export const USAGE = `Usage: npm run serve -- [options]

Builds the editor and serves it together with the share API (Publish) on one port.

Options:
  --data DIR            where shots and scenes are stored (default ./data)
  --port N              TCP port (default ${DEFAULT_PORT}; 0 picks a free one)
  --host ADDRESS        interface to listen on (default ${DEFAULT_HOST}; 0.0.0.0 for a team)
  --max-upload SIZE     largest scene file accepted (default 1G; K, M, G suffixes)
  --max-document SIZE   largest camera document accepted (default 1M)
  --publish-limit N     publishes per client and hour, after a burst of 60 (default 120)
  --trust-proxy [N]     behind N reverse proxies of yours (default 1): the client address is the
                        X-Forwarded-For entry the outermost one added
  --public-url URL      the address users open (e.g. https://shots.example.com); repeatable.
                        Publishes must come from a page of it. Needed when reached by a host name
  --database URL        keep shots in PostgreSQL: postgres://user:password@host:5432/db
                        (default: SQLite under --data)
  --blobs URL           keep scenes in an S3-compatible store:
                        s3://bucket?endpoint=http://host:port&region=us-east-1
                        (credentials: AWS_ACCESS_KEY_ID, AWS_SECRET_ACCESS_KEY; default: files under --data)
  --shutdown-grace S    seconds uploads in flight get to finish on SIGTERM (default 30)
  --help                this text

Environment: OPTFLOWCAM_DATABASE, OPTFLOWCAM_BLOBS and OPTFLOWCAM_PUBLIC_URL (comma-separated)
stand for --database, --blobs and --public-url when those are not given.`;

export type ParsedArgs = { kind: 'run'; config: ServerConfig } | { kind: 'help' } | { kind: 'error'; message: string };

const SIZE_UNITS: Record<string, number> = { '': 1, b: 1, k: 1024, kb: 1024, kib: 1024, m: MiB, mb: MiB, mib: MiB, g: 1024 * MiB, gb: 1024 * MiB, gib: 1024 * MiB };

/** "256M" → 268435456; undefined when not a size. */
export function parseSize(text: string): number | undefined {
  const match = /^(\d+(?:\.\d+)?)\s*([a-z]*)$/i.exec(text.trim());
  const unit = match ? SIZE_UNITS[match[2]!.toLowerCase()] : undefined;
  if (!match || unit === undefined) return undefined;
  const bytes = Math.floor(Number(match[1]) * unit);
  return bytes > 0 && Number.isSafeInteger(bytes) ? bytes : undefined;
}

/** Options that take a value. */
const VALUE_FLAGS = ['--data', '--port', '--host', '--max-upload', '--max-document', '--publish-limit', '--public-url', '--database', '--blobs', '--shutdown-grace'];

/** Reads the command line (then `env`) over the defaults for a checkout at `root`. Paths resolve against `cwd`. */
export function parseServeArgs(argv: readonly string[], root: string, cwd: string, env: Readonly<Record<string, string | undefined>> = {}): ParsedArgs {
  const config = defaultConfig(root);
  config.dataDir = resolve(cwd, 'data');
  const limits = config.limits;
  let database = env.OPTFLOWCAM_DATABASE || undefined;
  let blobs = env.OPTFLOWCAM_BLOBS || undefined;
  const publicUrls: string[] = [];
  for (let i = 0; i < argv.length; i++) {
    const flag = argv[i]!;
    if (flag === '--help' || flag === '-h') return { kind: 'help' };
    if (flag === '--trust-proxy') {
      const hops = argv[i + 1];
      config.trustProxy = 1;
      if (hops !== undefined && /^\d+$/.test(hops)) {
        config.trustProxy = Number(hops);
        if (config.trustProxy < 1 || config.trustProxy > 10) return { kind: 'error', message: `--trust-proxy takes a number of proxies from 1 to 10; got "${hops}".` };
        i++;
      }
      continue;
    }
    const value = argv[i + 1];
    if (!VALUE_FLAGS.includes(flag)) return { kind: 'error', message: `Unknown option "${flag}".` };
    if (value === undefined || value.startsWith('--')) return { kind: 'error', message: `${flag} needs a value.` };
    i++;
    if (flag === '--data') config.dataDir = resolve(cwd, value);
    else if (flag === '--host') config.host = value;
    else if (flag === '--database') database = value;
    else if (flag === '--blobs') blobs = value;
    else if (flag === '--public-url') publicUrls.push(value);
    else if (flag === '--port') {
      const port = Number(value);
      if (!Number.isInteger(port) || port < 0 || port > 65535) return { kind: 'error', message: `--port must be a whole number from 0 to 65535; got "${value}".` };
      config.port = port;
    } else if (flag === '--publish-limit') {
      const n = Number(value);
      if (!Number.isInteger(n) || n < 1) return { kind: 'error', message: `--publish-limit must be a whole number of at least 1; got "${value}".` };
      limits.publish = { ...limits.publish, perHour: n };
    } else if (flag === '--shutdown-grace') {
      const seconds = Number(value);
      if (!Number.isFinite(seconds) || seconds < 0 || seconds > 3600) return { kind: 'error', message: `--shutdown-grace must be a number of seconds from 0 to 3600; got "${value}".` };
      config.shutdownGraceMs = seconds * 1000;
    } else {
      const bytes = parseSize(value);
      if (bytes === undefined) return { kind: 'error', message: `${flag} must be a size such as 50M or 2G; got "${value}".` };
      if (flag === '--max-upload') limits.maxSceneBytes = bytes;
      else limits.maxDocumentBytes = bytes;
    }
  }
  if (publicUrls.length === 0 && env.OPTFLOWCAM_PUBLIC_URL) publicUrls.push(...env.OPTFLOWCAM_PUBLIC_URL.split(',').map((u) => u.trim()).filter((u) => u !== ''));
  for (const url of publicUrls) {
    const origin = /^https?:\/\//i.test(url) ? originOf(url) : null;
    if (!origin) return { kind: 'error', message: `--public-url must be an http:// or https:// address such as https://shots.example.com; got "${url.slice(0, 200)}".` };
    config.publicOrigins.push(origin);
  }
  if (database !== undefined) {
    const parsed = parseDatabaseUrl(database);
    if (!parsed.ok) return { kind: 'error', message: parsed.message };
    config.database = parsed.value;
  }
  if (blobs !== undefined) {
    const parsed = parseBlobsUrl(blobs);
    if (!parsed.ok) return { kind: 'error', message: parsed.message };
    config.blobs = parsed.value;
  }
  return { kind: 'run', config };
}
