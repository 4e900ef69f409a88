/**
 * The share server's API (routes, names and answers declared in
 * web/headless/publish/shareServerApi.ts, which the editor's client imports too): the
 * routes under /api/, with rate limits and same-origin checks.
 */
import type { IncomingMessage, ServerResponse } from 'node:http';
import type { ServerLimits } from './config';
import { SHA256_HEX_PATTERN, SHOT_ID_PATTERN } from './ids';
import { bearerToken, declaredLength, readText, requireSameOrigin, sendEmpty, sendJson, SANDBOX_HEADERS, SECURITY_HEADERS, type OriginPolicy } from './httpKit';
import { Problem, UNAVAILABLE_RETRY_SECONDS, formatOverLimit } from './problem';
import { RateLimiter } from './rateLimit';
import { unknownShot, type ShotService } from './shotService';
import {
  API_HEALTH_PATH,
  API_INFO_PATH,
  API_SHOTS_PATH,
  apiScenePath,
  apiShotPath,
  playerPath,
  SHARE_API_VERSION,
  SHARE_SERVICE_NAME,
  shotPath,
  type HealthResponse,
  type PublishResult,
  type SceneUploadResponse,
  type ShareServiceInfo,
  type ShotResponse,
} from '../web/headless/publish/shareServerApi';

export type RequestKind = 'read' | 'upload' | 'publish';

export class ShareApi {
  private readonly limiters: Record<RequestKind, RateLimiter>;
  /** Set when the server is shutting down: the health check then fails so load balancers move on. */
  stopping = false;

  constructor(
    private readonly service: ShotService,
    private readonly limits: ServerLimits,
    private readonly origins: OriginPolicy,
  ) {
    this.limiters = { read: new RateLimiter(limits.read), upload: new RateLimiter(limits.upload), publish: new RateLimiter(limits.publish) };
  }

  /** Handles a request under /api/. `client` identifies the sender for rate limits. */
  async handle(req: IncomingMessage, res: ServerResponse, path: string, client: string): Promise<void> {
    const method = req.method ?? 'GET';
    if (path === API_INFO_PATH) {
      this.allow(method, ['GET', 'HEAD']);
      this.limit('read', client);
      return sendJson(res, 200, { service: SHARE_SERVICE_NAME, apiVersion: SHARE_API_VERSION, limits: { maxSceneBytes: this.limits.maxSceneBytes, maxDocumentBytes: this.limits.maxDocumentBytes } } satisfies ShareServiceInfo);
    }
    if (path === API_HEALTH_PATH) {
      this.allow(method, ['GET', 'HEAD']);
      const health = await this.service.health();
      const ok = health.database === 'ok' && health.store === 'ok' && !this.stopping;
      const body: HealthResponse = { status: this.stopping ? 'stopping' : ok ? 'ok' : 'unavailable', ...health };
      return sendJson(res, ok ? 200 : 503, body, ok ? {} : { 'Retry-After': String(UNAVAILABLE_RETRY_SECONDS) });
    }
    if (path === API_SHOTS_PATH) {
      this.allow(method, ['POST']);
      return this.publish(req, res, client);
    }
    const scene = /^\/api\/scenes\/([^/]*)$/.exec(path);
    if (scene) {
      const sha256 = decodeSegment(scene[1]!);
      if (!SHA256_HEX_PATTERN.test(sha256)) throw new Problem(404, 'invalid-hash', 'Scenes are addressed by their SHA-256 as 64 lowercase hex digits.');
      this.allow(method, ['GET', 'HEAD', 'PUT']);
      if (method === 'PUT') return this.putScene(req, res, sha256, client);
      this.limit('read', client);
      return this.getScene(req, res, sha256);
    }
    const shot = /^\/api\/shots\/([^/]*)$/.exec(path);
    if (shot) {
      const id = decodeSegment(shot[1]!);
      if (!SHOT_ID_PATTERN.test(id)) throw unknownShot(id);
      this.allow(method, ['GET', 'HEAD', 'DELETE']);
      if (method === 'DELETE') return this.deleteShot(req, res, id, client);
      this.limit('read', client);
      return this.getShot(res, id);
    }
    throw new Problem(404, 'not-found', `There is no API route ${path.slice(0, 100)}.`);
  }

  private allow(method: string, methods: string[]): void {
    if (!methods.includes(method)) throw new Problem(405, 'method-not-allowed', `${method} is not allowed here; use ${methods.join(' or ')}.`, {}, { Allow: methods.join(', ') });
  }

  private limit(kind: RequestKind, client: string): void {
    const verdict = this.limiters[kind].take(client);
    if (verdict.ok) return;
    const what = kind === 'publish' ? 'publishes and deletes' : kind === 'upload' ? 'scene uploads' : 'requests';
    throw new Problem(429, 'rate-limited', `Too many ${what} from your address; try again in ${verdict.retryAfterSeconds} s.`, { retryAfterSeconds: verdict.retryAfterSeconds }, { 'Retry-After': String(verdict.retryAfterSeconds) });
  }

  private async putScene(req: IncomingMessage, res: ServerResponse, sha256: string, client: string): Promise<void> {
    requireSameOrigin(req, this.origins);
    this.limit('upload', client);
    const stored = await this.service.putScene(sha256, req as AsyncIterable<Uint8Array>, declaredLength(req));
    sendJson(res, stored.created ? 201 : 200, { sha256, bytes: stored.bytes, format: stored.format, created: stored.created, url: apiScenePath(sha256) } satisfies SceneUploadResponse);
  }

  private async getScene(req: IncomingMessage, res: ServerResponse, sha256: string): Promise<void> {
    const opened = await this.service.openScene(sha256);
    if (!opened) throw new Problem(404, 'unknown-scene', `This server holds no scene with SHA-256 ${sha256}.`);
    const etag = `"${sha256}"`;
    const headers = {
      ...SECURITY_HEADERS,
      ...SANDBOX_HEADERS,
      // Never rendered or sniffed: a download of opaque bytes, whatever they contain.
      'Content-Type': 'application/octet-stream',
      'Content-Disposition': `attachment; filename="scene-${sha256.slice(0, 12)}.${opened.format}"`,
      'Cache-Control': 'public, max-age=31536000, immutable',
      ETag: etag,
    };
    if (req.headers['if-none-match'] === etag || req.method === 'HEAD') {
      (opened.stream as NodeJS.ReadableStream & { destroy(): void }).destroy();
      res.writeHead(req.method === 'HEAD' ? 200 : 304, req.method === 'HEAD' ? { ...headers, 'Content-Length': String(opened.size) } : headers);
      res.end();
      return;
    }
    res.writeHead(200, { ...headers, 'Content-Length': String(opened.size) });
    await new Promise<void>((resolve, reject) => {
      opened.stream.on('error', reject);
      res.on('close', resolve);
      opened.stream.pipe(res);
    });
  }

  private async publish(req: IncomingMessage, res: ServerResponse, client: string): Promise<void> {
    requireSameOrigin(req, this.origins);
    const type = req.headers['content-type'] ?? '';
    if (!/^application\/json\s*(;|$)/i.test(type)) throw new Problem(415, 'not-json', `A camera document must be sent as application/json (got ${type.slice(0, 60) || 'no Content-Type'}).`);
    this.limit('publish', client);
    const max = this.limits.maxDocumentBytes;
    const text = await readText(req, max, (bytes) => {
      const shown = formatOverLimit(bytes, max);
      return new Problem(413, 'document-too-large', `The camera document is ${shown.size}; this server accepts documents up to ${shown.max} (its --max-document).`, { maxBytes: max });
    });
    const published = await this.service.publish(text);
    const url = shotPath(published.id);
    sendJson(
      res,
      201,
      {
        id: published.id,
        createdAt: new Date(published.createdAt).toISOString(),
        url,
        playerUrl: playerPath(published.id),
        deleteToken: published.deleteToken,
        deleteUrl: `${url}#delete=${published.deleteToken}`,
      } satisfies PublishResult,
      { Location: apiShotPath(published.id) },
    );
  }

  private async getShot(res: ServerResponse, id: string): Promise<void> {
    const shot = await this.service.shot(id);
    if (!shot) throw unknownShot(id);
    const url = shotPath(id);
    sendJson(res, 200, {
      id,
      createdAt: new Date(shot.createdAt).toISOString(),
      url,
      playerUrl: playerPath(id),
      document: shot.document,
      scene: shot.scene && { ...shot.scene, url: apiScenePath(shot.scene.sha256) },
      parts: shot.parts.map((p) => ({ ...p, url: apiScenePath(p.sha256) })),
    } satisfies ShotResponse);
  }

  private async deleteShot(req: IncomingMessage, res: ServerResponse, id: string, client: string): Promise<void> {
    requireSameOrigin(req, this.origins);
    this.limit('publish', client);
    await this.service.deleteShot(id, bearerToken(req));
    sendEmpty(res, 204);
  }
}

/** Percent-decodes one path segment; a malformed escape yields a string no pattern matches. */
function decodeSegment(segment: string): string {
  try {
    return decodeURIComponent(segment);
  } catch {
    return '\u0000';
  }
}
