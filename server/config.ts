/**
 * The share server's settings, their defaults, and `npm run serve -- …` option parsing.
 * Sizes accept the suffixes K, M, G (binary: ×1024, so 256M = 256 MiB).
 */
import { resolve } from 'node:path';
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
  /** Take the client address from X-Forwarded-For (only behind a reverse proxy you run). */
  trustProxy: boolean;
}

export const MiB = 1024 * 1024;

export const DEFAULT_LIMITS: ServerLimits = {
  maxSceneBytes: 256 * MiB,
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
    trustProxy: false,
  };
}

export const USAGE = `Usage: npm run serve -- [options]

Builds the editor and serves it together with the share API (Publish) on one port.

Options:
  --data DIR            where shots and scenes are stored (default ./data)
  --port N              TCP port (default ${DEFAULT_PORT}; 0 picks a free one)
  --host ADDRESS        interface to listen on (default ${DEFAULT_HOST}; 0.0.0.0 for a team)
  --max-upload SIZE     largest scene file accepted (default 256M; K, M, G suffixes)
  --max-document SIZE   largest camera document accepted (default 1M)
  --publish-limit N     publishes per client and hour, after a burst of 60 (default 120)
  --trust-proxy         take client addresses from X-Forwarded-For (behind your own proxy)
  --help                this text`;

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

/** Reads the command line over the defaults for a checkout at `root`. Paths resolve against `cwd`. */
export function parseServeArgs(argv: readonly string[], root: string, cwd: string): ParsedArgs {
  const config = defaultConfig(root);
  config.dataDir = resolve(cwd, 'data');
  const limits = config.limits;
  for (let i = 0; i < argv.length; i++) {
    const flag = argv[i]!;
    if (flag === '--help' || flag === '-h') return { kind: 'help' };
    if (flag === '--trust-proxy') {
      config.trustProxy = true;
      continue;
    }
    const value = argv[i + 1];
    if (!['--data', '--port', '--host', '--max-upload', '--max-document', '--publish-limit'].includes(flag)) {
      return { kind: 'error', message: `Unknown option "${flag}".` };
    }
    if (value === undefined || value.startsWith('--')) return { kind: 'error', message: `${flag} needs a value.` };
    i++;
    if (flag === '--data') config.dataDir = resolve(cwd, value);
    else if (flag === '--host') config.host = value;
    else if (flag === '--port') {
      const port = Number(value);
      if (!Number.isInteger(port) || port < 0 || port > 65535) return { kind: 'error', message: `--port must be a whole number from 0 to 65535; got "${value}".` };
      config.port = port;
    } else if (flag === '--publish-limit') {
      const n = Number(value);
      if (!Number.isInteger(n) || n < 1) return { kind: 'error', message: `--publish-limit must be a whole number of at least 1; got "${value}".` };
      limits.publish = { ...limits.publish, perHour: n };
    } else {
      const bytes = parseSize(value);
      if (bytes === undefined) return { kind: 'error', message: `${flag} must be a size such as 50M or 2G; got "${value}".` };
      if (flag === '--max-upload') limits.maxSceneBytes = bytes;
      else limits.maxDocumentBytes = bytes;
    }
  }
  return { kind: 'run', config };
}
