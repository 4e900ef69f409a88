/**
 * "Import camera path…": choose a recorded camera path (glTF/GLB camera animation, Gaia Sky
 * .gsc, our baked CSV/JSON; file chooser, or dropped on the viewport), read it with
 * web/headless/import, and open the import dialog on it. A file that cannot be read, or holds no
 * camera path, leaves the document untouched and says why in the status line.
 */
import { importFailure, openRecording, RECORDING_FILE_TYPES, type RecordingSource } from '../../../headless/import/openRecording';
import type { Commands } from '../commands';
import { chooseFile } from '../../ui/dom';
import { openImportDialog } from './importPathDialog';
import { ImportSession } from './importSession';
import { RecordedGhost } from './recordedGhost';

/** Recordings larger than this are refused before reading (bytes). */
export const MAX_RECORDING_BYTES = 512 * 1024 * 1024;

export class CameraPathImport {
  private readonly ghost = new RecordedGhost();

  constructor(
    private readonly commands: Commands,
    private readonly dialogHost: HTMLElement,
  ) {
    commands.viewport.addLayer(this.ghost.layer);
  }

  /** Opens the file chooser. */
  choose(): void {
    chooseFile(this.dialogHost, RECORDING_FILE_TYPES, 'Import camera path file', (file) => void this.importFile(file));
  }

  async importFile(file: File): Promise<void> {
    const { editor } = this.commands;
    if (!editor.core) return editor.setStatus('The interpolation core did not load, so a camera path cannot be fitted.', 'error');
    if (editor.history.inTransaction) return editor.setStatus('Finish the current edit first.', 'warning');
    if (file.size > MAX_RECORDING_BYTES) {
      return editor.setStatus(`"${file.name}" is ${(file.size / 1e6).toFixed(0)} MB; camera paths up to ${MAX_RECORDING_BYTES / 1e6} MB can be imported.`, 'error');
    }
    editor.setStatus(`Reading "${file.name}"…`);
    let source: RecordingSource;
    try {
      source = openRecording(file.name, new Uint8Array(await file.arrayBuffer()));
    } catch (error) {
      return editor.setStatus(`${importFailure(file.name, error)} The document is unchanged.`, 'error');
    }
    const session = new ImportSession(this.commands, source, file.name, this.ghost);
    openImportDialog(this.dialogHost, session);
    editor.setStatus(`Importing the camera path of "${file.name}": the white ghost is the recording, the fitted path is blue and red. Choose the tolerance, then Import.`);
    this.commands.viewport.requestRender();
  }
}
