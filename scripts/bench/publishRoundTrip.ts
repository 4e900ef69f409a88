/**
 * One publish + open round trip of a new 5 MB scene through the share server's HTTP API,
 * exactly as the editor does it — hash the file (node:crypto here, crypto.subtle in the
 * browser), check the server (HEAD), upload it (PUT), publish the document (POST), then read
 * the shot (GET), download the scene and check its hash — and the median of REPS after
 * WARMUP. Shared by publish.ts (SQLite + files) and publishShared.ts (PostgreSQL + S3).
 */
import { createHash } from 'node:crypto';
import { performance } from 'node:perf_hooks';
import { testDocument } from '../../web/headless/model/testing';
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

/** Median ms of the round trip against the server at `base`; every repetition uses a new scene (seeds from `seed`). */
export async function medianRoundTrip(base: string, seed = 0): Promise<number> {
  const times: number[] = [];
  for (let i = 0; i < WARMUP + REPS; i++) {
    const scene = new Uint8Array(sizedGlb(SCENE_BYTES, seed + i));
    const t0 = performance.now();
    await roundTrip(base, scene);
    if (i >= WARMUP) times.push(performance.now() - t0);
  }
  return percentile(times, 0.5);
}

/** The `q` quantile of `values` (nearest rank). */
export function percentile(values: readonly number[], q: number): number {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1))]!;
}
