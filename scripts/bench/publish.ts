/**
 * publish_roundtrip_5mb: publishing a shot with a 5 MB scene and opening it again, on
 * localhost, through the share server's HTTP API exactly as the editor does it — hash the
 * file (node:crypto here, crypto.subtle in the browser), check the server (HEAD), upload it (PUT), publish the document (POST), then read the
 * shot (GET), download the scene and check its hash. Every repetition uses a new scene (a
 * scene already on the server would skip the upload). Bundled and run by scripts/bench.mjs;
 * prints one JSON object (ms, median of 21 after 3 warm-up runs).
 */
import { createHash } from 'node:crypto';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { testDocument } from '../../web/headless/model/testing';
import { defaultConfig } from '../../server/config';
import { startShareServer } from '../../server/server';
import { sizedGlb } from '../../server/testing';

const SCENE_BYTES = 5 * 1000 * 1000;
const WARMUP = 3;
const REPS = 21;

async function hex(bytes: ArrayBuffer | Uint8Array): Promise<string> {
  return createHash('sha256').update(bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes)).digest('hex');
}

async function ok(response: Response, what: string): Promise<Response> {
  if (!response.ok) throw new Error(`${what}: ${response.status} ${await response.text()}`);
  return response;
}

async function roundTrip(base: string, scene: Uint8Array<ArrayBuffer>): Promise<void> {
  const sha256 = await hex(scene);
  const head = await fetch(`${base}/api/scenes/${sha256}`, { method: 'HEAD' });
  if (head.status !== 404) throw new Error(`the scene should be new (HEAD ${head.status})`);
  await ok(await fetch(`${base}/api/scenes/${sha256}`, { method: 'PUT', body: scene, headers: { 'Content-Type': 'application/octet-stream' } }), 'upload');
  const doc = { ...testDocument(), scene: { kind: 'file', name: 'bench.glb', sha256 } };
  const published = (await (await ok(await fetch(`${base}/api/shots`, { method: 'POST', body: JSON.stringify(doc), headers: { 'Content-Type': 'application/json' } }), 'publish')).json()) as { id: string };
  const shot = (await (await ok(await fetch(`${base}/api/shots/${published.id}`), 'open')).json()) as { scene: { url: string } };
  const bytes = await (await ok(await fetch(`${base}${shot.scene.url}`), 'scene download')).arrayBuffer();
  if ((await hex(bytes)) !== sha256) throw new Error('the downloaded scene differs from the upload');
}

const dataRoot = mkdtempSync(join(tmpdir(), 'optflowcam-bench-share-'));
const config = { ...defaultConfig(dataRoot), dataDir: join(dataRoot, 'data'), staticDir: null, port: 0 };
config.limits = { ...config.limits, publish: { burst: 1000, perHour: 1000 }, upload: { burst: 1000, perHour: 1000 } };
const server = await startShareServer(config);
try {
  const times: number[] = [];
  for (let i = 0; i < WARMUP + REPS; i++) {
    const scene = new Uint8Array(sizedGlb(SCENE_BYTES, i));
    const t0 = performance.now();
    await roundTrip(server.url, scene);
    if (i >= WARMUP) times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  console.log(JSON.stringify({ publish_roundtrip_5mb: times[Math.floor(times.length / 2)] }));
} finally {
  await server.close();
  rmSync(dataRoot, { recursive: true, force: true });
}
