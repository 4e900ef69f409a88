/**
 * Which scene the viewport shows, kept in step with the document's scene
 * reference: the "Scene" select over the sample catalogue, "Open scene…"
 * (a file chooser taking several files, and drag-and-drop of files or a
 * folder: a .glb, or a .gltf with its .bin and textures), "Add to scene…"
 * (the same files added to the open scene in its world; a drop with Shift held),
 * and what happens to the document when the scene changes (load the sample's
 * default path when the document is empty, ask before replacing keyframes made
 * for another scene). The added parts on screen follow the document's
 * `scene.parts` (ScenePartsView), so Undo and Redo of an add or a removal work
 * like any edit; so does the scene itself (`followScene`): after an Undo or Redo of Open
 * scene… or of a sample choice, the viewport shows the document's scene again, the view
 * kept. Every scene file opened or added is kept in this browser (SceneFileStore), so a
 * reload shows the autosaved document's whole scene.
 */

import { scenePartsOf, withScene, type CameraDocument, type ScenePart, type SceneRef } from '../../headless/model/document';
import type { Editor } from './editor';
import type { Viewport } from './viewport/viewport';
import { el } from '../ui/dom';
import { asSentence, errorMessage } from '../../headless/model/errors';
import { sanitizeSceneFileName } from '../../headless/model/sceneFileName';
import { confirmDialog } from './dialogs/confirmDialog';
import { buildEmptyStage, realScene } from '../render/sceneLoading/emptyStage';
import type { SceneContent } from '../render/scenes/sceneContent';
import { SceneOpenError, type ChosenFile } from '../render/sceneLoading/gltfScene';
import { describeOpenedScene, openSceneFiles, type OpenProgress } from '../render/sceneLoading/openScene';
import { loadSampleScene } from '../render/sceneLoading/sampleScene';
import { LoadProgress } from '../render/sceneLoading/loadProgress';
import { LoadCancelled } from '../render/sceneLoading/readFile';
import { dropContents, droppedFiles } from '../render/sceneLoading/droppedFiles';
import { isDocumentFileName } from './io/documentFile';
import { isCameraPathDrop } from '../../headless/import/openRecording';
import { loadSceneManifest, type SceneListing, type SceneManifest } from '../render/sceneLoading/sceneCatalog';
import { SceneFileStore } from './io/sceneFileStore';
import { ScenePartsView } from './scenePartsView';

const OTHER_OPTION = '__current-file__';
/** What the file chooser offers: scene files (glTF, splats, point clouds) and what a .gltf refers to (buffers, textures). */
const SCENE_FILE_TYPES = '.glb,.gltf,.bin,.png,.jpg,.jpeg,.webp,.avif,.ktx2,.ply,.spz,.splat,.ksplat,.sog,.pcd,model/gltf-binary,model/gltf+json';

export class SceneController {
  readonly select: HTMLSelectElement;
  readonly fileInput: HTMLInputElement;
  private readonly otherOption: HTMLOptionElement;
  /** Incremented per load so a slow earlier load cannot overwrite a later one. */
  private loadToken = 0;
  /** Where a dropped camera document (.json) goes; other files open as scenes. */
  openDocumentFile: ((file: File) => void) | null = null;
  /** Where a dropped recorded camera path (.gsc, .csv) goes (Import camera path…). */
  openCameraPathFile: ((file: File) => void) | null = null;
  /** Where dropped capture cameras go (a COLMAP model folder or its files, transforms.json, camera_path.json). */
  openCameraPathFiles: ((files: ChosenFile[]) => void) | null = null;
  /** The scene files opened, added or received in this page, by SHA-256 (Publish uploads them; a document naming a hash shows it). */
  private readonly files = new Map<string, File>();
  private readonly store = new SceneFileStore();
  private readonly progress: LoadProgress;
  /** The added parts on screen, kept in step with the document. */
  readonly parts: ScenePartsView;
  /** Whether the next file chosen in the file input is added (Add to scene…) rather than opened. */
  private chooserAdds = false;
  /** Opens of the scene itself under way (the added parts wait for them). */
  private openingScene = 0;
  /** Which scene the viewport shows as the scene itself (baseKey), null for the empty stage. */
  private shownBase: string | null = null;
  /** Scene changes under way that show the new scene before the document names it (the viewport must not follow the document meanwhile). */
  private changingScene = 0;
  /** Set once the startup document's scene is shown: from then on the viewport follows the document's scene. */
  private following = false;
  /** The document scene followScene last tried: not tried again until the document's scene changes (one that cannot be shown is tried once). */
  private followedBase: string | null | undefined = undefined;

  constructor(
    private readonly editor: Editor,
    private readonly viewport: Viewport,
    private readonly dialogHost: HTMLElement,
    listings: readonly SceneListing[],
  ) {
    this.otherOption = el('option', { value: OTHER_OPTION, text: 'Opened file' });
    this.select = el('select', { id: 'scene-select', 'aria-label': 'Scene', title: 'Sample scene' }, ...listings.map((s) => el('option', { value: s.id, text: s.name, title: s.description })), this.otherOption);
    this.select.addEventListener('change', () => {
      if (this.select.value !== OTHER_OPTION) void this.chooseSample(this.select.value);
    });
    this.fileInput = el('input', { type: 'file', multiple: true, accept: SCENE_FILE_TYPES, hidden: true, 'aria-label': 'Open scene file' });
    this.fileInput.addEventListener('change', () => {
      const files = [...(this.fileInput.files ?? [])].map((file) => ({ path: file.webkitRelativePath || file.name, file }));
      this.fileInput.value = '';
      if (files.length > 0) void (this.chooserAdds ? this.parts.addFiles(files) : this.openFiles(files));
    });
    this.progress = new LoadProgress(viewport.element);
    this.parts = new ScenePartsView(editor, viewport, {
      fileFor: (sha256) => this.fileFor(sha256),
      restore: (sha256) => this.restoreFile(sha256),
      remember: (file, sha256) => this.remember(file, sha256),
      withProgress: (label, open) => this.withProgress(label, open),
      busy: () => this.openingScene > 0,
      showsDocumentScene: () => this.showsDocumentScene(),
    });
    this.installDrop(viewport.element);
    editor.onRefresh(() => {
      this.syncSelect();
      void this.followScene();
    });
  }

  /**
   * Shows the document's scene when the viewport shows another (an Undo or Redo of Open
   * scene… or of a sample choice): the file from this page or the browser's store, the sample
   * rebuilt; the navigation view is kept. A scene that cannot be shown is tried once.
   */
  private async followScene(): Promise<void> {
    if (!this.following || this.changingScene > 0 || this.openingScene > 0) return;
    const key = baseKey(this.editor.doc.scene);
    if (key === this.shownBase) {
      this.followedBase = undefined;
      return;
    }
    if (key === this.followedBase) return;
    this.followedBase = key;
    await this.changing(() => this.showBaseScene(null, false));
    await this.parts.follow();
  }

  /** Runs a scene change during which the viewport and the document may name different scenes (the viewport does not follow the document meanwhile). */
  async changing<T>(run: () => Promise<T>): Promise<T> {
    this.changingScene++;
    try {
      return await run();
    } finally {
      this.changingScene--;
    }
  }

  /** The scene on screen, when there is one to include in an export (not the empty stage). */
  includableContent(): SceneContent | null {
    return realScene(this.viewport.content);
  }

  /** Opens the file chooser for "Open scene…". */
  chooseFile(): void {
    this.chooserAdds = false;
    this.fileInput.click();
  }

  /** Opens the file chooser for "Add to scene…" (see ScenePartsView.unavailableReason for when it cannot). */
  chooseFileToAdd(): void {
    const reason = this.parts.unavailableReason();
    if (reason) return this.editor.setStatus(reason, 'warning');
    this.chooserAdds = true;
    this.fileInput.click();
  }

  private syncSelect(): void {
    const scene = this.editor.doc.scene;
    const value = scene.kind === 'sample' && [...this.select.options].some((o) => o.value === scene.id) ? scene.id : OTHER_OPTION;
    this.otherOption.hidden = value !== OTHER_OPTION;
    this.otherOption.textContent = scene.kind === 'file' ? `File: ${scene.name}` : 'No scene';
    if (this.select.value !== value) this.select.value = value;
  }

  /** The scene file with this SHA-256, when this page has it (opened, added, or from a published shot). */
  fileFor(sha256: string): File | null {
    return this.files.get(sha256) ?? null;
  }

  /** Hands over a scene file whose hash was checked (a published shot's), for showDocumentScene. */
  provideFile(file: File, sha256: string): void {
    void this.remember(file, sha256);
  }

  /** Keeps `file` for this page and in the browser's store; resolves to why the store refused it, or null. */
  private remember(file: File, sha256: string): Promise<string | null> {
    this.files.set(sha256, file);
    return this.store.put(sha256, file);
  }

  /** The file from this page, else from the browser's store (a reload). */
  private async restoreFile(sha256: string): Promise<File | null> {
    const file = this.fileFor(sha256) ?? (await this.store.get(sha256));
    if (file) this.files.set(sha256, file);
    return file;
  }

  /** The files the document's scene needs that the viewport does not show (none there, or not opened yet). */
  unshownFiles(): ScenePart[] {
    const scene = this.editor.doc.scene;
    const shown = new Set(this.viewport.partKeys());
    const base = scene.kind === 'file' && !realScene(this.viewport.content) ? [{ name: scene.name, sha256: scene.sha256 }] : [];
    return [...base, ...scenePartsOf(scene).filter((p) => !shown.has(p.sha256))];
  }

  /** Forgets the stored files the current document does not name (at startup, after its scene is shown). */
  forgetUnusedFiles(): void {
    const scene = this.editor.doc.scene;
    const named = new Set([...(scene.kind === 'file' ? [scene.sha256] : []), ...scenePartsOf(scene).map((p) => p.sha256)]);
    void this.store.keepOnly(named);
  }

  /** Shows the scene the (restored) document refers to, at startup. */
  async showDocumentScene(manifestView: SceneManifest['initialView'] | null): Promise<void> {
    await this.changing(() => this.showBaseScene(manifestView));
    this.following = true;
    await this.parts.follow();
  }

  /** Shows `content` as the scene itself (the added parts go with the old one); `key` names it as baseKey does. */
  private showBase(content: SceneContent, key: string | null, frame: boolean): void {
    this.viewport.setContent(content, frame);
    this.shownBase = key;
  }

  /** True when the viewport shows the document's own scene (so its parts belong on it). */
  showsDocumentScene(): boolean {
    return this.shownBase !== null && this.shownBase === baseKey(this.editor.doc.scene);
  }

  /** The document's scene without its added parts; `frame` false keeps the navigation view. */
  private async showBaseScene(manifestView: SceneManifest['initialView'] | null, frame = true): Promise<void> {
    const scene = this.editor.doc.scene;
    const token = ++this.loadToken;
    const file = scene.kind === 'file' ? await this.restoreFile(scene.sha256) : null;
    if (token !== this.loadToken) return;
    if (file) {
      try {
        const opened = await this.openScene(file.name, (progress) => openSceneFiles([{ path: file.name, file }], this.viewport.renderer, progress));
        if (token !== this.loadToken) return opened.content.dispose();
        this.showBase(opened.content, `file:${scene.kind === 'file' ? scene.sha256 : ''}`, frame);
        return;
      } catch (error) {
        this.editor.setStatus(`Could not show the scene "${file.name}": ${errorMessage(error)}`, 'error');
      }
    }
    if (scene.kind === 'sample') {
      try {
        const content = await this.openScene(scene.id, (progress) => loadSampleScene(scene.id, this.viewport.renderer, progress));
        if (token !== this.loadToken) return content.dispose();
        this.showBase(content, `sample:${scene.id}`, frame && manifestView === null);
        if (manifestView) this.viewport.goTo(manifestView);
        return;
      } catch (error) {
        this.editor.setStatus(`The scene "${scene.id}" could not be built: ${errorMessage(error)}`, 'error');
      }
    }
    this.showBase(buildEmptyStage(), null, frame);
    if (scene.kind === 'file') this.editor.setStatus(`This document was made for "${scene.name}"${this.parts.andParts(scene)}. Open it with Open scene… to see it again; the keyframes are kept.`, 'warning');
  }

  /** The user picked a sample in the Scene select. */
  chooseSample(id: string): Promise<void> {
    return this.changing(() => this.chooseSampleNow(id));
  }

  private async chooseSampleNow(id: string): Promise<void> {
    const token = ++this.loadToken;
    const { editor } = this;
    let manifest: SceneManifest;
    let content;
    try {
      manifest = await loadSceneManifest(id);
      content = await this.openScene(manifest.name, (progress) => loadSampleScene(id, this.viewport.renderer, progress));
    } catch (error) {
      editor.setStatus(`Could not load scene "${id}": ${errorMessage(error)}`, 'error');
      this.syncSelect();
      return;
    }
    if (token !== this.loadToken) return content.dispose();
    this.showBase(content, `sample:${id}`, false);
    this.viewport.goTo(manifest.initialView);
    const doc = editor.doc;
    const sameScene = doc.scene.kind === 'sample' && doc.scene.id === id;
    if (doc.keyframes.length === 0) {
      this.loadDefaultDocument(manifest);
    } else if (!sameScene) {
      const replace = await confirmDialog(this.dialogHost, {
        title: `Load the ${manifest.name} camera path?`,
        message: `Your document has ${doc.keyframes.length} keyframe${doc.keyframes.length === 1 ? '' : 's'} made for another scene. Replace them with this sample's default path (Undo brings them back), or keep them?`,
        confirmLabel: 'Load sample path',
        cancelLabel: 'Keep my keyframes',
      });
      if (token !== this.loadToken) return;
      if (replace) this.loadDefaultDocument(manifest);
      else {
        this.setSceneRef({ kind: 'sample', id }, `Scene: ${manifest.name}`);
        editor.setStatus(`Scene ${manifest.name} loaded; your keyframes were kept.`, 'info');
      }
    } else if (scenePartsOf(doc.scene).length > 0) {
      this.setSceneRef({ kind: 'sample', id }, `Scene: ${manifest.name}`);
      editor.setStatus(`Scene ${manifest.name} loaded without the files added to it (Undo brings them back).`, 'info');
    } else {
      editor.setStatus(`Scene ${manifest.name} loaded.`, 'info');
    }
    this.syncSelect();
  }

  private loadDefaultDocument(manifest: SceneManifest): void {
    const doc: CameraDocument = { ...manifest.document, scene: { kind: 'sample', id: manifest.id } };
    this.editor.history.replace(`Load ${manifest.name}`, doc);
    this.editor.setState({ selectedId: null, playhead: doc.keyframes[0]?.time ?? 0 });
    const gaps = this.editor.gaps;
    const gapNote = gaps.length > 0 ? ` ${gaps.length} gap${gaps.length === 1 ? '' : 's'} at ${gaps.map((g) => `${g.time.toFixed(2)} s`).join(', ')} (yellow rings) — Fix gaps repairs ${gaps.length === 1 ? 'it' : 'them'}.` : '';
    this.editor.setStatus(`Loaded ${manifest.name} with its ${doc.keyframes.length} keyframes.${gapNote}`, gaps.length > 0 ? 'warning' : 'success');
  }

  private setSceneRef(scene: SceneRef, label: string): void {
    this.editor.history.apply(label, (d) => withScene(d, scene));
  }

  /**
   * Opens the glTF/GLB scene among the chosen files (a .gltf with the files it names);
   * on failure the current scene stays and the status says why. The scene's file name is
   * cleaned before the document stores it (control characters removed, at most 255
   * characters), so every document the editor writes reads back.
   */
  openFiles(files: readonly ChosenFile[]): Promise<void> {
    return this.changing(() => this.openFilesNow(files));
  }

  private async openFilesNow(files: readonly ChosenFile[]): Promise<void> {
    const token = ++this.loadToken;
    const first = sanitizeSceneFileName(files[0]!.file.name);
    this.editor.setStatus(files.length === 1 ? `Opening "${first}"…` : `Opening the scene among ${files.length} files…`);
    try {
      const opened = await this.openScene(files.length === 1 ? first : `${files.length} files`, (progress) => openSceneFiles(files, this.viewport.renderer, progress));
      if (token !== this.loadToken) return opened.content.dispose();
      const name = sanitizeSceneFileName(opened.name);
      const dropped = scenePartsOf(this.editor.doc.scene).length;
      this.showBase(opened.content, `file:${opened.sha256}`, true);
      const stored = this.remember(opened.file, opened.sha256);
      this.setSceneRef({ kind: 'file', name, sha256: opened.sha256 }, `Open scene ${name}`);
      const replaced = dropped > 0 ? ` It replaced the scene and the ${dropped === 1 ? 'file' : `${dropped} files`} added to it (Undo brings them back; Add to scene… adds a file instead).` : '';
      this.editor.setStatus(`Opened ${describeOpenedScene(opened, files)} Your keyframes were kept.${replaced}`, 'success');
      this.parts.reportStored(name, await stored);
    } catch (error) {
      if (error instanceof LoadCancelled) {
        if (token === this.loadToken) this.editor.setStatus(`Opening "${first}" was cancelled. The current scene is unchanged.`, 'info');
        this.syncSelect();
        return;
      }
      const name = error instanceof SceneOpenError && error.fileName ? ` "${error.fileName}"` : '';
      this.editor.setStatus(`Could not open the scene${name}: ${asSentence(errorMessage(error))} The current scene is unchanged.`, 'error');
    }
    this.syncSelect();
  }

  /** An open of the scene itself (not an added part), with the loading bar; the parts wait until it settles. */
  private async openScene<T>(label: string, open: (progress: OpenProgress) => Promise<T>): Promise<T> {
    this.openingScene++;
    try {
      return await this.withProgress(label, open);
    } finally {
      this.openingScene--;
    }
  }

  /** Runs an open with the loading bar shown (file name, bytes, Cancel); the bar goes when it settles. */
  async withProgress<T>(label: string, open: (progress: Parameters<typeof openSceneFiles>[2] & object) => Promise<T>): Promise<T> {
    const signal = this.progress.begin(label);
    try {
      return await open({ reading: (loaded, total) => this.progress.reading(loaded, total), step: (text) => this.progress.step(text), signal });
    } finally {
      this.progress.end(signal);
    }
  }

  private installDrop(target: HTMLElement): void {
    target.addEventListener('dragover', (event) => {
      if (![...(event.dataTransfer?.types ?? [])].includes('Files')) return;
      event.preventDefault();
      target.classList.add('drop-target');
    });
    // Only leaving the viewport itself ends the hint (not moving between its children).
    target.addEventListener('dragleave', (event) => {
      if (!(event.relatedTarget instanceof Node && target.contains(event.relatedTarget))) target.classList.remove('drop-target');
    });
    target.addEventListener('drop', (event) => {
      event.preventDefault();
      target.classList.remove('drop-target');
      if (!event.dataTransfer) return;
      const contents = dropContents(event.dataTransfer);
      // Shift held: the files are added to the open scene (Add to scene…) instead of replacing it.
      const open = event.shiftKey ? (files: readonly ChosenFile[]) => this.parts.addFiles(files) : (files: readonly ChosenFile[]) => this.openFiles(files);
      const single = contents.entries.length === 0 && contents.files.length === 1 ? contents.files[0]! : null;
      const toCameraPath = this.openCameraPathFiles;
      if (single && toCameraPath && isCameraPathDrop([single.name])) return toCameraPath([{ path: single.name, file: single }]);
      if (single && this.openDocumentFile && isDocumentFileName(single.name)) return this.openDocumentFile(single);
      if (single && this.openCameraPathFile && /\.(gsc|csv)$/i.test(single.name)) return this.openCameraPathFile(single);
      if (contents.entries.length === 0 && contents.files.length === 0) return;
      void droppedFiles(contents).then(
        (files) => (toCameraPath && isCameraPathDrop(files.map((f) => f.path)) ? toCameraPath(files) : open(files)),
        (error: unknown) => this.editor.setStatus(`Could not open the drop: ${asSentence(errorMessage(error))} The current scene is unchanged.`, 'error'),
      );
    });
  }
}

/** `sample:<id>` or `file:<sha256>`: which scene a reference names, without its parts (null for none). */
function baseKey(scene: SceneRef): string | null {
  return scene.kind === 'sample' ? `sample:${scene.id}` : scene.kind === 'file' ? `file:${scene.sha256}` : null;
}
