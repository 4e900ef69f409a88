/**
 * The storage contract (storage.ts), one suite run against every backend: the shot index on
 * SQLite and on PostgreSQL, the scene store on files and on an S3 store (SeaweedFS), in all
 * four combinations. Real servers, started once for this file (testing/backends.ts).
 */
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import { testDocument } from '../web/headless/model/testing';
import { openBackends, type Backends } from './backends';
import type { ServerConfig } from './config';
import { tokenDigest } from './ids';
import { PART_BYTES } from './s3Blobs';
import { ShotService } from './shotService';
import type { SceneBlobs } from './storage';
import { COMBOS, HAS_POSTGRES, HAS_SEAWEEDFS, freshConfig, skipReason, startSharedServices, type SharedServices } from './testing/backends';
import { IN_CI } from './testing/ports';
import { sha256Hex, sizedGlb } from './testing';

let services: SharedServices;
beforeAll(async () => {
  services = await startSharedServices(COMBOS);
}, 180_000);
// SeaweedFS may take its whole SIGTERM grace (10 s, then SIGKILL) to stop, beside PostgreSQL.
afterAll(async () => {
  await services?.dispose();
}, 60_000);

test('PostgreSQL and SeaweedFS are installed (required in CI)', () => {
  if (!IN_CI && !(HAS_POSTGRES && HAS_SEAWEEDFS)) console.warn(`storage.contract.test.ts: some backends skipped: ${[skipReason({ index: 'postgres', blobs: 'files' }), skipReason({ index: 'sqlite', blobs: 's3' })].filter(Boolean).join('; ')}`);
  if (IN_CI) expect({ postgres: HAS_POSTGRES, seaweedfs: HAS_SEAWEEDFS }).toEqual({ postgres: true, seaweedfs: true });
});

async function store(blobs: SceneBlobs, bytes: Uint8Array, pieces = 3): Promise<string> {
  const pending = await blobs.begin();
  const step = Math.ceil(bytes.length / pieces);
  for (let at = 0; at < bytes.length; at += step) await pending.write(bytes.subarray(at, at + step));
  await pending.finish();
  const sha256 = sha256Hex(bytes);
  await blobs.commit(pending, sha256);
  return sha256;
}

async function readAll(stream: NodeJS.ReadableStream): Promise<Buffer> {
  const chunks: Buffer[] = [];
  for await (const chunk of stream as AsyncIterable<Buffer>) chunks.push(chunk);
  return Buffer.concat(chunks);
}

const shotRecord = (id: string, sceneSha256: string | null, createdAt = 1000, partSha256s: string[] = []) => ({ id, document: JSON.stringify({ ...testDocument(), note: 'naïve ✓ 😀' }), sceneSha256, partSha256s, deleteTokenDigest: tokenDigest(`token-${id}`), createdAt });

describe.each(COMBOS)('$name', (combo) => {
  const reason = skipReason(combo);
  if (reason) console.warn(`storage.contract.test.ts (${combo.name}) skipped: ${reason}`);

  /** Fresh backends for one test, closed (and their temporary folder removed) afterwards. */
  async function withBackends(run: (b: Backends, config: ServerConfig) => Promise<void>): Promise<void> {
    const fresh = await freshConfig(combo, services);
    const backends = await openBackends(fresh.config);
    try {
      await run(backends, fresh.config);
    } finally {
      await backends.close();
      await fresh.dispose();
    }
  }

  describe.skipIf(reason !== null)('contract', () => {
    test('index: scenes are claimed and refreshed; shots reference existing scenes only; ids are unique', () =>
      withBackends(async ({ index }) => {
        const sha = 'a'.repeat(64);
        expect(await index.scene(sha)).toBeUndefined();
        await index.claimScene({ sha256: sha, format: 'glb', bytes: 300 * 1024 * 1024, claimedAt: 1_700_000_000_000 });
        expect(await index.scene(sha)).toEqual({ sha256: sha, format: 'glb', bytes: 300 * 1024 * 1024, claimedAt: 1_700_000_000_000 });
        await index.claimScene({ sha256: sha, format: 'glb', bytes: 300 * 1024 * 1024, claimedAt: 1_700_000_000_500 });
        expect((await index.scene(sha))!.claimedAt).toBe(1_700_000_000_500);

        expect(await index.insertShot(shotRecord('AAAAAAAAAAAAAAAA', 'b'.repeat(64)))).toBe('scene-missing');
        expect(await index.insertShot(shotRecord('AAAAAAAAAAAAAAAA', sha))).toBe('ok');
        expect(await index.insertShot(shotRecord('AAAAAAAAAAAAAAAA', null))).toBe('id-taken');
        expect(await index.insertShot(shotRecord('BBBBBBBBBBBBBBBB', null, 2000))).toBe('ok');
        expect(await index.shot('AAAAAAAAAAAAAAAA')).toEqual(shotRecord('AAAAAAAAAAAAAAAA', sha));
        expect(await index.shot('CCCCCCCCCCCCCCCC')).toBeUndefined();
        expect(await index.counts()).toEqual({ shots: 2, scenes: 1, sceneBytes: 300 * 1024 * 1024 });
      }));

    test('index: the added parts of a shot reference existing scenes, read back in order, keep their scenes from collection, and go with the shot', () =>
      withBackends(async ({ index }) => {
        const [base, first, second, missing] = ['4', '5', '6', '7'].map((c) => c.repeat(64)) as [string, string, string, string];
        for (const sha256 of [base, first, second]) await index.claimScene({ sha256, format: 'ply', bytes: 10, claimedAt: 10 });
        expect(await index.insertShot(shotRecord('PPPPPPPPPPPPPPPP', base, 1000, [second, missing]))).toBe('scene-missing');
        expect(await index.shot('PPPPPPPPPPPPPPPP')).toBeUndefined();
        expect(await index.insertShot(shotRecord('PPPPPPPPPPPPPPPP', null, 1000, [second, first]))).toBe('ok');
        expect(await index.shot('PPPPPPPPPPPPPPPP')).toEqual(shotRecord('PPPPPPPPPPPPPPPP', null, 1000, [second, first]));
        expect(await index.unusedScenes(100)).toEqual([base]);
        expect(await index.forgetScene(first, 100)).toBe(false);
        expect(await index.deleteShot('PPPPPPPPPPPPPPPP')).toBe(true);
        expect((await index.unusedScenes(100)).sort()).toEqual([base, first, second].sort());
        expect(await index.forgetScene(first, 100)).toBe(true);
      }));

    test('index: a scene is forgotten only when unused and claimed before the cut-off', () =>
      withBackends(async ({ index }) => {
        const [used, unused, fresh] = ['1', '2', '3'].map((c) => c.repeat(64)) as [string, string, string];
        for (const [sha256, claimedAt] of [[used, 10], [unused, 10], [fresh, 500]] as const) await index.claimScene({ sha256, format: 'gltf', bytes: 1, claimedAt });
        expect(await index.insertShot(shotRecord('AAAAAAAAAAAAAAAA', used))).toBe('ok');
        expect((await index.unusedScenes(100)).sort()).toEqual([unused]);
        expect(await index.forgetScene(used, 100)).toBe(false);
        expect(await index.forgetScene(fresh, 100)).toBe(false);
        expect(await index.forgetScene(unused, 100)).toBe(true);
        expect(await index.forgetScene(unused, 100)).toBe(false);
        expect(await index.deleteShot('AAAAAAAAAAAAAAAA')).toBe(true);
        expect(await index.deleteShot('AAAAAAAAAAAAAAAA')).toBe(false);
        expect(await index.forgetScene(used, 100)).toBe(true);
        expect(await index.counts()).toEqual({ shots: 0, scenes: 1, sceneBytes: 1 });
      }));

    test('index: lockScene runs tasks on one scene one at a time, other scenes alongside', () =>
      withBackends(async ({ index }) => {
        const events: string[] = [];
        const task = (name: string, ms: number) => async () => {
          events.push(`${name}+`);
          await new Promise((r) => setTimeout(r, ms));
          events.push(`${name}-`);
          return name;
        };
        const same = 'd'.repeat(64);
        const results = await Promise.all([index.lockScene(same, task('a', 150)), index.lockScene(same, task('b', 10)), index.lockScene('e'.repeat(64), task('c', 10))]);
        expect(results).toEqual(['a', 'b', 'c']);
        // Mutual exclusion (not an order): the two tasks on one scene never overlap.
        const sameKey = events.filter((e) => !e.startsWith('c')).join(' ');
        expect(['a+ a- b+ b-', 'b+ b- a+ a-']).toContain(sameKey);
        expect(events.indexOf('c-'), events.join(' ')).toBeLessThan(events.indexOf('a-'));
        await expect(index.lockScene(same, async () => Promise.reject(new Error('task failed')))).rejects.toThrow('task failed');
        expect(await index.lockScene(same, async () => 'free again')).toBe('free again');
      }));

    test('store: committed bytes come back whole; a discarded upload leaves nothing; one object per hash', () =>
      withBackends(async ({ blobs }) => {
        const small = sizedGlb(40_000, 1);
        // Larger than one multipart part on S3 stores.
        const large = sizedGlb(PART_BYTES * 2 + 12345, 2);
        const shaSmall = await store(blobs, small);
        const shaLarge = await store(blobs, large, 7);
        expect(await store(blobs, small)).toBe(shaSmall);
        const opened = (await blobs.open(shaLarge))!;
        expect(opened.size).toBe(large.length);
        expect(Buffer.compare(await readAll(opened.stream), large)).toBe(0);
        expect(Buffer.compare(await readAll((await blobs.open(shaSmall))!.stream), small)).toBe(0);
        expect(await blobs.open('f'.repeat(64))).toBeNull();

        const dropped = await blobs.begin();
        await dropped.write(sizedGlb(PART_BYTES + 10, 3));
        await dropped.discard();
        const listed = await blobs.list();
        expect(listed.map((b) => b.sha256).sort()).toEqual([shaSmall, shaLarge].sort());
        for (const b of listed) expect(Math.abs(b.modifiedAt - Date.now())).toBeLessThan(120_000);
        await blobs.remove(shaSmall);
        expect(await blobs.open(shaSmall)).toBeNull();
        expect((await blobs.list()).map((b) => b.sha256)).toEqual([shaLarge]);
        await blobs.ping();
      }));

    test('store: uploads never committed (a crash, a dropped client) are removed by discardStale, committed scenes never', () =>
      withBackends(async ({ blobs }) => {
        const kept = await store(blobs, sizedGlb(10_000, 4));
        const finished = await blobs.begin();
        await finished.write(sizedGlb(10_000, 5));
        await finished.finish();
        const unfinished = await blobs.begin();
        await unfinished.write(sizedGlb(PART_BYTES + 100, 6));
        expect(await blobs.discardStale(Date.now() - 60_000)).toBe(0);
        expect(await blobs.discardStale(Date.now() + 1000)).toBeGreaterThanOrEqual(1);
        expect(await blobs.discardStale(Date.now() + 1000)).toBe(0);
        expect((await blobs.list()).map((b) => b.sha256)).toEqual([kept]);
      }));

    test('service: publish, read, delete and collection over these backends; everything survives reopening', async () => {
      const fresh = await freshConfig(combo, services);
      try {
        let backends = await openBackends(fresh.config);
        let service = new ShotService(backends.blobs, backends.index, fresh.config.limits, 0);
        const scene = sizedGlb(PART_BYTES + 4096, 7);
        const sha = sha256Hex(scene);
        expect(await service.putScene(sha, [scene.subarray(0, 1000), scene.subarray(1000)], scene.length)).toEqual({ created: true, bytes: scene.length, format: 'glb' });
        expect((await service.putScene(sha, [scene], scene.length)).created).toBe(false);
        const doc = { ...testDocument(), scene: { kind: 'file', name: 'big.glb', sha256: sha } };
        const a = await service.publish(JSON.stringify(doc));
        const b = await service.publish(JSON.stringify(testDocument()));
        await backends.close();

        backends = await openBackends(fresh.config);
        service = new ShotService(backends.blobs, backends.index, fresh.config.limits, 0);
        expect((await service.shot(a.id))!.document).toEqual(doc);
        expect((await service.shot(a.id))!.scene).toEqual({ sha256: sha, format: 'glb', bytes: scene.length });
        expect(Buffer.compare(await readAll((await service.openScene(sha))!.stream), scene)).toBe(0);
        await service.deleteShot(a.id, a.deleteToken);
        expect(await service.shot(a.id)).toBeNull();
        expect(await service.openScene(sha)).toBeNull();
        expect(await backends.blobs.list()).toEqual([]);
        expect((await service.shot(b.id))!.document).toEqual(testDocument());
        expect(await backends.index.counts()).toEqual({ shots: 1, scenes: 0, sceneBytes: 0 });
        await backends.close();
      } finally {
        await fresh.dispose();
      }
    });
  });
});
