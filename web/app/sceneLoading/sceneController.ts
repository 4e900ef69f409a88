/**
 * Which scene the viewport shows, kept in step with the document's scene
 * reference: the "Scene" select over the sample catalogue, "Open scene…"
 * (file input and drag-and-drop of glTF/GLB), and what happens to the
 * document when the scene changes (load the sample's default path when the
 * document is empty, ask before replacing keyframes made for another scene).
 */

import type { CameraDocument, SceneRef } from '../../model/document';
import { buildSampleScene } from '../../render/scenes/index';
import type { Editor } from '../editor';
import type { Viewport } from '../viewport/viewport';
import { el } from '../dom';
import { errorMessage } from '../../model/errors';
import { confirmDialog } from '../dialogs/confirmDialog';
import { buildEmptyStage } from './emptyStage';
import { openGltfFile } from './gltfScene';
import { isDocumentFileName } from '../io/documentFile';
import { loadSceneManifest, type SceneListing, type SceneManifest } from './sceneCatalog';

const OTHER_OPTION = '__current-file__';

export class SceneController {
  readonly select: HTMLSelectElement;
  readonly fileInput: HTMLInputElement;
  private readonly otherOption: HTMLOptionElement;
  /** Incremented per load so a slow earlier load cannot overwrite a later one. */
  private loadToken = 0;
  /** Where a dropped camera document (.json) goes; other files open as scenes. */
  openDocumentFile: ((file: File) => void) | null = null;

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
    this.fileInput = el('input', { type: 'file', accept: '.glb,.gltf,model/gltf-binary,model/gltf+json', hidden: true, 'aria-label': 'Open scene file' });
    this.fileInput.addEventListener('change', () => {
      const file = this.fileInput.files?.[0];
      this.fileInput.value = '';
      if (file) void this.openFile(file);
    });
    this.installDrop(viewport.element);
    editor.onRefresh(() => this.syncSelect());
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

  /** Shows the scene the (restored) document refers to, at startup. */
  async showDocumentScene(manifestView: SceneManifest['initialView'] | null): Promise<void> {
    const scene = this.editor.doc.scene;
    if (scene.kind === 'sample') {
      try {
        this.viewport.setContent(buildSampleScene(scene.id), manifestView === null);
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
      content = buildSampleScene(id);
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

  /** Opens a glTF/GLB file; on failure the current scene stays and the status says why. */
  async openFile(file: File): Promise<void> {
    const token = ++this.loadToken;
    this.editor.setStatus(`Opening "${file.name}"…`);
    try {
      const opened = await openGltfFile(file);
      if (token !== this.loadToken) return opened.content.dispose();
      this.viewport.setContent(opened.content, true);
      this.setSceneRef({ kind: 'file', name: opened.name, sha256: opened.sha256 }, `Open scene ${opened.name}`);
      const r = opened.content.bounds.radius;
      this.editor.setStatus(`Opened "${opened.name}" (radius ${r.toPrecision(3)} units). Your keyframes were kept.`, 'success');
    } catch (error) {
      this.editor.setStatus(`Could not open the scene: ${errorMessage(error)} The current scene is unchanged.`, 'error');
    }
    this.syncSelect();
  }

  private installDrop(target: HTMLElement): void {
    target.addEventListener('dragover', (event) => {
      if (![...(event.dataTransfer?.types ?? [])].includes('Files')) return;
      event.preventDefault();
      target.classList.add('drop-target');
    });
    target.addEventListener('dragleave', () => target.classList.remove('drop-target'));
    target.addEventListener('drop', (event) => {
      event.preventDefault();
      target.classList.remove('drop-target');
      const file = event.dataTransfer?.files?.[0];
      if (!file) return;
      if (this.openDocumentFile && isDocumentFileName(file.name)) this.openDocumentFile(file);
      else void this.openFile(file);
    });
  }
}

