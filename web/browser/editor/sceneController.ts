/**
 * Which scene the viewport shows, kept in step with the document's scene
 * reference: the "Scene" select over the sample catalogue, "Open scene…"
 * (a file chooser taking several files, and drag-and-drop of files or a
 * folder: a .glb, or a .gltf with its .bin and textures), and what happens to the
 * document when the scene changes (load the sample's default path when the
 * document is empty, ask before replacing keyframes made for another scene).
 */

import type { CameraDocument, SceneRef } from '../../headless/model/document';
import type { Editor } from './editor';
import type { Viewport } from './viewport/viewport';
import { el } from '../ui/dom';
import { asSentence, errorMessage } from '../../headless/model/errors';
import { sanitizeSceneFileName } from '../../headless/model/sceneFileName';
import { confirmDialog } from './dialogs/confirmDialog';
import { buildEmptyStage, realScene } from '../render/sceneLoading/emptyStage';
import type { SceneContent } from '../render/scenes/sceneContent';
import { SceneOpenError, type ChosenFile } from '../render/sceneLoading/gltfScene';
import { isSplatChoice, openSceneFiles } from '../render/sceneLoading/openScene';
import { loadSampleScene } from '../render/sceneLoading/sampleScene';
import { LoadProgress } from '../render/sceneLoading/loadProgress';
import { LoadCancelled } from '../render/sceneLoading/readFile';
import { formatBytes } from '../../headless/gltf/limits';
import { dropContents, droppedFiles } from '../render/sceneLoading/droppedFiles';
import { baseName } from '../../headless/gltf/uri';
import { isDocumentFileName } from './io/documentFile';
import { isCameraPathDrop } from '../../headless/import/openRecording';
import { loadSceneManifest, type SceneListing, type SceneManifest } from '../render/sceneLoading/sceneCatalog';
import { containsPointCloud } from '../render/points/pointCloudObject';

const OTHER_OPTION = '__current-file__';
/** What the file chooser offers: scene files (glTF, splats, point clouds) and what a .gltf refers to (buffers, textures). */
const SCENE_FILE_TYPES = '.glb,.gltf,.bin,.png,.jpg,.jpeg,.webp,.avif,.ktx2,.ply,.spz,.splat,.ksplat,.sog,.pcd,model/gltf-binary,model/gltf+json';
/** Splat files above this get the hint to convert them to .spz/.sog (smaller to publish, faster to open). */
const SUGGEST_COMPACT_BYTES = 100 * 1024 * 1024;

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
  /** The scene file last opened or received (Publish uploads it; a document naming its hash shows it). */
  private sceneFile: { file: File; sha256: string } | null = null;
  private readonly progress: LoadProgress;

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
      if (files.length > 0) void this.openFiles(files);
    });
    this.progress = new LoadProgress(viewport.element);
    this.installDrop(viewport.element);
    editor.onRefresh(() => this.syncSelect());
  }

  /** The scene on screen, when there is one to include in an export (not the empty stage). */
  includableContent(): SceneContent | null {
    return realScene(this.viewport.content);
  }

  /** Opens the file chooser for "Open scene…". */
  chooseFile(): void {
    this.fileInput.click();
  }

  private syncSelect(): void {
    const scene = this.editor.doc.scene;
    const value = scene.kind === 'sample' && [...this.select.options].some((o) => o.value === scene.id) ? scene.id : OTHER_OPTION;
    this.otherOption.hidden = value !== OTHER_OPTION;
    this.otherOption.textContent = scene.kind === 'file' ? `File: ${scene.name}` : 'No scene';
    if (this.select.value !== value) this.select.value = value;
  }

  /** The file behind the document's scene, when this page has it (opened, or from a published shot). */
  fileFor(sha256: string): File | null {
    return this.sceneFile?.sha256 === sha256 ? this.sceneFile.file : null;
  }

  /** Hands over a scene file whose hash was checked (a published shot's), for showDocumentScene. */
  provideFile(file: File, sha256: string): void {
    this.sceneFile = { file, sha256 };
  }

  /** Shows the scene the (restored) document refers to, at startup. */
  async showDocumentScene(manifestView: SceneManifest['initialView'] | null): Promise<void> {
    const scene = this.editor.doc.scene;
    const file = scene.kind === 'file' ? this.fileFor(scene.sha256) : null;
    if (file) {
      const token = ++this.loadToken;
      try {
        const opened = await this.withProgress(file.name, (progress) => openSceneFiles([{ path: file.name, file }], this.viewport.renderer, progress));
        if (token !== this.loadToken) return opened.content.dispose();
        this.viewport.setContent(opened.content, true);
        return;
      } catch (error) {
        this.editor.setStatus(`Could not show the scene "${file.name}": ${errorMessage(error)}`, 'error');
      }
    }
    if (scene.kind === 'sample') {
      try {
        const token = ++this.loadToken;
        const content = await this.withProgress(scene.id, (progress) => loadSampleScene(scene.id, this.viewport.renderer, progress));
        if (token !== this.loadToken) return content.dispose();
        this.viewport.setContent(content, manifestView === null);
        if (manifestView) this.viewport.goTo(manifestView);
        return;
      } catch (error) {
        this.editor.setStatus(`The scene "${scene.id}" could not be built: ${errorMessage(error)}`, 'error');
      }
    }
    this.viewport.setContent(buildEmptyStage(), true);
    if (scene.kind === 'file') this.editor.setStatus(`This document was made for "${scene.name}". Open it with Open scene… to see it again; the keyframes are kept.`, 'warning');
  }

  /** The user picked a sample in the Scene select. */
  async chooseSample(id: string): Promise<void> {
    const token = ++this.loadToken;
    const { editor } = this;
    let manifest: SceneManifest;
    let content;
    try {
      manifest = await loadSceneManifest(id);
      content = await this.withProgress(manifest.name, (progress) => loadSampleScene(id, this.viewport.renderer, progress));
    } catch (error) {
      editor.setStatus(`Could not load scene "${id}": ${errorMessage(error)}`, 'error');
      this.syncSelect();
      return;
    }
    if (token !== this.loadToken) return content.dispose();
    this.viewport.setContent(content, false);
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
    this.editor.history.apply(label, (d) => ({ ...d, scene }));
  }

  /**
   * Opens the glTF/GLB scene among the chosen files (a .gltf with the files it names);
   * on failure the current scene stays and the status says why. The scene's file name is
   * cleaned before the document stores it (control characters removed, at most 255
   * characters), so every document the editor writes reads back.
   */
  async openFiles(files: readonly ChosenFile[]): Promise<void> {
    const token = ++this.loadToken;
    const first = sanitizeSceneFileName(files[0]!.file.name);
    this.editor.setStatus(files.length === 1 ? `Opening "${first}"…` : `Opening the scene among ${files.length} files…`);
    try {
      const opened = await this.withProgress(files.length === 1 ? first : `${files.length} files`, (progress) => openSceneFiles(files, this.viewport.renderer, progress));
      if (token !== this.loadToken) return opened.content.dispose();
      const name = sanitizeSceneFileName(opened.name);
      this.viewport.setContent(opened.content, true);
      this.sceneFile = { file: opened.file, sha256: opened.sha256 };
      this.setSceneRef({ kind: 'file', name, sha256: opened.sha256 }, `Open scene ${name}`);
      const r = opened.content.bounds.radius;
      const withFiles = opened.resources.length > 0 ? ` with ${listNames(opened.resources)}` : '';
      const points = containsPointCloud(opened.content.root);
      const splats = 'count' in opened.content ? `${(opened.content.count as number).toLocaleString('en-US')} ${points ? 'points' : 'splats'}, ` : '';
      const big = isSplatChoice(files) && !points && opened.file.size > SUGGEST_COMPACT_BYTES && !/\.(spz|sog)$/i.test(name) ? ` It is ${formatBytes(opened.file.size)}: converted to .spz or .sog (e.g. splat-transform in.ply out.spz) it opens and publishes several times faster.` : '';
      this.editor.setStatus(`Opened "${name}"${withFiles} (${splats}radius ${r.toPrecision(3)} units). Your keyframes were kept.${big}`, 'success');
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

  /** Runs an open with the loading bar shown (file name, bytes, Cancel); the bar goes when it settles. */
  private async withProgress<T>(label: string, open: (progress: Parameters<typeof openSceneFiles>[2] & object) => Promise<T>): Promise<T> {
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
      const single = contents.entries.length === 0 && contents.files.length === 1 ? contents.files[0]! : null;
      const toCameraPath = this.openCameraPathFiles;
      if (single && toCameraPath && isCameraPathDrop([single.name])) return toCameraPath([{ path: single.name, file: single }]);
      if (single && this.openDocumentFile && isDocumentFileName(single.name)) return this.openDocumentFile(single);
      if (single && this.openCameraPathFile && /\.(gsc|csv)$/i.test(single.name)) return this.openCameraPathFile(single);
      if (contents.entries.length === 0 && contents.files.length === 0) return;
      void droppedFiles(contents).then(
        (files) => (toCameraPath && isCameraPathDrop(files.map((f) => f.path)) ? toCameraPath(files) : this.openFiles(files)),
        (error: unknown) => this.editor.setStatus(`Could not open the drop: ${asSentence(errorMessage(error))} The current scene is unchanged.`, 'error'),
      );
    });
  }
}

/** "scene.bin", "scene.bin and wood.png", "scene.bin, wood.png and 3 more files". */
function listNames(paths: readonly string[]): string {
  const names = paths.map(baseName);
  if (names.length <= 2) return names.join(' and ');
  return names.length === 3 ? `${names[0]}, ${names[1]} and ${names[2]}` : `${names[0]}, ${names[1]} and ${names.length - 2} more files`;
}
