/**
 * Scenes made of several files: a sample or a file scene plus the parts added with Add to
 * scene… (`scene.parts`, schema.ts), all in one world. Pure functions on the document; the
 * one place that sets the version a document is written in.
 */
import { DOCUMENT_VERSION, type CameraDocument, type ScenePart, type SceneRef } from './schema';

/** The parts added to `scene` (empty for none, and for `{ kind: 'none' }`). */
export function scenePartsOf(scene: SceneRef): readonly ScenePart[] {
  return scene.kind === 'none' ? [] : (scene.parts ?? []);
}

/** `scene` with `parts` instead of its own (the member left out when there are none). */
export function withSceneParts(scene: SceneRef, parts: readonly ScenePart[]): SceneRef {
  if (scene.kind === 'none') return scene;
  const { parts: _old, ...base } = scene;
  return parts.length === 0 ? base : { ...base, parts: parts.map((p) => ({ name: p.name, sha256: p.sha256 })) };
}

/** `doc` with `scene` as its scene. */
export function withScene(doc: CameraDocument, scene: SceneRef): CameraDocument {
  return { ...doc, scene, version: DOCUMENT_VERSION };
}

/** The document as it is written (JSON export, autosave, share links, Publish): at the current version. */
export function savedDocument(doc: CameraDocument): CameraDocument {
  return doc.version === DOCUMENT_VERSION ? doc : { ...doc, version: DOCUMENT_VERSION };
}

/** Every file the scene needs, the scene file first, then the parts in the order added. */
export function sceneFilesOf(scene: SceneRef): ScenePart[] {
  const base = scene.kind === 'file' ? [{ name: scene.name, sha256: scene.sha256 }] : [];
  return [...base, ...scenePartsOf(scene).map((p) => ({ name: p.name, sha256: p.sha256 }))];
}

/** True when the scene already holds the file with this SHA-256 (as its file or as a part). */
export function sceneHoldsFile(scene: SceneRef, sha256: string): boolean {
  return sceneFilesOf(scene).some((f) => f.sha256 === sha256);
}
