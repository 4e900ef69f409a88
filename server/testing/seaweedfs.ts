/**
 * A real S3 store for the tests: SeaweedFS (`weed server -s3`, Apache-2.0) in a temporary
 * directory, master, volume, filer and S3 gateway on free ports of 127.0.0.1 (each with its
 * gRPC port at +10000), one identity with the test credentials, one bucket. The binary is the
 * pinned version (.ci/seaweedfs-version) that .ci/run builds into
 * /var/cache/optflowcam/seaweedfs-<version>/weed, or `weed` on PATH, or OPTFLOWCAM_WEED.
 * Without it the tests skip with what to install (CI=true: they fail).
 */
import { CreateBucketCommand, HeadBucketCommand, S3Client } from '@aws-sdk/client-s3';
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { delimiter, join } from 'node:path';
import type { S3Location } from '../backendUrls';
import { REPO_ROOT, freePorts, waitFor } from './ports';

/** The pinned version, read from .ci/seaweedfs-version (which .ci/run builds). */
export const SEAWEEDFS_VERSION = readFileSync(join(REPO_ROOT, '.ci', 'seaweedfs-version'), 'utf8').trim();
export const SEAWEEDFS_INSTALL_HINT = `SeaweedFS is not installed (its weed binary: .ci/run builds it into /var/cache/optflowcam/seaweedfs-${SEAWEEDFS_VERSION}/weed; or put weed on PATH, or set OPTFLOWCAM_WEED)`;

/** The credentials of the store's one identity (set as AWS_ACCESS_KEY_ID / AWS_SECRET_ACCESS_KEY for the servers). */
export const TEST_S3_CREDENTIALS = { accessKeyId: 'optflowcam-test', secretAccessKey: 'optflowcam-test-secret' };
export const TEST_S3_ENV = { AWS_ACCESS_KEY_ID: TEST_S3_CREDENTIALS.accessKeyId, AWS_SECRET_ACCESS_KEY: TEST_S3_CREDENTIALS.secretAccessKey };

/** The weed binary, or null. */
export function weedBinary(): string | null {
  const candidates = [process.env.OPTFLOWCAM_WEED, `/var/cache/optflowcam/seaweedfs-${SEAWEEDFS_VERSION}/weed`, ...(process.env.PATH ?? '').split(delimiter).map((dir) => join(dir, 'weed'))];
  return candidates.find((path): path is string => !!path && existsSync(path)) ?? null;
}

export interface TestSeaweed {
  /** The bucket as the share server takes it. */
  location: S3Location;
  /** The same as an `s3://` URL (--blobs). */
  url: string;
  /** A client with the test credentials (to look into the bucket). */
  client: S3Client;
  /** Stops the whole store (SIGTERM; data kept). */
  stop(): Promise<void>;
  /** Starts it again on the same ports and data. */
  start(): Promise<void>;
  dispose(): Promise<void>;
}

export async function startSeaweed(bucket = 'optflowcam-test'): Promise<TestSeaweed> {
  const weed = weedBinary();
  if (!weed) throw new Error(SEAWEEDFS_INSTALL_HINT);
  const dir = mkdtempSync(join(tmpdir(), 'optflowcam-seaweed-'));
  const config = join(dir, 'identities.json');
  writeFileSync(config, JSON.stringify({ identities: [{ name: 'optflowcam', credentials: [{ accessKey: TEST_S3_CREDENTIALS.accessKeyId, secretKey: TEST_S3_CREDENTIALS.secretAccessKey }], actions: ['Admin', 'Read', 'List', 'Tagging', 'Write'] }] }));
  const [master, volume, filer, s3] = (await freePorts(4, true)) as [number, number, number, number];
  const args = [
    'server',
    `-dir=${dir}`,
    '-ip=127.0.0.1',
    '-ip.bind=127.0.0.1',
    `-master.port=${master}`,
    `-master.port.grpc=${master + 10000}`,
    '-master.volumeSizeLimitMB=64',
    `-volume.port=${volume}`,
    `-volume.port.grpc=${volume + 10000}`,
    '-volume.max=16',
    '-filer',
    `-filer.port=${filer}`,
    `-filer.port.grpc=${filer + 10000}`,
    '-s3',
    `-s3.port=${s3}`,
    `-s3.port.grpc=${s3 + 10000}`,
    `-s3.config=${config}`,
    // Its Iceberg and Lance catalog servers would take fixed ports (8181, 9101).
    '-s3.port.iceberg=0',
    '-s3.port.lance=0',
  ];
  const endpoint = `http://127.0.0.1:${s3}`;
  const client = new S3Client({ region: 'us-east-1', endpoint, forcePathStyle: true, credentials: TEST_S3_CREDENTIALS, maxAttempts: 1 });
  let child: ChildProcess | null = null;
  let output = '';
  const start = async () => {
    const started = spawn(weed, args, { stdio: ['ignore', 'pipe', 'pipe'] });
    child = started;
    const keep = (b: Buffer) => (output = (output + b.toString()).slice(-20_000));
    started.stdout!.on('data', keep);
    started.stderr!.on('data', keep);
    await waitFor(`SeaweedFS S3 at ${endpoint}`, async () => {
      if (started.exitCode !== null) throw new Error(`weed exited (${started.exitCode}):\n${output}`);
      try {
        await client.send(new HeadBucketCommand({ Bucket: bucket }));
        return true;
      } catch (error) {
        if ((error as { $metadata?: { httpStatusCode?: number } }).$metadata?.httpStatusCode !== 404) return false;
        await client.send(new CreateBucketCommand({ Bucket: bucket }));
        return true;
      }
    }, 120_000).catch((error: Error) => {
      throw new Error(`${error.message}\n${output.slice(-4000)}`);
    });
  };
  const stop = async () => {
    const running = child;
    child = null;
    if (!running || running.exitCode !== null) return;
    const exited = new Promise((r) => running.once('exit', r));
    running.kill('SIGTERM');
    const timer = setTimeout(() => running.kill('SIGKILL'), 10_000);
    await exited;
    clearTimeout(timer);
  };
  await start();
  return {
    location: { bucket, prefix: '', endpoint, region: 'us-east-1' },
    url: `s3://${bucket}?endpoint=${encodeURIComponent(endpoint)}&region=us-east-1`,
    client,
    stop,
    start,
    dispose: async () => {
      await stop();
      client.destroy();
      rmSync(dir, { recursive: true, force: true });
    },
  };
}
