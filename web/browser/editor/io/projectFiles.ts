/**
 * "Export JSON" and "Import JSON" (file chooser, or a .json dropped on the viewport): the
 * project document as a pretty-printed file, and back. An invalid file leaves the document
 * untouched and the status line names the fields; a document made for another sample scene
 * offers to switch to that scene (in-page confirm).
 */

import { LIMITS, withScene, type CameraDocument } from '../../../headless/model/document';
import { chooseFile, el } from '../../ui/dom';
import { errorMessage } from '../../../headless/model/errors';
import { confirmDialog } from '../dialogs/confirmDialog';
import { documentFileText, readDocumentText } from './documentFile';
import { openModal } from '../dialogs/modal';
import { downloadFile } from '../../ui/download';
import { downloadName } from './fileNames';
import { sameScene, type DocumentLoader } from './documentLoader';

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

export class ProjectFiles {
  constructor(
    private readonly loader: DocumentLoader,
    private readonly dialogHost: HTMLElement,
  ) {}

  private get editor() {
    return this.loader.editor;
  }

  /** Downloads the current document as `<scene>-camera.json`. */
  exportJson(): void {
    const doc = this.editor.doc;
    const name = downloadName(doc, 'document');
    downloadFile(name, documentFileText(doc), 'application/json');
    this.editor.setStatus(`Exported ${name} (${plural(doc.keyframes.length, 'keyframe')}).`, 'success');
  }

  /**
   * Opens the file chooser for "Import JSON". The hidden input lives in the page only while
   * the chooser is open, so the page keeps a single permanent file input (the scene's).
   */
  chooseImport(): void {
    chooseFile(this.dialogHost, '.json,application/json', 'Import camera document (JSON)', (file) => void this.importFile(file));
  }

  /** Reads, validates and loads a project JSON file; the current document stays on any problem. */
  async importFile(file: File): Promise<void> {
    if (file.size > LIMITS.maxDocumentBytes) {
      // Refused before reading: parsing and checking 30 MB would keep the page busy for seconds.
      const mib = (n: number) => (n / 1024 / 1024).toFixed(1);
      this.editor.setStatus(`"${file.name}" is ${mib(file.size)} MiB; a camera document is at most ${mib(LIMITS.maxDocumentBytes)} MiB. The current document is unchanged.`, 'error');
      return;
    }
    let text: string;
    try {
      text = await file.text();
    } catch (error) {
      this.editor.setStatus(`Could not read "${file.name}": ${errorMessage(error)} The current document is unchanged.`, 'error');
      return;
    }
    const result = readDocumentText(text, file.name);
    if (!result.ok) {
      this.editor.setStatus(result.message, 'error');
      this.showProblems(file.name, result.details);
      return;
    }
    const migrated = result.migratedFrom !== undefined ? ` (migrated from version ${result.migratedFrom})` : '';
    await this.load(result.document, file.name, migrated);
  }

  /** The problems of a rejected file, one per line (the status line has room for one sentence). */
  private showProblems(fileName: string, details: readonly string[]): void {
    openModal(this.dialogHost, `Cannot import "${fileName}"`, 'import-problems', (close) => {
      const ok = el('button', { type: 'button', className: 'btn btn-text btn-primary', text: 'Close', onclick: close });
      queueMicrotask(() => ok.focus());
      return [
        el('p', { text: 'The file was not loaded; the current document is unchanged.' }),
        el('ul', { className: 'import-problem-list', 'aria-label': 'Problems' }, ...details.map((d) => el('li', { text: d }))),
        el('div', { className: 'dialog-buttons' }, ok),
      ];
    });
  }

  private async load(imported: CameraDocument, fileName: string, migrated: string): Promise<void> {
    const { editor, loader } = this;
    const current = editor.doc.scene;
    const label = `Import ${fileName}`;
    const done = (where: string) =>
      loader.report(`Imported "${fileName}"${migrated}: ${plural(imported.keyframes.length, 'keyframe')}${where}. Undo restores the previous document.`, 'success');

    if (sameScene(imported.scene, current)) {
      await loader.replace(label, imported, false);
      return done('');
    }
    if (imported.scene.kind === 'none') {
      // A document without a scene fits the one on screen.
      await loader.replace(label, withScene(imported, current), false);
      return done(` into ${loader.sceneName(current)}`);
    }
    if (imported.scene.kind === 'file') {
      await loader.replace(label, imported, true);
      loader.report(`Imported "${fileName}"${migrated}: ${plural(imported.keyframes.length, 'keyframe')} made for the scene file ${loader.sceneName(imported.scene)}. Open that file with Open scene… to see the scene; Undo restores the previous document.`, 'warning');
      return;
    }
    const target = loader.sceneName(imported.scene);
    if (!loader.isKnownSample(imported.scene)) {
      await loader.replace(label, withScene(imported, current), false);
      loader.report(`Imported "${fileName}"${migrated}: ${plural(imported.keyframes.length, 'keyframe')} made for a sample scene this editor does not have (${target}); they were loaded into ${loader.sceneName(current)}. Undo restores the previous document.`, 'warning');
      return;
    }
    const switchScene = await confirmDialog(this.dialogHost, {
      title: `This document is for the ${target} scene`,
      message: `"${fileName}" was made for ${target}; the editor shows ${loader.sceneName(current)}. Switch to ${target} with the imported keyframes, or load them into the current scene? Undo restores your current document either way.`,
      confirmLabel: `Switch to ${target}`,
      cancelLabel: 'Keep current scene',
    });
    if (switchScene) {
      await loader.replace(label, imported, true);
      return done(` in ${target}`);
    }
    await loader.replace(label, withScene(imported, current), false);
    done(` into ${loader.sceneName(current)}`);
  }
}
