/**
 * "Import camera path…": choose a recorded camera path (glTF/GLB camera animation, Gaia Sky
 * .gsc, our baked CSV/JSON, nerfstudio camera_path.json) or a capture's cameras (a COLMAP
 * model's cameras + images files, or its folder dropped on the viewport; nerfstudio
 * transforms.json) — file chooser (several files at once), or dropped on the viewport — read
 * it with web/import, and open the import dialog on it. Of a dropped folder only the model's
 * files are read (never the photos or points3D). Files that cannot be read, or hold no
 * camera path, leave the document untouched and say why in the status line.
 */
import { importFailure, openRecordingFiles, RECORDING_FILE_TYPES, recordingFilesToRead, type RecordingSource } from '../../../headless/import/openRecording';
import type { Commands } from '../commands';
import { chooseFiles } from '../../ui/dom';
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

  /** Opens the file chooser (one camera path file, or a COLMAP model's files together). */
  choose(): void {
    chooseFiles(this.dialogHost, RECORDING_FILE_TYPES, 'Import camera path files', (files) => void this.importFiles(files.map((file) => ({ path: file.name, file }))));
  }

  importFile(file: File): Promise<void> {
    return this.importFiles([{ path: file.name, file }]);
  }

  /** Imports from chosen or dropped files (paths as in the drop: `sparse/0/images.bin`). */
  async importFiles(chosen: readonly { path: string; file: File }[]): Promise<void> {
    const { editor } = this.commands;
    if (!editor.core) return editor.setStatus('The interpolation core did not load, so a camera path cannot be fitted.', 'error');
    if (editor.history.inTransaction) return editor.setStatus('Finish the current edit first.', 'warning');
    const wanted = new Set(recordingFilesToRead(chosen.map((c) => c.path)));
    const files = chosen.filter((c) => wanted.has(c.path));
    const label = chosen.length === 1 ? chosen[0]!.file.name : `${chosen.length} files`;
    if (files.length === 0) return editor.setStatus(`${importFailure(label, 'none of the files is a camera path or a COLMAP model (cameras and images files)')} The document is unchanged.`, 'error');
    const big = files.find((f) => f.file.size > MAX_RECORDING_BYTES);
    if (big) {
      return editor.setStatus(`"${big.file.name}" is ${(big.file.size / 1e6).toFixed(0)} MB; camera paths up to ${MAX_RECORDING_BYTES / 1e6} MB can be imported.`, 'error');
    }
    editor.setStatus(`Reading ${files.length === 1 ? `"${files[0]!.file.name}"` : `${files.length} files`}…`);
    let source: RecordingSource;
    try {
      source = openRecordingFiles(await Promise.all(files.map(async (f) => ({ path: f.path, bytes: new Uint8Array(await f.file.arrayBuffer()) }))));
    } catch (error) {
      return editor.setStatus(`${importFailure(files.length === 1 ? files[0]!.file.name : label, error)} The document is unchanged.`, 'error');
    }
    const session = new ImportSession(this.commands, source, source.name, this.ghost);
    openImportDialog(this.dialogHost, session);
    editor.setStatus(`Importing the camera path of "${source.name}": the white ghost is the recording, the fitted path is blue and red. Choose the tolerance, then Import.`);
    this.commands.viewport.requestRender();
  }
}
