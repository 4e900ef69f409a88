/**
 * Loading a published shot (`/s/<id>`): its document, validated again with web/headless/model's
 * parseDocument (a server is input too), and — when it was made for a scene file — that
 * file, downloaded and checked against the SHA-256 the document names. One function, shared
 * by the editor and the player view.
 */
import { parseDocument, type CameraDocument } from '../../headless/model/document';
import { sha256Hex } from '../render/sceneLoading/gltfScene';
import { fetchScene, fetchShot, ShareApiError, type Progress } from './shareClient';

export interface LoadedShot {
  id: string;
  createdAt: string;
  document: CameraDocument;
  /** The scene file the document refers to (`scene.kind === 'file'`), or null for sample scenes. */
  sceneFile: File | null;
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
  if (document.scene.kind !== 'file') return { id: shot.id, createdAt: shot.createdAt, document, sceneFile: null };
  const { name, sha256 } = document.scene;
  if (!shot.scene || shot.scene.sha256 !== sha256) throw new ShareApiError(`The server has no scene file for this shot ("${name}").`, 0, 'scene-missing');
  const bytes = await fetchScene(shot.scene.url, shot.scene.bytes, onSceneProgress);
  const actual = await sha256Hex(bytes);
  if (actual !== sha256) throw new ShareApiError(`The scene "${name}" arrived damaged (its SHA-256 is ${actual.slice(0, 12)}…, not ${sha256.slice(0, 12)}…).`, 0, 'bad-scene');
  // The scene opens through the same path as a file from disk, which goes by the extension.
  // The document's own name when it ends in the stored format's extension (scene.sha256 is what is checked).
  const fileName = /\.(glb|gltf|ply|spz|sog|pcd|ksplat|splat)$/i.test(name) ? name : `${name}.${shot.scene.format}`;
  return { id: shot.id, createdAt: shot.createdAt, document, sceneFile: new File([bytes], fileName, { type: shot.scene.format === 'glb' ? 'model/gltf-binary' : shot.scene.format === 'gltf' ? 'model/gltf+json' : 'application/octet-stream' }) };
}
