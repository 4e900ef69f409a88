/**
 * What the share API does, independent of HTTP: store a scene by its hash, publish a shot
 * (a validated document plus the scene it needs), read it back, delete it with its token,
 * and collect scenes no shot uses any more.
 *
 * Published shots are immutable: there is no update, only publish (a new id) and delete.
 * A scene uploaded but not (yet) used by a shot is kept for `sceneGraceMs` after its last
 * upload, so a publish in progress never loses its scene to collection.
 */
import { createHash } from 'node:crypto';
import { parseDocument, sceneFilesOf, scenePartsOf, type CameraDocument } from '../web/headless/model/document';
import { MAX_LISTED_ISSUES, summarizeIssues } from '../web/headless/model/parseText';
import { newDeleteToken, newShotId, tokenDigest, tokenMatches } from './ids';
import { Problem, formatOverLimit } from './problem';
import { SceneInspector, type SceneCheck, type SceneFormat } from './sceneCheck';
import { checkSplatScene, UploadEnds } from './splatCheck';
import type { SceneBlobs, ShotIndex } from './storage';

export interface ServiceLimits {
  maxSceneBytes: number;
  maxDocumentBytes: number;
}

export interface PublishedShot {
  id: string;
  createdAt: number;
  document: CameraDocument;
  scene: { sha256: string; format: SceneFormat; bytes: number } | null;
  /** The files added to the scene (`document.scene.parts`), in the same order. */
  parts: { sha256: string; format: SceneFormat; bytes: number }[];
}

/** A health check waits this long for each backend. */
const HEALTH_TIMEOUT_MS = 2000;

/** Attempts at a fresh random id before giving up (a clash of 96-bit ids does not happen in practice). */
const ID_ATTEMPTS = 4;

export class ShotService {
  constructor(
    readonly blobs: SceneBlobs,
    readonly index: ShotIndex,
    readonly limits: ServiceLimits,
    private readonly sceneGraceMs: number,
    private readonly now: () => number = Date.now,
  ) {}

  /** Whether the database and the scene store answer within HEALTH_TIMEOUT_MS: 'ok' or what went wrong. */
  async health(): Promise<{ database: string; store: string }> {
    const probe = async (ping: () => Promise<void>) => {
      let timer: NodeJS.Timeout | undefined;
      try {
        await Promise.race([ping(), new Promise((_, reject) => (timer = setTimeout(() => reject(new Error(`no answer within ${HEALTH_TIMEOUT_MS} ms`)), HEALTH_TIMEOUT_MS)))]);
        return 'ok';
      } catch {
        return 'unreachable';
      } finally {
        clearTimeout(timer);
      }
    };
    const [database, store] = await Promise.all([probe(() => this.index.ping()), probe(() => this.blobs.ping())]);
    return { database, store };
  }

  /** True when the server holds the scene (a publish may then skip uploading it). */
  async hasScene(sha256: string): Promise<boolean> {
    return (await this.index.scene(sha256)) !== undefined;
  }

  /**
   * Stores an upload as the scene `sha256`. The body is streamed to temporary storage while it
   * is hashed, counted and checked (sceneCheck.ts, in constant memory); it is refused when too
   * large, when its hash is not `sha256`, or when it is not a self-contained glTF 2.0 scene.
   * `created` is false when the scene was already stored (the upload is then discarded: one
   * copy per content, also when several servers receive it at once).
   */
  async putScene(sha256: string, body: AsyncIterable<Uint8Array> | Iterable<Uint8Array>, declaredBytes: number | undefined): Promise<{ created: boolean; bytes: number; format: SceneFormat }> {
    const max = this.limits.maxSceneBytes;
    if (declaredBytes !== undefined && declaredBytes > max) throw tooLarge(declaredBytes, max);
    const pending = await this.blobs.begin();
    let committed = false;
    try {
      const hash = createHash('sha256');
      const inspector = new SceneInspector();
      const ends = new UploadEnds();
      let size = 0;
      for await (const chunk of body) {
        size += chunk.length;
        if (size > max) throw tooLarge(undefined, max);
        hash.update(chunk);
        inspector.push(chunk);
        ends.push(chunk);
        await pending.write(chunk);
      }
      const digest = hash.digest('hex');
      if (digest !== sha256) {
        throw new Problem(400, 'hash-mismatch', `The uploaded bytes have SHA-256 ${digest}, not ${sha256} as the address says; the upload was damaged or the wrong file was sent.`);
      }
      let check: SceneCheck = inspector.finish(size);
      // Not glTF: a Gaussian-splat or point-cloud file? (checked on the upload's start and end)
      if (!check.ok && check.reason === 'not-gltf') check = (await checkSplatScene(ends.read, size)) ?? check;
      if (!check.ok) throw new Problem(check.reason === 'not-gltf' ? 415 : 422, 'invalid-scene', check.message);
      await pending.finish();
      return await this.index.lockScene(sha256, async () => {
        const existing = await this.index.scene(sha256);
        if (!existing) {
          await this.blobs.commit(pending, sha256);
          committed = true;
        }
        await this.index.claimScene({ sha256, format: check.format, bytes: size, claimedAt: this.now() });
        return { created: !existing, bytes: size, format: check.format };
      });
    } finally {
      if (!committed) await pending.discard().catch(() => undefined);
    }
  }

  /** The bytes of a stored scene, or null. */
  async openScene(sha256: string): Promise<{ size: number; format: SceneFormat; stream: NodeJS.ReadableStream } | null> {
    const record = await this.index.scene(sha256);
    if (!record) return null;
    const opened = await this.blobs.open(sha256);
    if (!opened) throw new Error(`The index lists scene ${sha256}, but its file is missing from the store.`);
    return { ...opened, format: record.format };
  }

  /**
   * Publishes a document (its JSON text, at most `maxDocumentBytes`), validated with the
   * editor's own rules (web/headless/model parseDocument). A document made for a scene file needs that
   * scene on the server first.
   */
  async publish(text: string): Promise<{ id: string; deleteToken: string; createdAt: number }> {
    let json: unknown;
    try {
      json = JSON.parse(text);
    } catch (error) {
      throw new Problem(400, 'invalid-json', `The document is not valid JSON: ${error instanceof Error ? error.message : String(error)}`);
    }
    const parsed = parseDocument(json);
    if (!parsed.ok) {
      // The editor's own presentation: the first MAX_LISTED_ISSUES named, the rest counted.
      const shown = parsed.issues.slice(0, MAX_LISTED_ISSUES);
      throw new Problem(422, 'invalid-document', `The camera document is not valid: ${summarizeIssues(parsed.issues, MAX_LISTED_ISSUES)}`, { issues: shown });
    }
    const document = parsed.document;
    const sceneSha256 = document.scene.kind === 'file' ? document.scene.sha256 : null;
    const partSha256s = scenePartsOf(document.scene).map((p) => p.sha256);
    const canonical = JSON.stringify(document);
    for (let attempt = 0; attempt < ID_ATTEMPTS; attempt++) {
      const id = newShotId();
      const deleteToken = newDeleteToken();
      const createdAt = this.now();
      const outcome = await this.index.insertShot({ id, document: canonical, sceneSha256, partSha256s, deleteTokenDigest: tokenDigest(deleteToken), createdAt });
      if (outcome === 'ok') return { id, deleteToken, createdAt };
      if (outcome === 'scene-missing') throw await this.missingScene(document);
    }
    throw new Error('Could not find a free shot id.');
  }

  /** The 409 naming the first of the document's scene files the server lacks (the scene file, then the added parts). */
  private async missingScene(document: CameraDocument): Promise<Problem> {
    for (const file of sceneFilesOf(document.scene)) {
      if (!(await this.index.scene(file.sha256))) return new Problem(409, 'scene-missing', `The scene "${file.name}" is not on the server; upload it first (PUT /api/scenes/${file.sha256}).`, { sha256: file.sha256 });
    }
    return new Problem(409, 'scene-missing', 'A scene file of the document was collected while it was published; upload it again.');
  }

  async shot(id: string): Promise<PublishedShot | null> {
    const record = await this.index.shot(id);
    if (!record) return null;
    const parsed = parseDocument(JSON.parse(record.document));
    if (!parsed.ok) throw new Error(`The stored document of shot ${id} no longer validates: ${parsed.issues[0]?.message ?? 'unknown problem'}`);
    const facts = async (sha256: string) => {
      const scene = await this.index.scene(sha256);
      return scene ? { sha256: scene.sha256, format: scene.format, bytes: scene.bytes } : null;
    };
    const scene = record.sceneSha256 === null ? null : await facts(record.sceneSha256);
    const parts = (await Promise.all(record.partSha256s.map(facts))).filter((p) => p !== null);
    return { id, createdAt: record.createdAt, document: parsed.document, scene, parts };
  }

  /** Deletes a shot when `token` is its delete token; its scene goes once no shot uses it. */
  async deleteShot(id: string, token: string | undefined): Promise<void> {
    const record = await this.index.shot(id);
    if (!record) throw unknownShot(id);
    if (!token) throw new Problem(401, 'token-required', 'Deleting a published shot needs its delete token (from the delete link the publisher got).', {}, { 'WWW-Authenticate': 'Bearer' });
    if (!tokenMatches(token, record.deleteTokenDigest)) throw new Problem(403, 'wrong-token', 'This delete token does not belong to this shot; nothing was deleted.');
    await this.index.deleteShot(id);
    for (const sha256 of [...(record.sceneSha256 ? [record.sceneSha256] : []), ...record.partSha256s]) await this.collectScene(sha256, this.now() - this.sceneGraceMs);
  }

  /**
   * Removes what nothing needs: scenes no shot uses (last uploaded before the grace period),
   * scene files without an index row (a crash between the file and its row), and stale
   * temporary uploads. Returns how many scenes and temporary files went.
   */
  async collect(): Promise<{ scenes: number; temporary: number }> {
    const before = this.now() - this.sceneGraceMs;
    let scenes = 0;
    for (const sha256 of await this.index.unusedScenes(before)) {
      if (await this.collectScene(sha256, before)) scenes++;
    }
    for (const blob of await this.blobs.list()) {
      if (blob.modifiedAt >= before) continue;
      const removed = await this.index.lockScene(blob.sha256, async () => {
        if (await this.index.scene(blob.sha256)) return false;
        await this.blobs.remove(blob.sha256);
        return true;
      });
      if (removed) scenes++;
    }
    return { scenes, temporary: await this.blobs.discardStale(before) };
  }

  private collectScene(sha256: string, before: number): Promise<boolean> {
    return this.index.lockScene(sha256, async () => {
      if (!(await this.index.forgetScene(sha256, before))) return false;
      await this.blobs.remove(sha256);
      return true;
    });
  }
}

export function unknownShot(id: string): Problem {
  return new Problem(404, 'unknown-shot', `There is no published shot "${id.slice(0, 40)}" on this server (the link is wrong, or the shot was deleted).`);
}

/** 413 for a scene of `bytes` (undefined: streamed without a length, found over `max` while reading). */
function tooLarge(bytes: number | undefined, max: number): Problem {
  const shown = formatOverLimit(bytes, max);
  return new Problem(413, 'scene-too-large', `The scene is ${shown.size}; this server accepts scenes up to ${shown.max} (its --max-upload).`, { maxBytes: max });
}
