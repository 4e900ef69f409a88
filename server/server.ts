/**
 * The share server: one HTTP server on one port serving the built editor (staticFiles.ts) and
 * the share API (api.ts) over the embedded storage (SQLite index + content-addressed files).
 */
import { mkdir } from 'node:fs/promises';
import { createServer, type IncomingMessage, type ServerResponse } from 'node:http';
import type { AddressInfo } from 'node:net';
import { ShareApi } from './api';
import type { ServerConfig } from './config';
import { FileSceneBlobs } from './fileBlobs';
import { clientAddress, sendProblem } from './httpKit';
import { Problem } from './problem';
import { ShotService } from './shotService';
import { SqliteShotIndex } from './sqliteIndex';
import { StaticFiles } from './staticFiles';

export interface RunningServer {
  /** http://host:port (the address it listens on). */
  url: string;
  port: number;
  service: ShotService;
  close(): Promise<void>;
}

/** A slow upload of the largest scene must still finish; a stalled one is dropped. */
const REQUEST_TIMEOUT_MS = 30 * 60 * 1000;
const HEADERS_TIMEOUT_MS = 30 * 1000;

export async function startShareServer(config: ServerConfig, log: (line: string) => void = () => undefined): Promise<RunningServer> {
  await mkdir(config.dataDir, { recursive: true });
  const blobs = await FileSceneBlobs.create(config.dataDir);
  const index = new SqliteShotIndex(config.dataDir);
  const service = new ShotService(blobs, index, config.limits, config.sceneGraceMs);
  try {
    await service.collect();
  } catch (error) {
    await index.close();
    throw error;
  }
  const api = new ShareApi(service, config.limits);
  const files = new StaticFiles(config.staticDir, async (id) => (await index.shot(id)) !== undefined);

  const handle = async (req: IncomingMessage, res: ServerResponse) => {
    try {
      const path = new URL(req.url ?? '/', 'http://localhost').pathname;
      if (path === '/api' || path.startsWith('/api/')) await api.handle(req, res, path, clientAddress(req, config.trustProxy));
      else await files.handle(req, res, path);
    } catch (error) {
      const problem = error instanceof Problem ? error : new Problem(500, 'internal', 'The share server failed on this request; nothing was changed. Its log has the details.');
      if (!(error instanceof Problem)) log(`error: ${req.method} ${req.url}: ${error instanceof Error ? (error.stack ?? error.message) : String(error)}`);
      if (res.headersSent) res.destroy();
      else sendProblem(res, problem, !req.complete);
    }
  };
  const server = createServer({ requestTimeout: REQUEST_TIMEOUT_MS, headersTimeout: HEADERS_TIMEOUT_MS }, (req, res) => void handle(req, res));

  await new Promise<void>((resolve, reject) => {
    server.once('error', reject);
    server.listen(config.port, config.host, () => {
      server.off('error', reject);
      resolve();
    });
  }).catch(async (error: NodeJS.ErrnoException) => {
    await index.close();
    if (error.code === 'EADDRINUSE') throw new Error(`Port ${config.port} on ${config.host} is already in use; pick another with --port.`);
    throw error;
  });

  const collector = setInterval(() => {
    service.collect().catch((error: unknown) => log(`error: collecting unused scenes: ${error instanceof Error ? error.message : String(error)}`));
  }, config.collectEveryMs);
  collector.unref();

  const { port } = server.address() as AddressInfo;
  const shownHost = config.host === '0.0.0.0' || config.host === '::' ? '127.0.0.1' : config.host;
  let closed: Promise<void> | null = null;
  return {
    url: `http://${shownHost.includes(':') ? `[${shownHost}]` : shownHost}:${port}`,
    port,
    service,
    close: () =>
      (closed ??= (async () => {
        clearInterval(collector);
        await new Promise<void>((resolve) => {
          server.close(() => resolve());
          server.closeAllConnections();
        });
        await index.close();
      })()),
  };
}
