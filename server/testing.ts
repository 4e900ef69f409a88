/** Helpers for the share server's tests (and its benchmark): scene files, a server on a free port, raw requests. */
import { createHash } from 'node:crypto';
import { mkdir, mkdtemp, rm, writeFile } from 'node:fs/promises';
import { request as httpRequest, type IncomingHttpHeaders } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { defaultConfig, type ServerConfig } from './config';
import type { Log } from './requestLog';
import { startShareServer, type RunningServer } from './server';

const pad4 = (n: number) => (n + 3) & ~3;

/** A GLB (glTF 2.0 binary) with the given JSON and binary chunk; `asset.version` defaults to "2.0". */
export function makeGlb(json: Record<string, unknown> = {}, bin: Uint8Array = new Uint8Array(0)): Buffer {
  const doc = { asset: { version: '2.0' }, ...json, ...(bin.length > 0 ? { buffers: [{ byteLength: bin.length }] } : {}) };
  const text = Buffer.from(JSON.stringify(doc));
  const jsonChunk = Buffer.alloc(pad4(text.length), 0x20);
  text.copy(jsonChunk);
  const chunk = (type: number, data: Uint8Array) => {
    const head = Buffer.alloc(8);
    head.writeUInt32LE(pad4(data.length), 0);
    head.writeUInt32LE(type, 4);
    const body = Buffer.alloc(pad4(data.length));
    body.set(data);
    return Buffer.concat([head, body]);
  };
  const chunks = [chunk(0x4e4f534a, jsonChunk), ...(bin.length > 0 ? [chunk(0x004e4942, bin)] : [])];
  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0);
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + chunks.reduce((n, c) => n + c.length, 0), 8);
  return Buffer.concat([header, ...chunks]);
}

/** A GLB of about `bytes` bytes whose binary chunk is filled from `seed` (distinct seeds, distinct hashes). */
export function sizedGlb(bytes: number, seed = 0): Buffer {
  const bin = new Uint8Array(Math.max(4, bytes - 64));
  let x = (seed + 1) * 2654435761;
  for (let i = 0; i < bin.length; i += 4) {
    x = (x ^ (x << 13)) >>> 0;
    x = (x ^ (x >>> 17)) >>> 0;
    x = (x ^ (x << 5)) >>> 0;
    bin[i] = x & 0xff;
  }
  return makeGlb({ extras: { seed } }, bin);
}

export function sha256Hex(bytes: Uint8Array): string {
  return createHash('sha256').update(bytes).digest('hex');
}

export interface TestServer extends RunningServer {
  dataDir: string;
  staticDir: string;
  config: ServerConfig;
  /** Closes the server and a new one on the same data directory and port (a restart). */
  restart(): Promise<TestServer>;
  /** Closes the server and removes its folders. */
  dispose(): Promise<void>;
}

/** The page served for `/` and `/s/<id>` in tests. */
export const TEST_INDEX_HTML = '<!doctype html><html><head><title>test editor</title></head></html>';

/** A share server on a free port over a fresh temporary data directory. */
export async function startTestServer(patch: (config: ServerConfig) => void = () => undefined, log?: Log): Promise<TestServer> {
  const base = await mkdtemp(join(tmpdir(), 'optflowcam-share-'));
  const staticDir = join(base, 'dist');
  await mkdir(staticDir);
  await writeFile(join(staticDir, 'index.html'), TEST_INDEX_HTML);
  await writeFile(join(base, 'secret.txt'), 'outside the static folder');
  const config = defaultConfig(base);
  config.dataDir = join(base, 'data');
  config.staticDir = staticDir;
  config.port = 0;
  patch(config);
  const open = async (c: ServerConfig): Promise<TestServer> => {
    const running = await startShareServer(c, log);
    const server: TestServer = {
      ...running,
      dataDir: c.dataDir,
      staticDir,
      config: c,
      restart: async () => {
        await running.close();
        return open({ ...c, port: running.port });
      },
      dispose: async () => {
        await running.close();
        await rm(base, { recursive: true, force: true });
      },
    };
    return server;
  };
  return open(config);
}

export interface RawResponse {
  status: number;
  headers: IncomingHttpHeaders;
  body: Buffer;
  json(): any;
}

/** One request with the path sent exactly as given (no URL normalisation, unlike fetch). */
export function request(server: { port: number }, method: string, path: string, options: { body?: Uint8Array | string; headers?: Record<string, string> } = {}): Promise<RawResponse> {
  return new Promise((resolve, reject) => {
    const req = httpRequest({ host: '127.0.0.1', port: server.port, method, path, headers: options.headers }, (res) => {
      const chunks: Buffer[] = [];
      res.on('data', (c: Buffer) => chunks.push(c));
      res.on('end', () => {
        const body = Buffer.concat(chunks);
        resolve({ status: res.statusCode ?? 0, headers: res.headers, body, json: () => JSON.parse(body.toString('utf8')) });
      });
      res.on('error', reject);
    });
    req.on('error', reject);
    req.end(options.body);
  });
}

/** Uploads a scene under its hash. */
export function putScene(server: { port: number }, bytes: Uint8Array, sha256 = sha256Hex(bytes), headers: Record<string, string> = {}): Promise<RawResponse> {
  return request(server, 'PUT', `/api/scenes/${sha256}`, { body: bytes, headers: { 'Content-Type': 'model/gltf-binary', ...headers } });
}

/** Publishes a document (an object, sent as JSON, or raw text). */
export function publish(server: { port: number }, document: unknown, headers: Record<string, string> = {}): Promise<RawResponse> {
  return request(server, 'POST', '/api/shots', { body: typeof document === 'string' ? document : JSON.stringify(document), headers: { 'Content-Type': 'application/json', ...headers } });
}
