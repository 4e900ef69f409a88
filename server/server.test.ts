/**
 * The share server end to end over HTTP: a real server on a free port with a temporary data
 * directory, driven by raw requests (paths are sent exactly as written).
 */
import Database from 'better-sqlite3';
import { cpSync, existsSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { readFile } from 'node:fs/promises';
import { request as httpRequest } from 'node:http';
import { join } from 'node:path';
import { afterEach, describe, expect, test } from 'vitest';
import { testDocument } from '../web/headless/model/testing';
import { parseDocument, type CameraDocument } from '../web/headless/model/document';
import { startShareServer } from './server';
import { SHARE_API_MARKER } from './staticFiles';
import { TEST_INDEX_HTML, makeGlb, publish, putScene, request, sha256Hex, sizedGlb, startTestServer, type TestServer } from './testing';

const CUBE = readFileSync(fileURLToPath(new URL('../e2e/fixtures/orange-cube.glb', import.meta.url)));

let servers: TestServer[] = [];
async function server(patch?: Parameters<typeof startTestServer>[0]): Promise<TestServer> {
  const s = await startTestServer(patch);
  servers.push(s);
  return s;
}
afterEach(async () => {
  await Promise.all(servers.map((s) => s.dispose()));
  servers = [];
});

function fileDocument(bytes: Uint8Array, name = 'orange-cube.glb'): CameraDocument {
  return { ...testDocument(), scene: { kind: 'file', name, sha256: sha256Hex(bytes) } };
}

function storedSceneFiles(dataDir: string): string[] {
  const root = join(dataDir, 'scenes');
  return readdirSync(root).flatMap((prefix) => readdirSync(join(root, prefix)));
}

describe('publish and open', () => {
  test('a published scene and document come back byte for byte', async () => {
    const s = await server();
    const doc = fileDocument(CUBE);
    const put = await putScene(s, CUBE);
    expect(put.status).toBe(201);
    expect(put.json()).toMatchObject({ sha256: sha256Hex(CUBE), bytes: CUBE.length, format: 'glb', created: true });
    const published = await publish(s, doc);
    expect(published.status).toBe(201);
    const { id, url, playerUrl, deleteToken, deleteUrl } = published.json();
    expect(id).toMatch(/^[A-Za-z0-9_-]{16}$/);
    expect(url).toBe(`/s/${id}`);
    expect(playerUrl).toBe(`/s/${id}?player`);
    expect(deleteToken).toMatch(/^[A-Za-z0-9_-]{43}$/);
    expect(deleteUrl).toBe(`/s/${id}#delete=${deleteToken}`);

    const shot = await request(s, 'GET', `/api/shots/${id}`);
    expect(shot.status).toBe(200);
    const body = shot.json();
    expect(body.document).toEqual(JSON.parse(JSON.stringify(doc)));
    expect(parseDocument(body.document).ok).toBe(true);
    expect(body.scene).toEqual({ sha256: sha256Hex(CUBE), format: 'glb', bytes: CUBE.length, url: `/api/scenes/${sha256Hex(CUBE)}` });
    const scene = await request(s, 'GET', body.scene.url);
    expect(scene.status).toBe(200);
    expect(Buffer.compare(scene.body, CUBE)).toBe(0);
  });

  test('a sample-scene document is published without any upload', async () => {
    const s = await server();
    const published = await publish(s, testDocument());
    expect(published.status).toBe(201);
    const shot = (await request(s, 'GET', `/api/shots/${published.json().id}`)).json();
    expect(shot.scene).toBeNull();
    expect(shot.document.scene).toEqual({ kind: 'sample', id: 'tabletop' });
  });

  test('re-publishing gives a new link; both shots stay as they were published', async () => {
    const s = await server();
    const first = (await publish(s, testDocument())).json();
    const edited = testDocument();
    edited.keyframes[0]!.fov = 30;
    const second = (await publish(s, edited)).json();
    expect(second.id).not.toBe(first.id);
    expect((await request(s, 'GET', `/api/shots/${first.id}`)).json().document.keyframes[0].fov).toBe(50);
    expect((await request(s, 'GET', `/api/shots/${second.id}`)).json().document.keyframes[0].fov).toBe(30);
    expect((await request(s, 'PUT', `/api/shots/${first.id}`, { body: '{}' })).status).toBe(405);
  });

  test('the same scene uploaded twice is stored once', async () => {
    const s = await server();
    expect((await request(s, 'HEAD', `/api/scenes/${sha256Hex(CUBE)}`)).status).toBe(404);
    expect((await putScene(s, CUBE)).status).toBe(201);
    const again = await putScene(s, CUBE);
    expect(again.status).toBe(200);
    expect(again.json().created).toBe(false);
    expect((await request(s, 'HEAD', `/api/scenes/${sha256Hex(CUBE)}`)).status).toBe(200);
    expect((await publish(s, fileDocument(CUBE, 'a.glb'))).status).toBe(201);
    expect((await publish(s, fileDocument(CUBE, 'b.glb'))).status).toBe(201);
    expect(storedSceneFiles(s.dataDir)).toEqual([sha256Hex(CUBE)]);
    expect(readdirSync(join(s.dataDir, 'tmp'))).toEqual([]);
    expect(await s.service.index.counts()).toEqual({ shots: 2, scenes: 1, sceneBytes: CUBE.length });
  });

  test('a glTF JSON scene with embedded buffers is accepted', async () => {
    const s = await server();
    const gltf = Buffer.from(JSON.stringify({ asset: { version: '2.0' }, buffers: [{ byteLength: 4, uri: 'data:application/octet-stream;base64,AAAAAA==' }] }));
    const put = await putScene(s, gltf);
    expect(put.status).toBe(201);
    expect(put.json().format).toBe('gltf');
    const scene = await request(s, 'GET', `/api/scenes/${sha256Hex(gltf)}`);
    expect(scene.headers['content-disposition']).toBe(`attachment; filename="scene-${sha256Hex(gltf).slice(0, 12)}.gltf"`);
  });
});

describe('limits and bad input get a clear 4xx', () => {
  test('a scene over --max-upload is refused with the limit in the message, before and while reading', async () => {
    const s = await server((c) => (c.limits.maxSceneBytes = 64 * 1024));
    const big = sizedGlb(100 * 1024);
    const declared = await putScene(s, big);
    expect(declared.status).toBe(413);
    expect(declared.json().error).toMatchObject({ code: 'scene-too-large', maxBytes: 65536 });
    expect(declared.json().error.message).toContain('up to 64 KiB');
    const streamed = await streamUpload(s, `/api/scenes/${sha256Hex(big)}`, big);
    expect(streamed.status).toBe(413);
    expect(storedSceneFiles(s.dataDir)).toEqual([]);
    expect(readdirSync(join(s.dataDir, 'tmp'))).toEqual([]);
  });

  test('a document over --max-document is refused', async () => {
    const s = await server((c) => (c.limits.maxDocumentBytes = 2048));
    const doc = testDocument();
    const response = await publish(s, { ...doc, padding: 'x'.repeat(4096) });
    expect(response.status).toBe(413);
    expect(response.json().error.message).toMatch(/up to 2 KiB/);
  });

  test('only glTF 2.0 is accepted as a scene, by content', async () => {
    const s = await server();
    const png = Buffer.from('89504e470d0a1a0a0000000d49484452', 'hex');
    const notGltf = await putScene(s, png);
    expect(notGltf.status).toBe(415);
    expect(notGltf.json().error.message).toMatch(/neither a GLB .* nor a glTF JSON/);
    const html = Buffer.from('<html><script>alert(1)</script></html>');
    expect((await putScene(s, html)).status).toBe(415);
    const gltf1 = Buffer.from(JSON.stringify({ asset: { version: '1.0' } }));
    expect((await putScene(s, gltf1)).json().error.message).toContain('asset.version "1.0"');
    const truncated = makeGlb().subarray(0, 24);
    const cut = await putScene(s, truncated);
    expect(cut.status).toBe(422);
    expect(cut.json().error.message).toMatch(/GLB header says the file is \d+ bytes, but 24 bytes/);
    expect(storedSceneFiles(s.dataDir)).toEqual([]);
  });

  test('a scene that refers to external files is refused, naming the file', async () => {
    const s = await server();
    const external = makeGlb({ images: [{ uri: 'textures/wood.png' }] });
    const response = await putScene(s, external);
    expect(response.status).toBe(422);
    expect(response.json().error.message).toContain('external file "textures/wood.png" (images[0].uri)');
    const web = Buffer.from(JSON.stringify({ asset: { version: '2.0' }, buffers: [{ byteLength: 8, uri: 'https://example.com/x.bin' }] }));
    expect((await putScene(s, web)).json().error.message).toContain('"https://example.com/x.bin" (buffers[0].uri)');
  });

  test('bytes that do not match the hash in the address are refused', async () => {
    const s = await server();
    const response = await putScene(s, CUBE, 'a'.repeat(64));
    expect(response.status).toBe(400);
    expect(response.json().error.code).toBe('hash-mismatch');
    expect((await request(s, 'PUT', '/api/scenes/not-a-hash', { body: CUBE })).status).toBe(404);
  });

  test('an invalid document is refused with the editor’s issue list', async () => {
    const s = await server();
    const doc = testDocument();
    const bad = { ...doc, keyframes: [{ ...doc.keyframes[0], fov: 500 }, { ...doc.keyframes[1], eyeOffset: [0, 'x', 0] }] };
    const response = await publish(s, bad);
    expect(response.status).toBe(422);
    const error = response.json().error;
    expect(error.code).toBe('invalid-document');
    expect(error.issues.map((i: { path: string }) => i.path)).toEqual(expect.arrayContaining(['keyframes[0].fov', 'keyframes[1].eyeOffset[1]']));
    expect(error.message).toContain('keyframes[0].fov');
    expect((await publish(s, '{"format":')).status).toBe(400);
    expect((await publish(s, JSON.stringify(doc), { 'Content-Type': 'text/plain' })).status).toBe(415);
  });

  test('a document for a scene file the server does not hold is refused until the scene is uploaded', async () => {
    const s = await server();
    const response = await publish(s, fileDocument(CUBE));
    expect(response.status).toBe(409);
    expect(response.json().error).toMatchObject({ code: 'scene-missing', sha256: sha256Hex(CUBE) });
    await putScene(s, CUBE);
    expect((await publish(s, fileDocument(CUBE))).status).toBe(201);
  });

  test('unknown and malformed ids give 404', async () => {
    const s = await server();
    const unknown = await request(s, 'GET', '/api/shots/AAAAAAAAAAAAAAAA');
    expect(unknown.status).toBe(404);
    expect(unknown.json().error.message).toContain('no published shot');
    expect((await request(s, 'GET', '/api/shots/short')).status).toBe(404);
    expect((await request(s, 'GET', `/api/scenes/${'0'.repeat(64)}`)).status).toBe(404);
    expect((await request(s, 'GET', '/api/nothing')).status).toBe(404);
    const page = await request(s, 'GET', '/s/AAAAAAAAAAAAAAAA');
    expect(page.status).toBe(404);
    expect(page.body.toString()).toBe(TEST_INDEX_HTML.replace('</head>', `${SHARE_API_MARKER}</head>`));
  });

  test('path tricks never leave the editor folder or reach the data directory', async () => {
    const s = await server();
    await putScene(s, CUBE);
    const tricks = [
      '/../secret.txt',
      '/%2e%2e/secret.txt',
      '/..%2fsecret.txt',
      '/assets/..%2f..%2fsecret.txt',
      '/%2e%2e%5csecret.txt',
      '/..\\secret.txt',
      '/index.html%00.js',
      '/.%2e/data/shots.sqlite',
      `/api/scenes/..%2f..%2fshots.sqlite`,
      `/api/scenes/${sha256Hex(CUBE)}%2f..%2f..%2fshots.sqlite`,
      '/s/..%2f..%2fsecret.txt',
      '//etc/passwd',
    ];
    for (const path of tricks) {
      const response = await request(s, 'GET', path);
      expect(response.status, path).toBeGreaterThanOrEqual(400);
      expect(response.status, path).toBeLessThan(500);
      expect(response.body.toString(), path).not.toContain('outside the static folder');
      expect(response.body.toString(), path).not.toContain('SQLite format');
    }
    expect((await request(s, 'GET', '/index.html')).body.toString()).toContain('<title>test editor</title>');
  });

  test('the KTX2 transcoder worker of the build is served under its own narrow policy', async () => {
    const s = await server();
    mkdirSync(join(s.staticDir, 'three-decoders', 'basis'), { recursive: true });
    writeFileSync(join(s.staticDir, 'three-decoders', 'basis', 'ktx2_worker.js'), '/* worker */');
    const worker = await request(s, 'GET', '/three-decoders/basis/ktx2_worker.js');
    expect(worker.status).toBe(200);
    expect(worker.headers['content-security-policy']).toBe("default-src 'none'; script-src 'unsafe-eval' 'wasm-unsafe-eval'");
    expect((await request(s, 'GET', '/index.html')).headers['content-security-policy']).toBeUndefined();
  });

  test('too many publishes from one client get 429 with Retry-After', async () => {
    const s = await server((c) => (c.limits.publish = { burst: 2, perHour: 60 }));
    expect((await publish(s, testDocument())).status).toBe(201);
    expect((await publish(s, testDocument())).status).toBe(201);
    const limited = await publish(s, testDocument());
    expect(limited.status).toBe(429);
    expect(limited.headers['retry-after']).toBe('60');
    expect(limited.json().error.message).toBe('Too many publishes and deletes from your address; try again in 60 s.');
  });
});

describe('safety headers', () => {
  test('every response has nosniff; uploads are sandboxed attachments; CORS stays closed', async () => {
    const s = await server();
    await putScene(s, CUBE);
    const published = (await publish(s, fileDocument(CUBE))).json();
    const responses = [
      await request(s, 'GET', '/'),
      await request(s, 'GET', '/api/info'),
      await request(s, 'GET', `/api/shots/${published.id}`),
      await request(s, 'GET', `/api/scenes/${sha256Hex(CUBE)}`, { headers: { Origin: 'https://elsewhere.example' } }),
      await request(s, 'OPTIONS', '/api/shots', { headers: { Origin: 'https://elsewhere.example', 'Access-Control-Request-Method': 'POST' } }),
    ];
    for (const r of responses) {
      expect(r.headers['x-content-type-options']).toBe('nosniff');
      expect(Object.keys(r.headers).filter((h) => h.startsWith('access-control-'))).toEqual([]);
    }
    expect(responses[4]!.status).toBe(405);
    const scene = responses[3]!;
    expect(scene.headers['content-type']).toBe('application/octet-stream');
    expect(scene.headers['content-disposition']).toMatch(/^attachment; filename="scene-[0-9a-f]{12}\.glb"$/);
    expect(scene.headers['content-security-policy']).toBe("default-src 'none'; sandbox");
    expect(responses[2]!.headers['content-type']).toBe('application/json; charset=utf-8');
    expect(responses[0]!.headers['content-type']).toBe('text/html; charset=utf-8');
  });

  test('state-changing requests from another origin are refused', async () => {
    const s = await server();
    const evil = { Origin: 'https://elsewhere.example' };
    expect((await publish(s, testDocument(), evil)).status).toBe(403);
    expect((await request(s, 'PUT', `/api/scenes/${sha256Hex(CUBE)}`, { body: CUBE, headers: evil })).status).toBe(403);
    const same = await publish(s, testDocument(), { Origin: `http://127.0.0.1:${s.port}` });
    expect(same.status).toBe(201);
    expect((await request(s, 'DELETE', `/api/shots/${same.json().id}`, { headers: { ...evil, Authorization: `Bearer ${same.json().deleteToken}` } })).status).toBe(403);
  });

  test('/api/info names the service and its limits', async () => {
    const s = await server((c) => (c.limits.maxSceneBytes = 5_000_000));
    expect((await request(s, 'GET', '/api/info')).json()).toEqual({ service: 'optflowcam-share', apiVersion: 1, limits: { maxSceneBytes: 5_000_000, maxDocumentBytes: 1024 * 1024 } });
  });
});

describe('durability', () => {
  test('a restart keeps every shot and scene', async () => {
    let s = await server();
    await putScene(s, CUBE);
    const withScene = (await publish(s, fileDocument(CUBE))).json();
    const sample = (await publish(s, testDocument())).json();
    const before = [(await request(s, 'GET', `/api/shots/${withScene.id}`)).body, (await request(s, 'GET', `/api/shots/${sample.id}`)).body];
    s = await s.restart();
    servers = [s];
    expect((await request(s, 'GET', `/api/shots/${withScene.id}`)).body).toEqual(before[0]);
    expect((await request(s, 'GET', `/api/shots/${sample.id}`)).body).toEqual(before[1]);
    expect(Buffer.compare((await request(s, 'GET', `/api/scenes/${sha256Hex(CUBE)}`)).body, CUBE)).toBe(0);
    expect((await request(s, 'GET', `/s/${withScene.id}`)).status).toBe(200);
    // The delete token still works after the restart.
    expect((await request(s, 'DELETE', `/api/shots/${sample.id}`, { headers: { Authorization: `Bearer ${sample.deleteToken}` } })).status).toBe(204);
  });

  test('an upload cut off mid-way leaves no entry and no file', async () => {
    const s = await server();
    const big = sizedGlb(2 * 1024 * 1024, 7);
    await new Promise<void>((resolve) => {
      const req = httpRequest({ host: '127.0.0.1', port: s.port, method: 'PUT', path: `/api/scenes/${sha256Hex(big)}`, headers: { 'Content-Length': String(big.length) } });
      req.on('error', () => resolve());
      req.write(big.subarray(0, 512 * 1024), () => setTimeout(() => req.destroy(), 50));
      req.on('close', () => resolve());
    });
    await expect.poll(() => readdirSync(join(s.dataDir, 'tmp')).length).toBe(0);
    expect(storedSceneFiles(s.dataDir)).toEqual([]);
    expect((await request(s, 'HEAD', `/api/scenes/${sha256Hex(big)}`)).status).toBe(404);
    expect((await publish(s, fileDocument(big))).status).toBe(409);
    expect((await putScene(s, big)).status).toBe(201);
  });

  test('an online backup (README: SQLite backup + copy of scenes/) restores every shot', async () => {
    const s = await server();
    await putScene(s, CUBE);
    const shot = (await publish(s, fileDocument(CUBE))).json();
    const restored = join(s.dataDir, '..', 'restored');
    mkdirSync(restored);
    await new Database(join(s.dataDir, 'shots.sqlite'), { readonly: true }).backup(join(restored, 'shots.sqlite'));
    cpSync(join(s.dataDir, 'scenes'), join(restored, 'scenes'), { recursive: true });
    const copy = await startShareServer({ ...s.config, dataDir: restored, port: 0 });
    try {
      expect((await request(copy, 'GET', `/api/shots/${shot.id}`)).json().document).toEqual(JSON.parse(JSON.stringify(fileDocument(CUBE))));
      expect(Buffer.compare((await request(copy, 'GET', `/api/scenes/${sha256Hex(CUBE)}`)).body, CUBE)).toBe(0);
    } finally {
      await copy.close();
    }
  });

  test('a second server on the same data directory refuses to start', async () => {
    const s = await server();
    await expect(startShareServer({ ...s.config, port: 0 })).rejects.toThrow(/in use by another share server/);
    expect((await publish(s, testDocument())).status).toBe(201);
  });

  test('scene files left without an index row by a crash are collected; used scenes never are', async () => {
    const s = await server((c) => (c.sceneGraceMs = 0));
    await putScene(s, CUBE);
    await publish(s, fileDocument(CUBE));
    const orphan = sizedGlb(4096, 3);
    const pending = await s.service.blobs.begin();
    await pending.write(orphan);
    await s.service.blobs.commit(pending, sha256Hex(orphan));
    expect(storedSceneFiles(s.dataDir).sort()).toEqual([sha256Hex(CUBE), sha256Hex(orphan)].sort());
    await new Promise((r) => setTimeout(r, 5));
    expect(await s.service.collect()).toEqual({ scenes: 1, temporary: 0 });
    expect(storedSceneFiles(s.dataDir)).toEqual([sha256Hex(CUBE)]);
  });
});

describe('delete', () => {
  test('only the delete token deletes a shot; its scene goes when no shot uses it', async () => {
    const s = await server((c) => (c.sceneGraceMs = 0));
    await putScene(s, CUBE);
    const a = (await publish(s, fileDocument(CUBE))).json();
    const b = (await publish(s, fileDocument(CUBE))).json();
    const del = (id: string, token?: string) => request(s, 'DELETE', `/api/shots/${id}`, { headers: token === undefined ? {} : { Authorization: `Bearer ${token}` } });
    const missing = await del(a.id);
    expect(missing.status).toBe(401);
    expect(missing.json().error.message).toContain('needs its delete token');
    expect((await del(a.id, b.deleteToken)).status).toBe(403);
    expect((await del(a.id, 'x')).status).toBe(403);
    expect((await request(s, 'GET', `/api/shots/${a.id}`)).status).toBe(200);
    await new Promise((r) => setTimeout(r, 5));
    expect((await del(a.id, a.deleteToken)).status).toBe(204);
    expect((await request(s, 'GET', `/api/shots/${a.id}`)).status).toBe(404);
    expect((await del(a.id, a.deleteToken)).status).toBe(404);
    // b still uses the scene.
    expect((await request(s, 'GET', `/api/scenes/${sha256Hex(CUBE)}`)).status).toBe(200);
    expect((await del(b.id, b.deleteToken)).status).toBe(204);
    expect((await request(s, 'GET', `/api/scenes/${sha256Hex(CUBE)}`)).status).toBe(404);
    expect(storedSceneFiles(s.dataDir)).toEqual([]);
  });

  test('a freshly uploaded scene no shot uses yet survives collection during the grace period', async () => {
    const s = await server();
    await putScene(s, CUBE);
    expect(await s.service.collect()).toEqual({ scenes: 0, temporary: 0 });
    expect((await publish(s, fileDocument(CUBE))).status).toBe(201);
  });
});

test('50 concurrent publishes with their scenes all succeed', async () => {
  const s = await server();
  const scenes = Array.from({ length: 50 }, (_, i) => (i % 5 === 0 ? CUBE : sizedGlb(20_000 + i * 100, i)));
  const results = await Promise.all(
    scenes.map(async (bytes, i) => {
      const put = await putScene(s, bytes);
      const doc = fileDocument(bytes, `scene-${i}.glb`);
      doc.keyframes[0]!.fov = 20 + i;
      const published = await publish(s, doc);
      return { put: put.status, publish: published.status, id: published.json().id as string, fov: 20 + i, sha: sha256Hex(bytes) };
    }),
  );
  expect(results.filter((r) => r.publish !== 201)).toEqual([]);
  expect(results.every((r) => r.put === 201 || r.put === 200)).toBe(true);
  expect(new Set(results.map((r) => r.id)).size).toBe(50);
  for (const r of results) {
    const shot = (await request(s, 'GET', `/api/shots/${r.id}`)).json();
    expect(shot.document.keyframes[0].fov).toBe(r.fov);
    expect(shot.scene.sha256).toBe(r.sha);
  }
  expect(storedSceneFiles(s.dataDir)).toHaveLength(41);
  expect(await readFile(join(s.dataDir, 'scenes', sha256Hex(CUBE).slice(0, 2), sha256Hex(CUBE)))).toEqual(CUBE);
  expect(existsSync(join(s.dataDir, 'shots.sqlite'))).toBe(true);
});

/** Sends a body without Content-Length (chunked), so the server only learns the size while reading. */
function streamUpload(s: { port: number }, path: string, bytes: Uint8Array): Promise<{ status: number }> {
  return new Promise((resolve, reject) => {
    const req = httpRequest({ host: '127.0.0.1', port: s.port, method: 'PUT', path, headers: { 'Transfer-Encoding': 'chunked' } }, (res) => {
      res.resume();
      resolve({ status: res.statusCode ?? 0 });
    });
    req.on('error', (e) => (e.message.includes('EPIPE') || e.message.includes('ECONNRESET') ? undefined : reject(e)));
    for (let at = 0; at < bytes.length; at += 16 * 1024) req.write(bytes.subarray(at, at + 16 * 1024));
    req.end();
  });
}
