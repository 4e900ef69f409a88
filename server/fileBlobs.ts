/**
 * Scene files on the local disk, addressed by SHA-256:
 *
 *   <data>/scenes/<first two hex digits>/<sha256>   committed scene files (never modified)
 *   <data>/tmp/<random>.part                        uploads in progress
 *
 * An upload is written to tmp/, fsynced, then renamed into scenes/ and the directory fsynced,
 * so a crash at any point leaves either no file or the whole file under its hash. Names are
 * built only from validated hex hashes and random ids, never from user input.
 */
import { randomBytes } from 'node:crypto';
import { createReadStream } from 'node:fs';
import { mkdir, open, readdir, rename, rm, stat, type FileHandle } from 'node:fs/promises';
import { join } from 'node:path';
import { SHA256_HEX_PATTERN } from './ids';
import type { PendingBlob, SceneBlobs } from './storage';

class PendingFile implements PendingBlob {
  private written = 0;
  private closed = false;

  constructor(
    readonly path: string,
    private readonly handle: FileHandle,
  ) {}

  async write(chunk: Uint8Array): Promise<void> {
    let done = 0;
    while (done < chunk.length) {
      const { bytesWritten } = await this.handle.write(chunk, done, chunk.length - done, this.written + done);
      done += bytesWritten;
    }
    this.written += chunk.length;
  }

  async finish(): Promise<void> {
    await this.handle.sync();
  }

  async close(): Promise<void> {
    if (this.closed) return;
    this.closed = true;
    await this.handle.close();
  }

  async discard(): Promise<void> {
    await this.close();
    await rm(this.path, { force: true });
  }
}

/** fsyncs a directory so a rename or unlink in it survives a crash. */
async function syncDirectory(path: string): Promise<void> {
  const dir = await open(path, 'r');
  try {
    await dir.sync();
  } finally {
    await dir.close();
  }
}

export class FileSceneBlobs implements SceneBlobs {
  private readonly scenesDir: string;
  private readonly tmpDir: string;

  private constructor(dataDir: string) {
    this.scenesDir = join(dataDir, 'scenes');
    this.tmpDir = join(dataDir, 'tmp');
  }

  static async create(dataDir: string): Promise<FileSceneBlobs> {
    const blobs = new FileSceneBlobs(dataDir);
    await mkdir(blobs.scenesDir, { recursive: true });
    await mkdir(blobs.tmpDir, { recursive: true });
    return blobs;
  }

  private pathOf(sha256: string): string {
    if (!SHA256_HEX_PATTERN.test(sha256)) throw new Error(`not a SHA-256 hex digest: ${sha256.slice(0, 80)}`);
    return join(this.scenesDir, sha256.slice(0, 2), sha256);
  }

  async begin(): Promise<PendingBlob> {
    const path = join(this.tmpDir, `${randomBytes(12).toString('hex')}.part`);
    return new PendingFile(path, await open(path, 'wx'));
  }

  async commit(pending: PendingBlob, sha256: string): Promise<void> {
    if (!(pending instanceof PendingFile)) throw new Error('FileSceneBlobs.commit: not one of this store’s uploads');
    const target = this.pathOf(sha256);
    const dir = join(this.scenesDir, sha256.slice(0, 2));
    await pending.finish();
    await pending.close();
    await mkdir(dir, { recursive: true });
    await rename(pending.path, target);
    await syncDirectory(dir);
  }

  async open(sha256: string): Promise<{ size: number; stream: NodeJS.ReadableStream } | null> {
    const path = this.pathOf(sha256);
    try {
      const { size } = await stat(path);
      return { size, stream: createReadStream(path) };
    } catch (error) {
      if ((error as NodeJS.ErrnoException).code === 'ENOENT') return null;
      throw error;
    }
  }

  async remove(sha256: string): Promise<void> {
    const path = this.pathOf(sha256);
    await rm(path, { force: true });
    await syncDirectory(join(this.scenesDir, sha256.slice(0, 2)));
  }

  async list(): Promise<{ sha256: string; modifiedAt: number }[]> {
    const out: { sha256: string; modifiedAt: number }[] = [];
    for (const prefix of await readdir(this.scenesDir)) {
      if (!/^[0-9a-f]{2}$/.test(prefix)) continue;
      for (const name of await readdir(join(this.scenesDir, prefix))) {
        if (!SHA256_HEX_PATTERN.test(name) || !name.startsWith(prefix)) continue;
        const { mtimeMs } = await stat(join(this.scenesDir, prefix, name));
        out.push({ sha256: name, modifiedAt: mtimeMs });
      }
    }
    return out;
  }

  async discardStale(before: number): Promise<number> {
    let removed = 0;
    for (const name of await readdir(this.tmpDir)) {
      const path = join(this.tmpDir, name);
      const { mtimeMs } = await stat(path).catch(() => ({ mtimeMs: Infinity }));
      if (mtimeMs < before) {
        await rm(path, { force: true });
        removed++;
      }
    }
    return removed;
  }

  async ping(): Promise<void> {
    await stat(this.scenesDir);
  }

  async close(): Promise<void> {}
}
