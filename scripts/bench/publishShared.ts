/**
 * The share server on PostgreSQL + an S3 store (SeaweedFS), both real and on loopback, as
 * several servers run it (issue 22). Bundled and run by scripts/bench.mjs; prints one JSON
 * object (empty, with a note on stderr, when PostgreSQL or SeaweedFS is not installed).
 *
 * - publish_roundtrip_5mb_pg_s3 (ms): the round trip of publish.ts (a new 5 MB scene: HEAD,
 *   PUT, POST, GET, download) against one in-process server on PostgreSQL + S3, to set next
 *   to publish_roundtrip_5mb (SQLite + files).
 * - publish_throughput_2servers (publishes/s) with _p50/_p99 (ms): 20 concurrent clients
 *   publishing camera documents (POST /api/shots, a sample scene: no upload) over two server
 *   processes on the same database and store, alternating between them, for PUBLISHES in all
 *   after WARMUP_PUBLISHES.
 */
import { randomBytes } from 'node:crypto';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { testDocument } from '../../web/headless/model/testing';
import { defaultConfig } from '../../server/config';
import { startShareServer } from '../../server/server';
import { HAS_POSTGRES, HAS_SEAWEEDFS, freshDatabase, startSharedServices } from '../../server/testing/backends';
import { freePorts } from '../../server/testing/ports';
import { POSTGRES_INSTALL_HINT } from '../../server/testing/postgres';
import { SEAWEEDFS_INSTALL_HINT, TEST_S3_ENV } from '../../server/testing/seaweedfs';
import { spawnServer } from '../../server/testing/serverProcess';
import { medianRoundTrip, percentile } from './publishRoundTrip';

const CLIENTS = 20;
const PUBLISHES = 2000;
const WARMUP_PUBLISHES = 200;

if (!HAS_POSTGRES || !HAS_SEAWEEDFS) {
  console.error(`bench: publish on PostgreSQL + S3 skipped: ${[!HAS_POSTGRES && POSTGRES_INSTALL_HINT, !HAS_SEAWEEDFS && SEAWEEDFS_INSTALL_HINT].filter(Boolean).join('; ')}`);
  console.log('{}');
  process.exit(0);
}

const services = await startSharedServices([{ index: 'postgres', blobs: 's3' }]);
const dataRoot = mkdtempSync(join(tmpdir(), 'optflowcam-bench-shared-'));
try {
  const results: Record<string, number> = {};
  const config = { ...defaultConfig(dataRoot), dataDir: join(dataRoot, 'data'), staticDir: null, port: 0 };
  config.database = await freshDatabase(services.pg!);
  config.blobs = { ...services.s3!.location, prefix: `bench-${randomBytes(4).toString('hex')}/` };
  config.limits = { ...config.limits, publish: { burst: 1000, perHour: 1000 }, upload: { burst: 1000, perHour: 1000 } };
  const single = await startShareServer(config);
  try {
    results.publish_roundtrip_5mb_pg_s3 = await medianRoundTrip(single.url, 1000);
  } finally {
    await single.close();
  }

  const database = await freshDatabase(services.pg!);
  const blobs = `s3://${services.s3!.location.bucket}/bench-${randomBytes(4).toString('hex')}?endpoint=${encodeURIComponent(services.s3!.location.endpoint!)}`;
  const ports = await freePorts(2);
  const args = ['--trust-proxy', '--database', database, '--blobs', blobs, '--data', join(dataRoot, 'unused')];
  const servers = [await spawnServer(ports[0]!, args, TEST_S3_ENV)];
  servers.push(await spawnServer(ports[1]!, args, TEST_S3_ENV));
  try {
    const body = JSON.stringify(testDocument());
    let next = 0;
    const latencies: number[] = [];
    const client = async (c: number, total: number, record: boolean) => {
      for (;;) {
        const i = next++;
        if (i >= total) return;
        const server = servers[i % 2]!;
        const t0 = performance.now();
        // Each publish from an address of its own (behind the trusted hop): the per-client limits stay out of the way.
        const response = await fetch(`${server.url}/api/shots`, { method: 'POST', body, headers: { 'Content-Type': 'application/json', 'X-Forwarded-For': `10.${c}.${i >> 8 & 255}.${i & 255}` } });
        await response.arrayBuffer();
        if (response.status !== 201) throw new Error(`publish ${i}: ${response.status}`);
        if (record) latencies.push(performance.now() - t0);
      }
    };
    await Promise.all(Array.from({ length: CLIENTS }, (_, c) => client(c, WARMUP_PUBLISHES, false)));
    next = 0;
    const t0 = performance.now();
    await Promise.all(Array.from({ length: CLIENTS }, (_, c) => client(c, PUBLISHES, true)));
    const seconds = (performance.now() - t0) / 1000;
    results.publish_throughput_2servers = PUBLISHES / seconds;
    results.publish_throughput_2servers_p50 = percentile(latencies, 0.5);
    results.publish_throughput_2servers_p99 = percentile(latencies, 0.99);
  } finally {
    await Promise.all(servers.map((s) => s.stop()));
  }
  console.log(JSON.stringify(results));
} finally {
  await services.dispose();
  rmSync(dataRoot, { recursive: true, force: true });
}
