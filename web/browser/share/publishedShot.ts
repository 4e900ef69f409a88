/**
 * Loading a published shot (`/s/<id>`): its document, validated again with web/headless/model's
 * parseDocument (a server is input too), and — when it was made for a scene file — that
 * file, and every file added to its scene (`scene.parts`), downloaded and checked against the
 * SHA-256 the document names. One function, shared by the editor and the player view.
 */
import { scenePartsOf, type ScenePart, parseDocument, type CameraDocument } from '../../headless/model/document';
import type { ShotResponse } from '../../headless/publish/shareServerApi';
import { sha256Hex } from '../render/sceneLoading/gltfScene';
import { fetchScene, fetchShot, ShareApiError, type Progress } from './shareClient';

export interface LoadedShot {
  id: string;
  createdAt: string;
  document: CameraDocument;
  /** The scene file the document refers to (`scene.kind === 'file'`), or null for sample scenes. */
  sceneFile: File | null;
  /** The files added to the scene, in the document's order (checked like the scene file). */
  partFiles: { file: File; sha256: string }[];
}

/** The id in a shot link's path (`/s/<id>`), or null when the page is not one. */
export function shotIdFromPath(pathname: string): string | null {
  const match = /^\/s\/([A-Za-z0-9_-]{1,64})\/?$/.exec(pathname);
  return match ? match[1]! : null;
}

/** Fetches shot `id`; `onSceneProgress` reports the scene download. Rejects with a ShareApiError. */
export async function loadPublishedShot(id: string, onSceneProgress: Progress = () => undefined): Promise<LoadedShot> {
  const shot = await fetchShot(id);
  const parsed = parseDocument(shot.document);
  if (!parsed.ok) {
    const first = parsed.issues[0];
    throw new ShareApiError(`The published shot's document is not valid here (${first ? `${first.path}: ${first.message}` : 'unknown problem'}); it may come from a newer editor.`, 0, 'invalid-document');
  }
  const document = parsed.document;
  const parts = scenePartsOf(document.scene);
  const total = [shot.scene?.bytes ?? 0, ...(shot.parts ?? []).map((p) => p.bytes)].reduce((a, b) => a + b, 0);
  let before = 0;
  const progress: Progress = (done) => onSceneProgress(before + done, total);
  let sceneFile: File | null = null;
  if (document.scene.kind === 'file') {
    sceneFile = await download(document.scene, shot.scene, progress);
    before += shot.scene!.bytes;
  }
  const partFiles: LoadedShot['partFiles'] = [];
  for (const part of parts) {
    const stored = (shot.parts ?? []).find((p) => p.sha256 === part.sha256) ?? null;
    partFiles.push({ file: await download(part, stored, progress), sha256: part.sha256 });
    before += stored!.bytes;
  }
  return { id: shot.id, createdAt: shot.createdAt, document, sceneFile, partFiles };
}

/** One scene file of a shot, downloaded and checked against the SHA-256 the document names. */
async function download(want: ScenePart, stored: ShotResponse['scene'], onProgress: Progress): Promise<File> {
  const { name, sha256 } = want;
  if (!stored || stored.sha256 !== sha256) throw new ShareApiError(`The server has no scene file for this shot ("${name}").`, 0, 'scene-missing');
  const bytes = await fetchScene(stored.url, stored.bytes, onProgress);
  const actual = await sha256Hex(bytes);
  if (actual !== sha256) throw new ShareApiError(`The scene "${name}" arrived damaged (its SHA-256 is ${actual.slice(0, 12)}…, not ${sha256.slice(0, 12)}…).`, 0, 'bad-scene');
  // The scene opens through the same path as a file from disk, which goes by the extension.
  // The document's own name when it ends in the stored format's extension (sha256 is what is checked).
  const fileName = /\.(glb|gltf|ply|spz|sog|pcd|ksplat|splat)$/i.test(name) ? name : `${name}.${stored.format}`;
  return new File([bytes], fileName, { type: stored.format === 'glb' ? 'model/gltf-binary' : stored.format === 'gltf' ? 'model/gltf+json' : 'application/octet-stream' });
}
