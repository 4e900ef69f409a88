/**
 * Add to scene…: files added to the open scene, in its world coordinates, and the parts on
 * screen kept in step with the document's `scene.parts`. Adding opens the file exactly as Open
 * scene… does (loading bar, Cancel, the same checks and messages; a bad file leaves the scene as
 * it was) and is one history entry; removing a part is one too. Whatever changes the parts —
 * an add, Remove, Undo, Redo, a restored or imported document — `follow` makes the viewport
 * show exactly the document's parts: parts no longer named are removed, named parts not on
 * screen are opened from this page's files or the browser's store (SceneFileStore).
 */
import { LIMITS, sceneHoldsFile, scenePartsOf, withScene, withSceneParts, type ScenePart, type SceneRef } from '../../headless/model/document';
import { asSentence, errorMessage } from '../../headless/model/errors';
import { sanitizeSceneFileName } from '../../headless/model/sceneFileName';
import type { Editor } from './editor';
import type { Viewport } from './viewport/viewport';
import { CombinedScene } from '../render/scenes/combinedScene';
import type { SceneContent } from '../render/scenes/sceneContent';
import { realScene } from '../render/sceneLoading/emptyStage';
import { SceneOpenError, type ChosenFile, type OpenedScene } from '../render/sceneLoading/gltfScene';
import { describeOpenedScene, openSceneFiles, type OpenProgress } from '../render/sceneLoading/openScene';
import { LoadCancelled } from '../render/sceneLoading/readFile';


/** What the parts need from the SceneController: its files, its store and its loading bar. */
export interface ScenePartFiles {
  fileFor(sha256: string): File | null;
  /** The file from this page or the browser's store, or null. */
  restore(sha256: string): Promise<File | null>;
  /** Keeps the file (page and store); resolves to why the store refused it, or null. */
  remember(file: File, sha256: string): Promise<string | null>;
  withProgress<T>(label: string, open: (progress: OpenProgress) => Promise<T>): Promise<T>;
  /** True while the scene itself is being opened (the parts wait for it). */
  busy(): boolean;
  /** True when the viewport shows the document's own scene (not another one, nor the empty stage). */
  showsDocumentScene(): boolean;
}

/** The scene under the parts: the content itself, or a combined scene's base. */
function baseOf(content: SceneContent | null): SceneContent | null {
  return content instanceof CombinedScene ? content.base : content;
}

export class ScenePartsView {
  /** Parts being opened to be shown. */
  private readonly loading = new Set<string>();
  /** Parts the document names that could not be shown (no file here, refused, cancelled); shown again when added again. */
  private readonly unshown = new Set<string>();

  constructor(
    private readonly editor: Editor,
    private readonly viewport: Viewport,
    private readonly files: ScenePartFiles,
  ) {
    editor.onRefresh(() => void this.follow());
  }

  /** Why Add to scene… cannot run now, or null. */
  unavailableReason(): string | null {
    const scene = this.editor.doc.scene;
    const shown = this.files.showsDocumentScene() && realScene(this.viewport.content) !== null;
    if (scene.kind === 'file' && !shown) return `Add to scene… adds a file to the open scene, and "${scene.name}" is not open: open it with Open scene… first.`;
    if (scene.kind === 'none' || !shown) return 'Add to scene… adds a file to the open scene: choose a sample under Scene or open a file with Open scene… first.';
    if (scenePartsOf(scene).length >= LIMITS.maxSceneParts) return `This scene already has ${LIMITS.maxSceneParts} added files, the most one scene holds. Remove one (Scene parts) to add another.`;
    return null;
  }

  /** ` and its added files "a.ply" and "b.glb"` for a scene with parts, else ''. */
  andParts(scene: SceneRef): string {
    const parts = scenePartsOf(scene);
    return parts.length === 0 ? '' : ` and its added file${parts.length === 1 ? '' : 's'} ${quotedList(parts.map((p) => p.name))}`;
  }

  /** Adds the scene file among `files` to the open scene (Add to scene…, a drop with Shift). */
  async addFiles(files: readonly ChosenFile[]): Promise<void> {
    const { editor } = this;
    const reason = this.unavailableReason();
    if (reason) return editor.setStatus(reason, 'warning');
    const first = sanitizeSceneFileName(files[0]!.file.name);
    editor.setStatus(files.length === 1 ? `Adding "${first}" to the scene…` : `Adding the scene among ${files.length} files…`);
    const base = baseOf(this.viewport.content);
    let opened: OpenedScene;
    try {
      opened = await this.files.withProgress(files.length === 1 ? first : `${files.length} files`, (progress) => openSceneFiles(files, this.viewport.renderer, progress));
    } catch (error) {
      if (error instanceof LoadCancelled) return editor.setStatus(`Adding "${first}" was cancelled. The scene is unchanged.`, 'info');
      const name = error instanceof SceneOpenError && error.fileName ? ` "${error.fileName}"` : '';
      return editor.setStatus(`Could not add the file${name} to the scene: ${asSentence(errorMessage(error))} The scene is unchanged.`, 'error');
    }
    const name = sanitizeSceneFileName(opened.name);
    const scene = editor.doc.scene;
    const refuse = (text: string) => {
      opened.content.dispose();
      editor.setStatus(text, 'warning');
    };
    if (baseOf(this.viewport.content) !== base || !this.files.showsDocumentScene()) return refuse(`"${name}" was not added: the scene changed while it was opening.`);
    if (this.viewport.partKeys().includes(opened.sha256) || (scene.kind === 'file' && scene.sha256 === opened.sha256)) return refuse(`"${name}" is already in the scene (the same file); it was not added again.`);
    const stored = this.files.remember(opened.file, opened.sha256);
    this.unshown.delete(opened.sha256);
    this.viewport.addPart(opened.sha256, opened.content);
    if (sceneHoldsFile(scene, opened.sha256)) {
      // The document names it already (it could not be shown before): now it is.
      editor.setStatus(`Showing the added file ${describeOpenedScene(opened, files)}`, 'success');
    } else {
      if (scenePartsOf(scene).length >= LIMITS.maxSceneParts) return refuse(this.unavailableReason() ?? '');
      const part: ScenePart = { name, sha256: opened.sha256 };
      editor.history.apply(`Add ${name} to the scene`, (d) => withScene(d, withSceneParts(d.scene, [...scenePartsOf(d.scene), part])));
      editor.setStatus(`Added ${describeOpenedScene(opened, files)} It shares the scene's world coordinates; Undo removes it.`, 'success');
    }
    this.reportStored(name, await stored);
  }

  /** Removes the added part `sha256` from the document (one undo step); the viewport follows. */
  remove(sha256: string): void {
    const part = scenePartsOf(this.editor.doc.scene).find((p) => p.sha256 === sha256);
    if (!part) return;
    this.editor.history.apply(`Remove ${part.name} from the scene`, (d) => withScene(d, withSceneParts(d.scene, scenePartsOf(d.scene).filter((p) => p.sha256 !== sha256))));
    this.editor.setStatus(`Removed "${part.name}" from the scene. Undo brings it back.`, 'info');
  }

  /** Adds to the status that the file will not come back after a reload, when the store refused it. */
  reportStored(name: string, refusal: string | null): void {
    if (refusal) this.editor.setStatus(`${this.editor.status.text} "${name}" is open, but this browser could not keep it (${refusal}): after a reload, open it again.`, 'warning');
  }

  /**
   * Makes the viewport show the document's parts: removes the parts it no longer names and
   * opens, one at a time, the named parts not on screen. Resolves when nothing is left to open.
   */
  async follow(): Promise<void> {
    const wanted = scenePartsOf(this.editor.doc.scene);
    const names = new Set(wanted.map((p) => p.sha256));
    for (const key of this.viewport.partKeys()) if (!names.has(key)) this.viewport.removePart(key);
    // Parts go on the document's own scene only (not on the one a replaced document showed).
    if (this.files.busy() || !this.files.showsDocumentScene()) return;
    const shown = new Set(this.viewport.partKeys());
    const missing: ScenePart[] = [];
    for (const part of wanted.filter((p) => !shown.has(p.sha256) && !this.loading.has(p.sha256) && !this.unshown.has(p.sha256))) {
      if (!(await this.show(part))) missing.push(part);
    }
    if (missing.length > 0) {
      const one = missing.length === 1;
      this.editor.setStatus(`The added file${one ? '' : 's'} ${quotedList(missing.map((p) => p.name))} ${one ? 'is' : 'are'} not in this browser: add ${one ? 'it' : 'them'} again with Add to scene… to see ${one ? 'it' : 'them'}. The document keeps ${one ? 'it' : 'them'}.`, 'warning');
    }
  }

  /** Opens and shows one named part; false when this page has no file for it. */
  private async show(part: ScenePart): Promise<boolean> {
    const { sha256 } = part;
    this.loading.add(sha256);
    const base = baseOf(this.viewport.content);
    try {
      const file = await this.files.restore(sha256);
      if (!file) {
        this.unshown.add(sha256);
        return false;
      }
      const opened = await this.files.withProgress(part.name, (progress) => openSceneFiles([{ path: file.name, file }], this.viewport.renderer, progress));
      const stillWanted = scenePartsOf(this.editor.doc.scene).some((p) => p.sha256 === sha256);
      if (baseOf(this.viewport.content) !== base || !stillWanted || !this.files.showsDocumentScene() || this.viewport.partKeys().includes(sha256)) opened.content.dispose();
      else this.viewport.addPart(sha256, opened.content);
    } catch (error) {
      this.unshown.add(sha256);
      if (error instanceof LoadCancelled) this.editor.setStatus(`Showing the added file "${part.name}" was cancelled; the document keeps it (Add to scene… shows it again).`, 'info');
      else this.editor.setStatus(`Could not show the added file "${part.name}": ${asSentence(errorMessage(error))}`, 'error');
    } finally {
      this.loading.delete(sha256);
    }
    return true;
  }
}

/** `"a"`, `"a" and "b"`, `"a", "b" and "c"`. */
function quotedList(names: readonly string[]): string {
  const quoted = names.map((n) => `"${n}"`);
  return quoted.length <= 1 ? (quoted[0] ?? '') : `${quoted.slice(0, -1).join(', ')} and ${quoted[quoted.length - 1]}`;
}
