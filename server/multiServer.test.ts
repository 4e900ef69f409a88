/**
 * Several share servers at once (issue 22): two server processes, as `npm run serve` runs
 * them, on one PostgreSQL and one SeaweedFS (real servers, started for this file). Publish on
 * one and read or delete on the other; concurrent publishes over both; the same scene sent to
 * both at once; PostgreSQL restarting and the object store stopping under load; `kill -9`
 * during an upload. Clients are told apart by X-Forwarded-For (the servers trust one proxy
 * hop), so the per-client rate limits do not interfere.
 */
import { ListMultipartUploadsCommand, ListObjectsV2Command } from '@aws-sdk/client-s3';
import { randomBytes } from 'node:crypto';
import { mkdtempSync, rmSync } from 'node:fs';
import { request as httpRequest } from 'node:http';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import pg from 'pg';
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { parseDocument, type CameraDocument } from '../web/headless/model/document';
import { testDocument } from '../web/headless/model/testing';
import { HAS_POSTGRES, HAS_SEAWEEDFS, freshDatabase, startSharedServices, type SharedServices } from './testing/backends';
import { IN_CI, freePorts } from './testing/ports';
import { POSTGRES_INSTALL_HINT } from './testing/postgres';
import { SEAWEEDFS_INSTALL_HINT, TEST_S3_ENV } from './testing/seaweedfs';
import { spawnServer, type ServerProcess } from './testing/serverProcess';
import { publish, putScene, request, sha256Hex, sizedGlb, type RawResponse } from './testing';

const RUNNABLE = (HAS_POSTGRES && HAS_SEAWEEDFS) || IN_CI;
if (!RUNNABLE) console.warn(`multiServer.test.ts skipped: ${[!HAS_POSTGRES && POSTGRES_INSTALL_HINT, !HAS_SEAWEEDFS && SEAWEEDFS_INSTALL_HINT].filter(Boolean).join('; ')}`);

let services: SharedServices;
let database: string;
let blobsUrl: string;
let prefix: string;
let dataRoot: string;
let ports: number[];
let a: ServerProcess;
let b: ServerProcess;
/** Every shot published with 201 in this file: it must stay readable to the end. */
const published: { id: string; fov: number; server: string }[] = [];

/** A client address of its own (X-Forwarded-For behind the trusted hop), so no request of this file meets a rate limit. */
const client = () => ({ 'X-Forwarded-For': `10.${randomBytes(3).join('.')}` });

function start(port: number): Promise<ServerProcess> {
  return spawnServer(port, ['--trust-proxy', '--database', database, '--blobs', blobsUrl, '--data', join(dataRoot, String(port)), '--shutdown-grace', '5'], TEST_S3_ENV);
}

async function keys(under: string): Promise<string[]> {
  const listed = await services.s3!.client.send(new ListObjectsV2Command({ Bucket: services.s3!.location.bucket, Prefix: `${prefix}${under}` }));
  return (listed.Contents ?? []).map((o) => o.Key!.slice(prefix.length));
}

function fileDocument(bytes: Uint8Array, fov = 50): CameraDocument {
  const doc: CameraDocument = { ...testDocument(), scene: { kind: 'file', name: 'scene.glb', sha256: sha256Hex(bytes) } };
  doc.keyframes[0]!.fov = fov;
  return doc;
}

function expectCleanUnavailable(response: RawResponse, code: string): void {
  expect(response.status).toBe(503);
  expect(response.headers['retry-after']).toBe('5');
  expect(response.json().error.code).toBe(code);
}

describe.runIf(RUNNABLE)('two share servers on one PostgreSQL and one SeaweedFS', () => {
  beforeAll(async () => {
    services = await startSharedServices([{ index: 'postgres', blobs: 's3' }]);
    database = await freshDatabase(services.pg!);
    prefix = `multi-${randomBytes(4).toString('hex')}/`;
    blobsUrl = `s3://${services.s3!.location.bucket}/${prefix}?endpoint=${encodeURIComponent(services.s3!.location.endpoint!)}`;
    dataRoot = mkdtempSync(join(tmpdir(), 'optflowcam-multi-'));
    ports = await freePorts(2);
    // One after the other: the first may rebuild the server bundle.
    a = await start(ports[0]!);
    b = await start(ports[1]!);
  }, 240_000);
  afterAll(async () => {
    await Promise.all([a?.stop(), b?.stop()]);
    await services?.dispose();
    if (dataRoot) rmSync(dataRoot, { recursive: true, force: true });
  }, 60_000); // the servers' shutdown grace, then SeaweedFS's (10 s) and PostgreSQL's

  test('both are healthy; publish on one, open and delete on the other', async () => {
    for (const s of [a, b]) expect((await request(s, 'GET', '/api/health')).json()).toEqual({ status: 'ok', database: 'ok', store: 'ok' });
    const scene = sizedGlb(300_000, 1);
    expect((await putScene(a, scene, undefined, client())).status).toBe(201);
    const shot = (await publish(a, fileDocument(scene, 33), client())).json();
    const read = (await request(b, 'GET', `/api/shots/${shot.id}`)).json();
    expect(read.document).toEqual(JSON.parse(JSON.stringify(fileDocument(scene, 33))));
    expect(Buffer.compare((await request(b, 'GET', read.scene.url)).body, scene)).toBe(0);
    expect((await request(b, 'DELETE', `/api/shots/${shot.id}`, { headers: { Authorization: `Bearer ${shot.deleteToken}`, ...client() } })).status).toBe(204);
    expect((await request(a, 'GET', `/api/shots/${shot.id}`)).status).toBe(404);
    expect((await request(a, 'DELETE', `/api/shots/${shot.id}`, { headers: { Authorization: `Bearer ${shot.deleteToken}` } })).status).toBe(404);
  });

  test('50 concurrent publishes with their scenes spread over both all succeed and read back from the other', async () => {
    const results = await Promise.all(
      Array.from({ length: 50 }, async (_, i) => {
        const [to, from] = i % 2 === 0 ? [a, b] : [b, a];
        const headers = client();
        // 40 distinct scenes: publishes i and i + 40 share one (the dedup under concurrency).
        const scene = sizedGlb(20_000 + (i % 40) * 50, 100 + (i % 40));
        const put = await putScene(to, scene, undefined, headers);
        const response = await publish(to, fileDocument(scene, 20 + i), headers);
        return { put: put.status, status: response.status, id: response.json().id as string, fov: 20 + i, from, sha: sha256Hex(scene) };
      }),
    );
    expect(results.filter((r) => r.status !== 201)).toEqual([]);
    expect(results.every((r) => r.put === 201 || r.put === 200)).toBe(true);
    expect(new Set(results.map((r) => r.id)).size).toBe(50);
    for (const r of results) {
      const shot = (await request(r.from, 'GET', `/api/shots/${r.id}`, { headers: client() })).json();
      expect(shot.document.keyframes[0].fov).toBe(r.fov);
      expect(shot.scene.sha256).toBe(r.sha);
      published.push({ id: r.id, fov: r.fov, server: 'both' });
    }
    expect((await keys('scenes/')).length).toBe(41);
    expect(await keys('tmp/')).toEqual([]);
  });

  test('the same scene sent to both servers at once is stored once', async () => {
    const scene = sizedGlb(6 * 1024 * 1024, 2);
    const sha = sha256Hex(scene);
    const puts = await Promise.all(Array.from({ length: 6 }, (_, i) => putScene(i % 2 ? a : b, scene, sha, client())));
    expect(puts.map((p) => p.status).sort()).toEqual([200, 200, 200, 200, 200, 201]);
    expect(puts.filter((p) => p.json().created)).toHaveLength(1);
    expect((await keys('scenes/')).filter((k) => k === `scenes/${sha}`)).toHaveLength(1);
    expect(await keys('tmp/')).toEqual([]);
    const admin = new pg.Client({ connectionString: database });
    await admin.connect();
    try {
      expect((await admin.query('SELECT count(*)::int AS n FROM scenes WHERE sha256 = $1', [sha])).rows[0].n).toBe(1);
    } finally {
      await admin.end();
    }
  });

  test('PostgreSQL restarted during publishes: each one succeeds or gets a clean 503 with Retry-After; none is lost or half-written', async () => {
    const outcomes: { status: number; id?: string; fov: number; response: RawResponse }[] = [];
    let running = true;
    const worker = async (w: number) => {
      for (let i = 0; running; i++) {
        const fov = 20 + ((w * 7 + i) % 60);
        const doc = testDocument();
        doc.keyframes[0]!.fov = fov;
        const response = await publish(w % 2 ? a : b, doc, client());
        outcomes.push({ status: response.status, id: response.status === 201 ? response.json().id : undefined, fov, response });
      }
    };
    const workers = Array.from({ length: 6 }, (_, w) => worker(w));
    await new Promise((r) => setTimeout(r, 800));
    await services.pg!.restart();
    await new Promise((r) => setTimeout(r, 1500));
    running = false;
    await Promise.all(workers);

    const statuses = new Set(outcomes.map((o) => o.status));
    expect([...statuses].filter((s) => s !== 201 && s !== 503)).toEqual([]);
    for (const o of outcomes.filter((o) => o.status === 503)) expectCleanUnavailable(o.response, 'database-unavailable');
    expect(outcomes.filter((o) => o.status === 201).length).toBeGreaterThan(10);
    console.log(`PostgreSQL restart: ${outcomes.length} publishes, ${outcomes.filter((o) => o.status === 503).length} answered 503`);
    for (const o of outcomes.filter((o) => o.status === 201)) {
      const shot = await request(a, 'GET', `/api/shots/${o.id}`, { headers: client() });
      expect(shot.status).toBe(200);
      expect(shot.json().document.keyframes[0].fov).toBe(o.fov);
      published.push({ id: o.id!, fov: o.fov, server: 'both' });
    }
    const admin = new pg.Client({ connectionString: database });
    await admin.connect();
    try {
      const { rows } = await admin.query<{ id: string; document: string }>('SELECT id, document FROM shots');
      expect(rows.length).toBeGreaterThanOrEqual(published.length);
      for (const row of rows) expect(parseDocument(JSON.parse(row.document)).ok, row.id).toBe(true);
    } finally {
      await admin.end();
    }
  });

  test('the object store stopped: uploads get 503, published shots still open, the health check says which part is down', async () => {
    const before = published[0]!;
    await services.s3!.stop();
    try {
      const scene = sizedGlb(50_000, 3);
      expectCleanUnavailable(await putScene(a, scene, undefined, client()), 'store-unavailable');
      expect((await publish(b, fileDocument(scene), client())).status).toBe(409);
      const shot = await request(b, 'GET', `/api/shots/${before.id}`);
      expect(shot.status).toBe(200);
      expect(shot.json().document.keyframes[0].fov).toBe(before.fov);
      expectCleanUnavailable(await request(a, 'GET', shot.json().scene.url), 'store-unavailable');
      const health = await request(a, 'GET', '/api/health');
      expect(health.status).toBe(503);
      expect(health.json()).toEqual({ status: 'unavailable', database: 'ok', store: 'unreachable' });
      expect(a.records().filter((r) => r.level === 'error')).toEqual([]);
    } finally {
      await services.s3!.start();
    }
    expect((await putScene(a, sizedGlb(50_000, 3), undefined, client())).status).toBe(201);
  });

  test('kill -9 of one server during a 20 MB upload: nothing of it is stored, the other keeps serving, a restart loses nothing', async () => {
    const scene = sizedGlb(20 * 1024 * 1024, 4);
    const sha = sha256Hex(scene);
    const cut = new Promise<void>((resolve) => {
      const req = httpRequest({ host: '127.0.0.1', port: a.port, method: 'PUT', path: `/api/scenes/${sha}`, headers: { 'Content-Length': String(scene.length), ...client() } });
      req.on('error', () => resolve());
      req.on('close', () => resolve());
      req.write(scene.subarray(0, 12 * 1024 * 1024), () => setTimeout(() => void a.kill(), 500));
    });
    await cut;
    await a.kill();
    expect((await request(b, 'HEAD', `/api/scenes/${sha}`)).status).toBe(404);
    expect(await keys(`scenes/${sha}`)).toEqual([]);
    expect(await keys('tmp/')).toEqual([]);
    const unfinished = await services.s3!.client.send(new ListMultipartUploadsCommand({ Bucket: services.s3!.location.bucket, Prefix: `${prefix}tmp/` }));
    console.log(`kill -9: ${unfinished.Uploads?.length ?? 0} unfinished multipart upload(s) left for discardStale`);
    for (const p of published.slice(0, 10)) expect((await request(b, 'GET', `/api/shots/${p.id}`)).status).toBe(200);

    a = await start(a.port);
    for (const p of published) {
      const shot = await request(a, 'GET', `/api/shots/${p.id}`, { headers: client() });
      expect(shot.status, p.id).toBe(200);
      expect(shot.json().document.keyframes[0].fov).toBe(p.fov);
    }
    const put = await putScene(a, scene, sha, client());
    expect(put.status).toBe(201);
    expect(Buffer.compare((await request(b, 'GET', `/api/scenes/${sha}`)).body, scene)).toBe(0);
  });
});
