/**
 * Scene files in an S3-compatible object store (AWS S3, SeaweedFS, MinIO, Ceph, …) through
 * the AWS SDK v3 S3 client, for several share servers at once:
 *
 *   <prefix>scenes/<sha256>   committed scenes (never modified)
 *   <prefix>tmp/<random>      uploads being checked, before their commit
 *
 * An upload streams to a temporary key (one PutObject when small, otherwise a multipart
 * upload of PART_BYTES parts, so a server holds at most one part per upload in memory). Only
 * after the whole file has arrived, matched its hash and passed the content check is it
 * copied to `scenes/<sha256>` (CopyObject: the object appears whole or not at all) and the
 * temporary key deleted. A server killed mid-upload leaves an unfinished multipart upload or a
 * temporary key, never a scene object; {@link S3SceneBlobs.discardStale} removes those after
 * the grace period (other servers' uploads in progress look the same, so not sooner).
 *
 * Credentials: the SDK's default chain (AWS_ACCESS_KEY_ID / AWS_SECRET_ACCESS_KEY, profiles,
 * instance roles). A store that cannot be reached gives a 503 with Retry-After.
 */
import {
  AbortMultipartUploadCommand,
  CompleteMultipartUploadCommand,
  CopyObjectCommand,
  CreateMultipartUploadCommand,
  DeleteObjectCommand,
  GetObjectCommand,
  HeadBucketCommand,
  ListMultipartUploadsCommand,
  ListObjectsV2Command,
  PutObjectCommand,
  S3Client,
  UploadPartCommand,
} from '@aws-sdk/client-s3';
import { randomBytes } from 'node:crypto';
import type { S3Location } from './backendUrls';
import { SHA256_HEX_PATTERN } from './ids';
import { unavailable } from './problem';
import type { PendingBlob, SceneBlobs } from './storage';

/** Multipart part size: S3's minimum (5 MiB), so an upload holds at most this much in memory. */
export const PART_BYTES = 5 * 1024 * 1024;
/** A request that gets no connection this fast counts as the store being unreachable. */
const CONNECT_TIMEOUT_MS = 3000;
/** A request idle this long is dropped. */
const REQUEST_TIMEOUT_MS = 60_000;

const UNAVAILABLE_ERRNO = new Set(['ECONNREFUSED', 'ECONNRESET', 'EPIPE', 'ETIMEDOUT', 'ENOTFOUND', 'EAI_AGAIN', 'EHOSTUNREACH', 'ENETUNREACH']);

/** True when `error` means the store could not be reached or failed on its side (not a refusal of this request). */
export function isStoreUnavailable(error: unknown): boolean {
  const e = error as { code?: string; name?: string; $metadata?: { httpStatusCode?: number } };
  if (e.code && UNAVAILABLE_ERRNO.has(e.code)) return true;
  if (e.name === 'TimeoutError' || e.name === 'RequestTimeout') return true;
  const status = e.$metadata?.httpStatusCode;
  return status === undefined ? e.name !== 'NoSuchKey' : status >= 500;
}

function isNotFound(error: unknown): boolean {
  const e = error as { name?: string; $metadata?: { httpStatusCode?: number } };
  return e.name === 'NoSuchKey' || e.name === 'NotFound' || e.$metadata?.httpStatusCode === 404;
}

type Send = S3Client['send'];

class PendingObject implements PendingBlob {
  private chunks: Uint8Array[] = [];
  private buffered = 0;
  private uploadId: string | null = null;
  private readonly parts: { ETag: string; PartNumber: number }[] = [];
  private state: 'writing' | 'finished' | 'gone' = 'writing';

  constructor(
    private readonly store: S3SceneBlobs,
    readonly key: string,
  ) {}

  async write(chunk: Uint8Array): Promise<void> {
    this.chunks.push(chunk);
    this.buffered += chunk.length;
    if (this.buffered >= PART_BYTES) await this.uploadPart();
  }

  private take(): Buffer {
    const body = Buffer.concat(this.chunks);
    this.chunks = [];
    this.buffered = 0;
    return body;
  }

  private async uploadPart(): Promise<void> {
    const { bucket } = this.store;
    this.uploadId ??= (await this.store.send(new CreateMultipartUploadCommand({ Bucket: bucket, Key: this.key, ContentType: 'application/octet-stream' }))).UploadId!;
    const PartNumber = this.parts.length + 1;
    const { ETag } = await this.store.send(new UploadPartCommand({ Bucket: bucket, Key: this.key, UploadId: this.uploadId, PartNumber, Body: this.take() }));
    this.parts.push({ ETag: ETag!, PartNumber });
  }

  async finish(): Promise<void> {
    if (this.state !== 'writing') return;
    const { bucket } = this.store;
    if (this.uploadId === null) {
      await this.store.send(new PutObjectCommand({ Bucket: bucket, Key: this.key, Body: this.take(), ContentType: 'application/octet-stream' }));
    } else {
      if (this.buffered > 0) await this.uploadPart();
      await this.store.send(new CompleteMultipartUploadCommand({ Bucket: bucket, Key: this.key, UploadId: this.uploadId, MultipartUpload: { Parts: this.parts } }));
    }
    this.state = 'finished';
  }

  /** Marks the temporary object as moved (after the commit deleted it). */
  gone(): void {
    this.state = 'gone';
  }

  async discard(): Promise<void> {
    const { bucket } = this.store;
    const state = this.state;
    this.state = 'gone';
    this.chunks = [];
    if (state === 'writing' && this.uploadId !== null) await this.store.send(new AbortMultipartUploadCommand({ Bucket: bucket, Key: this.key, UploadId: this.uploadId }));
    if (state === 'finished') await this.store.send(new DeleteObjectCommand({ Bucket: bucket, Key: this.key }));
  }
}

export class S3SceneBlobs implements SceneBlobs {
  readonly bucket: string;
  private readonly prefix: string;

  private constructor(
    private readonly client: S3Client,
    location: S3Location,
  ) {
    this.bucket = location.bucket;
    this.prefix = location.prefix;
  }

  /** A client for `location`; checks that the bucket answers. Throws a sentence when it does not. */
  static async connect(location: S3Location): Promise<S3SceneBlobs> {
    const client = new S3Client({
      region: location.region,
      endpoint: location.endpoint,
      // S3-compatible stores are addressed as endpoint/bucket/key.
      forcePathStyle: location.endpoint !== undefined,
      maxAttempts: 3,
      requestHandler: { connectionTimeout: CONNECT_TIMEOUT_MS, requestTimeout: REQUEST_TIMEOUT_MS },
      // Checksums only where S3 requires them: not every S3-compatible store knows the newer ones.
      requestChecksumCalculation: 'WHEN_REQUIRED',
      responseChecksumValidation: 'WHEN_REQUIRED',
    });
    const blobs = new S3SceneBlobs(client, location);
    try {
      await client.send(new HeadBucketCommand({ Bucket: location.bucket }));
    } catch (error) {
      client.destroy();
      const status = (error as { $metadata?: { httpStatusCode?: number } }).$metadata?.httpStatusCode;
      const where = `s3://${location.bucket}${location.endpoint ? ` at ${location.endpoint}` : ''}`;
      if (status === 404) throw new Error(`the bucket ${where} does not exist; create it first.`);
      if (status === 403) throw new Error(`access to ${where} is denied; check AWS_ACCESS_KEY_ID and AWS_SECRET_ACCESS_KEY.`);
      throw new Error(`cannot reach the scene store ${where}: ${error instanceof Error ? error.message || error.name : String(error)}`);
    }
    return blobs;
  }

  /** Sends a command; an unreachable store becomes a 503. */
  readonly send: Send = (async (command: Parameters<Send>[0]) => {
    try {
      return await this.client.send(command);
    } catch (error) {
      if (isStoreUnavailable(error)) throw unavailable('store', error);
      throw error;
    }
  }) as Send;

  private sceneKey(sha256: string): string {
    if (!SHA256_HEX_PATTERN.test(sha256)) throw new Error(`not a SHA-256 hex digest: ${sha256.slice(0, 80)}`);
    return `${this.prefix}scenes/${sha256}`;
  }

  async begin(): Promise<PendingBlob> {
    return new PendingObject(this, `${this.prefix}tmp/${randomBytes(12).toString('hex')}`);
  }

  async commit(pending: PendingBlob, sha256: string): Promise<void> {
    if (!(pending instanceof PendingObject)) throw new Error('S3SceneBlobs.commit: not one of this store’s uploads');
    await pending.finish();
    await this.send(new CopyObjectCommand({ Bucket: this.bucket, Key: this.sceneKey(sha256), CopySource: encodeURI(`${this.bucket}/${pending.key}`), ContentType: 'application/octet-stream', MetadataDirective: 'REPLACE' }));
    pending.gone();
    // The scene is committed; a temporary key left by a failed delete goes with discardStale.
    await this.send(new DeleteObjectCommand({ Bucket: this.bucket, Key: pending.key })).catch(() => undefined);
  }

  async open(sha256: string): Promise<{ size: number; stream: NodeJS.ReadableStream } | null> {
    try {
      const object = await this.send(new GetObjectCommand({ Bucket: this.bucket, Key: this.sceneKey(sha256) }));
      return { size: object.ContentLength ?? 0, stream: object.Body as NodeJS.ReadableStream };
    } catch (error) {
      if (isNotFound(error)) return null;
      throw error;
    }
  }

  async remove(sha256: string): Promise<void> {
    await this.send(new DeleteObjectCommand({ Bucket: this.bucket, Key: this.sceneKey(sha256) }));
  }

  /** Every object under `prefix`, with its modification time. */
  private async listKeys(prefix: string): Promise<{ key: string; modifiedAt: number }[]> {
    const out: { key: string; modifiedAt: number }[] = [];
    let token: string | undefined;
    do {
      const page = await this.send(new ListObjectsV2Command({ Bucket: this.bucket, Prefix: prefix, ContinuationToken: token }));
      for (const o of page.Contents ?? []) if (o.Key) out.push({ key: o.Key, modifiedAt: o.LastModified?.getTime() ?? 0 });
      token = page.IsTruncated ? page.NextContinuationToken : undefined;
    } while (token);
    return out;
  }

  async list(): Promise<{ sha256: string; modifiedAt: number }[]> {
    const prefix = `${this.prefix}scenes/`;
    return (await this.listKeys(prefix)).map((o) => ({ sha256: o.key.slice(prefix.length), modifiedAt: o.modifiedAt })).filter((o) => SHA256_HEX_PATTERN.test(o.sha256));
  }

  async discardStale(before: number): Promise<number> {
    const prefix = `${this.prefix}tmp/`;
    let removed = 0;
    for (const o of await this.listKeys(prefix)) {
      if (o.modifiedAt >= before) continue;
      await this.send(new DeleteObjectCommand({ Bucket: this.bucket, Key: o.key }));
      removed++;
    }
    let keyMarker: string | undefined;
    let uploadIdMarker: string | undefined;
    do {
      const page = await this.send(new ListMultipartUploadsCommand({ Bucket: this.bucket, Prefix: prefix, KeyMarker: keyMarker, UploadIdMarker: uploadIdMarker }));
      for (const u of page.Uploads ?? []) {
        if (!u.Key || !u.UploadId || (u.Initiated?.getTime() ?? 0) >= before) continue;
        await this.send(new AbortMultipartUploadCommand({ Bucket: this.bucket, Key: u.Key, UploadId: u.UploadId }));
        removed++;
      }
      [keyMarker, uploadIdMarker] = page.IsTruncated ? [page.NextKeyMarker, page.NextUploadIdMarker] : [undefined, undefined];
    } while (keyMarker);
    return removed;
  }

  async ping(): Promise<void> {
    await this.send(new HeadBucketCommand({ Bucket: this.bucket }));
  }

  async close(): Promise<void> {
    this.client.destroy();
  }
}
