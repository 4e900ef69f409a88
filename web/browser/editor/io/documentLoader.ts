/**
 * Replacing the whole document with one that came from outside (an imported project JSON,
 * a share link): one undo entry (History.replace), the playhead at its start, and — when
 * asked — the viewport switched to the scene the document refers to.
 */

import { scenePartsOf, type CameraDocument, type ScenePart, type SceneRef } from '../../../headless/model/document';
import { asSentence } from '../../../headless/model/errors';
import type { Editor, StatusTone } from '../editor';
import type { SceneController } from '../sceneController';
import { loadSceneManifest, type SceneListing } from '../../render/sceneLoading/sceneCatalog';

/** True when both references name the same scene (a file by its content hash) with the same added parts. */
export function sameScene(a: SceneRef, b: SceneRef): boolean {
  const sameParts = () => scenePartsOf(a).map((p) => p.sha256).join() === scenePartsOf(b).map((p) => p.sha256).join();
  if (a.kind === 'sample' && b.kind === 'sample') return a.id === b.id && sameParts();
  if (a.kind === 'file' && b.kind === 'file') return a.sha256 === b.sha256 && sameParts();
  return a.kind === b.kind;
}

export class DocumentLoader {
  constructor(
    readonly editor: Editor,
    private readonly scenes: SceneController,
    private readonly listings: readonly SceneListing[],
  ) {}

  /** A scene's display name: the catalogue name of a sample, the file name of a file. */
  sceneName(scene: SceneRef): string {
    if (scene.kind === 'sample') return this.listings.find((s) => s.id === scene.id)?.name ?? scene.id;
    if (scene.kind === 'file') return `"${scene.name}"`;
    return 'no scene';
  }

  /** True when `scene` is a sample the catalogue offers. */
  isKnownSample(scene: SceneRef): boolean {
    return scene.kind === 'sample' && this.listings.some((s) => s.id === scene.id);
  }

  /**
   * The status after a replace: `text`, or — when the new document's path cannot be
   * computed (e.g. no valid camera between two keyframes) — `text` and why, as an error,
   * so the reason is not hidden behind the success message.
   */
  report(text: string, tone: StatusTone): void {
    const problem = this.editor.sampleError;
    if (problem) this.editor.setStatus(`${text} The path cannot be computed: ${asSentence(problem)}`, 'error');
    else this.editor.setStatus(text, tone);
  }

  /**
   * Replaces the document as one undoable step. With `showScene` the viewport then shows the
   * document's scene (a sample is built with its manifest's initial view; a file scene shows
   * when this page has the file, else the empty stage until the user opens it).
   */
  async replace(label: string, doc: CameraDocument, showScene: boolean): Promise<void> {
    const { editor } = this;
    const apply = () => {
      editor.history.replace(label, doc);
      editor.setState({ selectedId: null, playhead: doc.keyframes[0]?.time ?? 0 });
    };
    if (!showScene) return apply();
    await this.scenes.changing(async () => {
      apply();
      await this.showScene();
    });
  }

  /** Hands over the checked scene file a document names (a published shot's), so showScene can show it. */
  provideSceneFile(file: File, sha256: string): void {
    this.scenes.provideFile(file, sha256);
  }

  /** The files the current document's scene needs that are not on screen (SceneController.unshownFiles). */
  unshownSceneFiles(): ScenePart[] {
    return this.scenes.unshownFiles();
  }

  /** Shows the current document's scene in the viewport (see SceneController.showDocumentScene). */
  async showScene(): Promise<void> {
    const scene = this.editor.doc.scene;
    const manifest = scene.kind === 'sample' && this.isKnownSample(scene) ? await loadSceneManifest(scene.id).catch(() => null) : null;
    await this.scenes.showDocumentScene(manifest?.initialView ?? null);
  }
}
