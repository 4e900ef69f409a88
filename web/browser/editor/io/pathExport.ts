/**
 * Exporting the current path through web/headless/export's exportDocument, which samples the core at
 * the frame times (first key + i/fps, as the camera view shows them) and writes the format.
 * Errors become status messages; the file is downloaded as `<scene>-camera.<ext>`.
 */

import { exportDocument, previewExport, type ExportFormat, type ExportOptions, type ExportPreview, type ExportResult } from '../../../headless/export/exportDocument';
import type { Editor } from '../editor';
import { errorMessage } from '../../../headless/model/errors';
import { downloadFile } from '../../ui/download';
import { downloadName } from './fileNames';

/** Why the path cannot be exported right now, or null when it can. */
export function exportBlocker(editor: Editor): string | null {
  if (!editor.core) return 'the interpolation core did not load';
  if (editor.doc.keyframes.length < 2) return 'a path needs at least 2 keyframes';
  if (editor.sampleError) return `the path cannot be computed (${editor.sampleError})`;
  return null;
}

/**
 * Frame count, refusal reason and glTF precision of exporting the current path, without
 * writing anything (one bounded sampling; none when the export is too large); null when
 * the path cannot be exported at all.
 */
export function exportPreview(editor: Editor): ExportPreview | null {
  return exportBlocker(editor) === null ? previewExport(editor.doc, editor.core!) : null;
}

/** Exports and downloads; reports the outcome (and `notes`, e.g. what the scene lost) in the status line. Returns true when a file was written. */
export function exportAndDownload(editor: Editor, format: ExportFormat, options: ExportOptions = {}, notes: readonly string[] = []): boolean {
  const blocker = exportBlocker(editor);
  if (blocker) {
    editor.setStatus(`Nothing to export: ${blocker}.`, 'error');
    return false;
  }
  let result: ExportResult;
  try {
    result = exportDocument(editor.doc, editor.core!, format, options);
  } catch (error) {
    editor.setStatus(`The export failed: ${errorMessage(error)}`, 'error');
    return false;
  }
  const name = downloadName(editor.doc, format);
  downloadFile(name, result.parts(), result.mimeType);
  const summary = `Exported ${name}: ${result.frames} frames at ${result.fps} fps${options.scene ? ', with the scene' : ''}.`;
  const warnings = [...result.warnings, ...notes];
  if (warnings.length > 0) editor.setStatus(`${summary} Warning: ${warnings.join(' ')}`, 'warning');
  else editor.setStatus(summary, 'success');
  return true;
}
