/**
 * Exporting the current path through web/export's exportDocument, which samples the core at
 * the frame times (first key + i/fps, as the camera view shows them) and writes the format.
 * Errors become status messages; the file is downloaded as `<scene>-camera.<ext>`.
 */

import { exportDocument, type ExportFormat, type ExportOptions, type ExportResult } from '../../export/exportDocument';
import type { Editor } from '../editor';
import { errorMessage } from '../../model/errors';
import { downloadFile } from './download';
import { downloadName } from './fileNames';

/** Why the path cannot be exported right now, or null when it can. */
export function exportBlocker(editor: Editor): string | null {
  if (!editor.core) return 'the interpolation core did not load';
  if (editor.doc.keyframes.length < 2) return 'a path needs at least 2 keyframes';
  if (editor.sampleError) return `the path cannot be computed (${editor.sampleError})`;
  return null;
}

/** Runs the exporter without downloading (for the dialog's precision preview); null on failure. */
export function tryExport(editor: Editor, format: ExportFormat, options: ExportOptions = {}): ExportResult | null {
  if (exportBlocker(editor) !== null) return null;
  try {
    return exportDocument(editor.doc, editor.core!, format, options);
  } catch {
    return null;
  }
}

/** Exports and downloads; reports the outcome in the status line. Returns true when a file was written. */
export function exportAndDownload(editor: Editor, format: ExportFormat, options: ExportOptions = {}): boolean {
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
  downloadFile(name, result.content, result.mimeType);
  const summary = `Exported ${name}: ${result.frames} frames at ${result.fps} fps.`;
  if (result.warnings.length > 0) editor.setStatus(`${summary} Warning: ${result.warnings.join(' ')}`, 'warning');
  else editor.setStatus(summary, 'success');
  return true;
}
