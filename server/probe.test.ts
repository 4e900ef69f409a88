/**
 * The defects a hostile probe of the share server found (issue 22), each pinned by a test
 * that fails without its fix: rate limits behind a proxy, the Origin check, log flooding by
 * aborted uploads, stale `.part` files, C1/bidi controls in scene names and size messages
 * that round the size and the limit to the same text. (The .gltf memory bound is in
 * sceneCheck.test.ts; the player's message for a missing shot in e2e/publish.spec.ts.)
 */
import { existsSync, writeFileSync } from 'node:fs';
import type { IncomingMessage } from 'node:http';
import { request as httpRequest } from 'node:http';
import { join } from 'node:path';
import { afterEach, describe, expect, test } from 'vitest';
import { testDocument } from '../web/headless/model/testing';
import { clientAddress } from './httpKit';
import type { LogRecord } from './requestLog';
import { publish, putScene, request, sha256Hex, sizedGlb, startTestServer, type TestServer } from './testing';

let servers: TestServer[] = [];
async function server(patch?: Parameters<typeof startTestServer>[0], log?: Parameters<typeof startTestServer>[1]): Promise<TestServer> {
  const s = await startTestServer(patch, log);
  servers.push(s);
  return s;
}
afterEach(async () => {
  await Promise.all(servers.map((s) => s.dispose()));
  servers = [];
});

describe('--trust-proxy takes the address the trusted proxy added', () => {
  test('a client cannot pass the rate limit by writing its own X-Forwarded-For entries', async () => {
    const s = await server((c) => {
      c.trustProxy = 1;
      c.limits.publish = { burst: 3, perHour: 60 };
    });
    // nginx with $proxy_add_x_forwarded_for appends the address it saw after what the client sent.
    const statuses: number[] = [];
    for (let i = 0; i < 5; i++) statuses.push((await publish(s, testDocument(), { 'X-Forwarded-For': `198.51.100.${i}, 203.0.113.7` })).status);
    expect(statuses).toEqual([201, 201, 201, 429, 429]);
    expect((await publish(s, testDocument(), { 'X-Forwarded-For': '203.0.113.8' })).status).toBe(201);
  });

  test('with N proxies, the entry N from the right (the peer counts as the last)', () => {
    const req = (xff: string | undefined) => ({ headers: xff === undefined ? {} : { 'x-forwarded-for': xff }, socket: { remoteAddress: '10.0.0.2' } }) as unknown as IncomingMessage;
    expect(clientAddress(req('1.1.1.1, 2.2.2.2'), 0)).toBe('10.0.0.2');
    expect(clientAddress(req('1.1.1.1, 2.2.2.2'), 1)).toBe('2.2.2.2');
    expect(clientAddress(req('spoofed, 1.1.1.1, 10.0.0.1'), 2)).toBe('1.1.1.1');
    expect(clientAddress(req('1.1.1.1'), 3)).toBe('1.1.1.1');
    expect(clientAddress(req(undefined), 1)).toBe('10.0.0.2');
  });
});

describe('the Origin check compares scheme, host and port, and refuses rebound host names', () => {
  test('https on an http server, and Origin = Host = a DNS name, are refused', async () => {
    const s = await server();
    const host = `127.0.0.1:${s.port}`;
    expect((await publish(s, testDocument(), { Origin: `https://${host}` })).status).toBe(403);
    const rebound = await publish(s, testDocument(), { Origin: `http://evil.example:${s.port}`, Host: `evil.example:${s.port}` });
    expect(rebound.status).toBe(403);
    expect(rebound.json().error.message).toContain('--public-url');
    expect((await publish(s, testDocument(), { Origin: `http://${host}` })).status).toBe(201);
    expect((await publish(s, testDocument(), { Origin: `http://localhost:${s.port}`, Host: `localhost:${s.port}` })).status).toBe(201);
  });

  test('with --public-url only that origin may publish; behind a trusted TLS proxy X-Forwarded-Proto counts', async () => {
    const s = await server((c) => (c.publicOrigins = ['https://shots.example.com']));
    expect((await publish(s, testDocument(), { Origin: 'https://shots.example.com', Host: 'shots.example.com' })).status).toBe(201);
    expect((await publish(s, testDocument(), { Origin: 'http://shots.example.com', Host: 'shots.example.com' })).status).toBe(403);
    expect((await publish(s, testDocument(), { Origin: `http://127.0.0.1:${s.port}` })).status).toBe(403);
    const proxied = await server((c) => (c.trustProxy = 1));
    expect((await publish(proxied, testDocument(), { Origin: `https://127.0.0.1:${proxied.port}`, 'X-Forwarded-Proto': 'https' })).status).toBe(201);
  });
});

test('an upload the client aborts is one info line in the log, not an error with a stack', async () => {
  const records: LogRecord[] = [];
  const s = await server(undefined, (r) => records.push(r));
  const big = sizedGlb(2 * 1024 * 1024, 11);
  await new Promise<void>((resolve) => {
    const req = httpRequest({ host: '127.0.0.1', port: s.port, method: 'PUT', path: `/api/scenes/${sha256Hex(big)}`, headers: { 'Content-Length': String(big.length) } });
    req.on('error', () => resolve());
    req.on('close', () => resolve());
    req.write(big.subarray(0, 256 * 1024), () => setTimeout(() => req.destroy(), 50));
  });
  await expect.poll(() => records.length).toBe(1);
  expect(records).toEqual([{ level: 'info', msg: 'request', method: 'PUT', path: `/api/scenes/${sha256Hex(big)}`, status: 499, ms: expect.any(Number), aborted: true }]);
});

test('uploads a killed server left in tmp/ are removed when the next one starts (it holds the data lock)', async () => {
  let s = await server();
  await s.close();
  const part = join(s.dataDir, 'tmp', 'left-by-a-crash.part');
  writeFileSync(part, 'half an upload');
  s = await s.restart();
  servers = [s];
  expect(existsSync(part)).toBe(false);
});

test('scene names with C1 or bidirectional controls are refused', async () => {
  const s = await server();
  const scene = sizedGlb(1000, 12);
  await putScene(s, scene);
  for (const name of ['city\u0085.glb', 'a\u009b31m.glb', 'gpj\u202e.exe']) {
    const response = await publish(s, { ...testDocument(), scene: { kind: 'file', name, sha256: sha256Hex(scene) } });
    expect(response.status, JSON.stringify(name)).toBe(422);
    expect(response.json().error.issues.map((i: { path: string }) => i.path)).toEqual(['scene.name']);
  }
});

test('a size just over a limit is not shown as the limit itself', async () => {
  const s = await server();
  const doc = JSON.stringify({ ...testDocument(), padding: 'x'.repeat(1_049_400) });
  const response = await request(s, 'POST', '/api/shots', { body: doc, headers: { 'Content-Type': 'application/json' } });
  expect(response.status).toBe(413);
  expect(response.json().error.message).toBe(`The camera document is ${Buffer.byteLength(doc).toLocaleString('en-US')} bytes; this server accepts documents up to 1 MiB (1,048,576 bytes) (its --max-document).`);
  const small = await server((c) => (c.limits.maxSceneBytes = 64 * 1024));
  const scene = await putScene(small, sizedGlb(100 * 1024));
  expect(scene.json().error.message).toMatch(/^The scene is 100 KiB; this server accepts scenes up to 64 KiB/);
});
