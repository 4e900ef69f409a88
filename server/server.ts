/**
 * The share server: one HTTP server on one port serving the built editor (staticFiles.ts) and
 * the share API (api.ts) over the configured storage (backends.ts: SQLite + files, or
 * PostgreSQL + an S3 store shared by several servers).
 *
 * Operations: one JSON log line per request (requestLog.ts: method, path, status, ms — never
 * headers, bodies or query strings, so never a token or a document); a client that drops its
 * upload is one such line with `aborted`, not an error. `close()` is graceful: it stops
 * accepting connections, lets requests in flight (uploads) finish for `shutdownGraceMs`, then
 * cuts what is left and closes the storage.
 */
import { createServer, type IncomingMessage, type ServerResponse } from 'node:http';
import type { AddressInfo } from 'node:net';
import { ShareApi } from './api';
import { openBackends } from './backends';
import type { ServerConfig } from './config';
import { clientAddress, sendProblem } from './httpKit';
import { Problem } from './problem';
import { errorText, isClientGone, requestRecord, type Log } from './requestLog';
import { ShotService } from './shotService';
import { StaticFiles } from './staticFiles';

export interface RunningServer {
  /** http://host:port (the address it listens on). */
  url: string;
  port: number;
  service: ShotService;
  /** Where shots and scenes are kept, for the start banner. */
  storage: { index: string; blobs: string };
  close(): Promise<void>;
}

/** A slow upload of the largest scene must still finish; a stalled one is dropped. */
const REQUEST_TIMEOUT_MS = 30 * 60 * 1000;
const HEADERS_TIMEOUT_MS = 30 * 1000;

export async function startShareServer(config: ServerConfig, log: Log = () => undefined): Promise<RunningServer> {
  const backends = await openBackends(config, (message) => log({ level: 'warn', msg: message }));
  const { index } = backends;
  const service = new ShotService(backends.blobs, index, config.limits, config.sceneGraceMs);
  try {
    await service.collect();
  } catch (error) {
    await backends.close();
    throw error;
  }
  const api = new ShareApi(service, config.limits, { publicOrigins: config.publicOrigins, trustProxy: config.trustProxy });
  const files = new StaticFiles(config.staticDir, async (id) => (await index.shot(id)) !== undefined);

  const inFlight = new Set<ServerResponse>();
  let stopping = false;
  let drained: () => void = () => undefined;

  const handle = async (req: IncomingMessage, res: ServerResponse) => {
    const started = performance.now();
    inFlight.add(res);
    if (stopping) res.setHeader('Connection', 'close');
    const path = new URL(req.url ?? '/', 'http://localhost').pathname;
    res.on('close', () => {
      inFlight.delete(res);
      log(requestRecord(req, res, path, performance.now() - started));
      if (stopping && inFlight.size === 0) drained();
    });
    try {
      if (path === '/api' || path.startsWith('/api/')) await api.handle(req, res, path, clientAddress(req, config.trustProxy));
      else await files.handle(req, res, path);
    } catch (error) {
      if (isClientGone(req, res, error)) {
        // The client went away mid-request (a cancelled upload): its request line says so.
        res.destroy();
        return;
      }
      const problem = error instanceof Problem ? error : new Problem(500, 'internal', 'The share server failed on this request; nothing was changed. Its log has the details.');
      if (!(error instanceof Problem)) log({ level: 'error', msg: 'request failed', method: req.method, path, error: errorText(error) });
      else if (problem.status === 503) log({ level: 'warn', msg: problem.message, code: problem.code, cause: errorText(problem.cause, false) });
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
    await backends.close();
    if (error.code === 'EADDRINUSE') throw new Error(`Port ${config.port} on ${config.host} is already in use; pick another with --port.`);
    throw error;
  });

  const collector = setInterval(() => {
    service.collect().catch((error: unknown) => log({ level: 'error', msg: 'collecting unused scenes failed', error: errorText(error, false) }));
  }, config.collectEveryMs);
  collector.unref();

  const { port } = server.address() as AddressInfo;
  const shownHost = config.host === '0.0.0.0' || config.host === '::' ? '127.0.0.1' : config.host;
  let closed: Promise<void> | null = null;
  return {
    url: `http://${shownHost.includes(':') ? `[${shownHost}]` : shownHost}:${port}`,
    port,
    service,
    storage: backends.describe,
    close: () =>
      (closed ??= (async () => {
        clearInterval(collector);
        stopping = true;
        api.stopping = true;
        // Requests in flight finish; their connections close after the response.
        for (const res of inFlight) if (!res.headersSent) res.setHeader('Connection', 'close');
        const allClosed = new Promise<void>((resolve) => server.close(() => resolve()));
        server.closeIdleConnections();
        if (inFlight.size > 0) {
          let timer: NodeJS.Timeout | undefined;
          await new Promise<void>((resolve) => {
            drained = resolve;
            timer = setTimeout(resolve, config.shutdownGraceMs);
          });
          clearTimeout(timer);
        }
        server.closeAllConnections();
        await allClosed;
        await backends.close();
      })()),
  };
}
