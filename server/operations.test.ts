/**
 * Running the share server: the health check, the JSON request log (and what it never
 * contains), graceful shutdown with an upload in flight.
 */
import { readdirSync } from 'node:fs';
import { request as httpRequest } from 'node:http';
import { join } from 'node:path';
import { afterEach, expect, test } from 'vitest';
import { testDocument } from '../web/headless/model/testing';
import type { LogRecord } from './requestLog';
import { publish, putScene, request, sha256Hex, sizedGlb, startTestServer, type TestServer } from './testing';

let servers: TestServer[] = [];
afterEach(async () => {
  await Promise.all(servers.map((s) => s.dispose()));
  servers = [];
});
async function server(patch?: Parameters<typeof startTestServer>[0], log?: Parameters<typeof startTestServer>[1]): Promise<TestServer> {
  const s = await startTestServer(patch, log);
  servers.push(s);
  return s;
}

test('GET /api/health says whether the database and the scene store answer', async () => {
  const s = await server();
  const health = await request(s, 'GET', '/api/health');
  expect(health.status).toBe(200);
  expect(health.json()).toEqual({ status: 'ok', database: 'ok', store: 'ok' });
  expect(health.headers['cache-control']).toBe('no-store');
  expect((await request(s, 'POST', '/api/health')).status).toBe(405);
});

test('one JSON-ready line per request: method, path, status, ms; never a token, a document or a query', async () => {
  const records: LogRecord[] = [];
  const s = await server(undefined, (r) => records.push(r));
  const doc = { ...testDocument(), title: 'secret-title-of-the-shot' };
  const published = (await publish(s, doc)).json();
  await request(s, 'GET', `/api/shots/${published.id}?token=${published.deleteToken}`);
  await request(s, 'DELETE', `/api/shots/${published.id}`, { headers: { Authorization: `Bearer ${published.deleteToken}` } });
  await request(s, 'GET', '/api/shots/AAAAAAAAAAAAAAAA');
  await expect.poll(() => records.length).toBe(4);
  expect(records.map(({ method, path, status }) => ({ method, path, status }))).toEqual([
    { method: 'POST', path: '/api/shots', status: 201 },
    { method: 'GET', path: `/api/shots/${published.id}`, status: 200 },
    { method: 'DELETE', path: `/api/shots/${published.id}`, status: 204 },
    { method: 'GET', path: '/api/shots/AAAAAAAAAAAAAAAA', status: 404 },
  ]);
  for (const r of records) {
    expect(r).toMatchObject({ level: 'info', msg: 'request', ms: expect.any(Number) });
    expect(JSON.parse(JSON.stringify(r))).toEqual(r);
  }
  const text = JSON.stringify(records);
  expect(text).not.toContain(published.deleteToken);
  expect(text).not.toContain('secret-title');
});

test('closing lets an upload in flight finish, then refuses new connections', async () => {
  const s = await server((c) => (c.shutdownGraceMs = 20_000));
  const scene = sizedGlb(1024 * 1024, 21);
  const sha = sha256Hex(scene);
  let closed = false;
  const upload = new Promise<{ status: number; connection: string | undefined }>((resolve, reject) => {
    const req = httpRequest({ host: '127.0.0.1', port: s.port, method: 'PUT', path: `/api/scenes/${sha}`, headers: { 'Content-Length': String(scene.length) } }, (res) => {
      res.resume();
      res.on('end', () => resolve({ status: res.statusCode ?? 0, connection: res.headers.connection }));
    });
    req.on('error', reject);
    req.write(scene.subarray(0, 300 * 1024));
    // Once the server is receiving it (its temporary file exists), close; the rest arrives after.
    void expect
      .poll(() => readdirSync(join(s.dataDir, 'tmp')).length)
      .toBe(1)
      .then(() => {
        void s.close().then(() => (closed = true));
        setTimeout(() => req.end(scene.subarray(300 * 1024)), 300);
      });
  });
  const done = await upload;
  expect(done).toEqual({ status: 201, connection: 'close' });
  await expect.poll(() => closed).toBe(true);
  await expect(request(s, 'GET', '/api/info')).rejects.toThrow(/ECONNREFUSED/);
  const again = await s.restart();
  servers = [again];
  expect((await request(again, 'HEAD', `/api/scenes/${sha}`)).status).toBe(200);
  expect((await putScene(again, scene)).json().created).toBe(false);
});
