/**
 * Serves the built editor (vite's dist/): files by path with their content type, index.html
 * (marked as served with the share API) for `/` and for shot links `/s/<id>` (the editor then
 * loads the shot). A request path can
 * only name a file inside the folder: segments are decoded one by one and any `..`, `.`-file,
 * backslash, NUL or encoded slash is refused before the file system is touched.
 */
import { createReadStream } from 'node:fs';
import { readFile, stat } from 'node:fs/promises';
import type { IncomingMessage, ServerResponse } from 'node:http';
import { extname, join } from 'node:path';
import { DECODER_URL_PATH, KTX2_WORKER_POLICY, KTX2_WORKER_URL } from '../web/headless/gltf/decoderFiles';
import { SHARE_API_MARKER } from '../web/headless/publish/shareServerApi';
import { SECURITY_HEADERS } from './httpKit';
import { SHOT_ID_PATTERN } from './ids';
import { Problem } from './problem';

const CONTENT_TYPES: Readonly<Record<string, string>> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.map': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.webp': 'image/webp',
  '.ico': 'image/x-icon',
  '.txt': 'text/plain; charset=utf-8',
  '.glb': 'model/gltf-binary',
  '.woff2': 'font/woff2',
};

/** Files that run under a policy of their own: the KTX2 transcoder's worker (web/headless/gltf/decoderFiles.ts says why). */
const OWN_POLICY: Readonly<Record<string, string>> = { [`/${DECODER_URL_PATH}${KTX2_WORKER_URL}`]: KTX2_WORKER_POLICY };

/** vite puts content-hashed bundles here: cacheable forever. */
const IMMUTABLE_PREFIX = '/assets/';

export { SHARE_API_MARKER };

export type ShotExists = (id: string) => Promise<boolean>;

export class StaticFiles {
  constructor(
    private readonly root: string | null,
    private readonly shotExists: ShotExists,
  ) {}

  async handle(req: IncomingMessage, res: ServerResponse, path: string): Promise<void> {
    if (req.method !== 'GET' && req.method !== 'HEAD') {
      throw new Problem(405, 'method-not-allowed', `${req.method} is not allowed here; use GET.`, {}, { Allow: 'GET, HEAD' });
    }
    const shot = /^\/s\/([^/]+)\/?$/.exec(path);
    if (path === '/' || path === '/index.html') return this.sendIndex(req, res, 200);
    if (shot) {
      const id = shot[1]!;
      return this.sendIndex(req, res, SHOT_ID_PATTERN.test(id) && (await this.shotExists(id)) ? 200 : 404);
    }
    const relative = safeRelativePath(path);
    if (!relative) throw new Problem(404, 'not-found', 'Not found.');
    const policy = OWN_POLICY[path];
    await this.sendFile(req, res, relative, 200, path.startsWith(IMMUTABLE_PREFIX) ? 'public, max-age=31536000, immutable' : 'no-cache', policy ? { 'Content-Security-Policy': policy } : {});
  }

  /** index.html with the share-API marker, so the editor knows without a request that Publish works here. */
  private async sendIndex(req: IncomingMessage, res: ServerResponse, status: number): Promise<void> {
    if (!this.root) throw notBuilt();
    const html = await readFile(join(this.root, 'index.html'), 'utf8').catch(() => null);
    if (html === null) throw notBuilt();
    const body = Buffer.from(html.includes('</head>') ? html.replace('</head>', `${SHARE_API_MARKER}</head>`) : SHARE_API_MARKER + html);
    res.writeHead(status, { ...SECURITY_HEADERS, 'Content-Type': CONTENT_TYPES['.html']!, 'Content-Length': String(body.length), 'Cache-Control': 'no-cache' });
    res.end(req.method === 'HEAD' ? undefined : body);
  }

  private async sendFile(req: IncomingMessage, res: ServerResponse, segments: string[], status: number, cache: string, headers: Record<string, string>): Promise<void> {
    if (!this.root) throw notBuilt();
    const file = join(this.root, ...segments);
    const info = await stat(file).catch(() => null);
    if (!info?.isFile()) throw new Problem(404, 'not-found', 'Not found.');
    res.writeHead(status, {
      ...SECURITY_HEADERS,
      'Content-Type': CONTENT_TYPES[extname(file).toLowerCase()] ?? 'application/octet-stream',
      'Content-Length': String(info.size),
      'Cache-Control': cache,
      ...headers,
    });
    if (req.method === 'HEAD') return void res.end();
    await new Promise<void>((resolve, reject) => {
      const stream = createReadStream(file);
      stream.on('error', reject);
      res.on('close', resolve);
      stream.pipe(res);
    });
  }
}

/** The decoded segments of a URL path when every one is a plain file or folder name; null otherwise. */
export function safeRelativePath(path: string): string[] | null {
  const segments: string[] = [];
  for (const raw of path.split('/').slice(1)) {
    let segment: string;
    try {
      segment = decodeURIComponent(raw);
    } catch {
      return null;
    }
    if (segment === '' || segment.startsWith('.') || /[/\\\0:]/.test(segment)) return null;
    segments.push(segment);
  }
  return segments.length > 0 ? segments : null;
}

function notBuilt(): Problem {
  return new Problem(503, 'editor-not-built', 'The editor is not built. Start the server with npm run serve, which builds it first.');
}
