/**
 * Reading a project JSON file (the camera document) that the user imports or drops:
 * web/headless/model's parseDocumentText (JSON, migration, validation). Failures become one
 * message for the status line that names the first few fields and their problems.
 */

import type { CameraDocument } from '../../../headless/model/document';
import { issueLines, parseDocumentText } from '../../../headless/model/parseText';
import { BAKED_FORMAT } from '../../../headless/export/baked';

export type DocumentReadResult =
  | { ok: true; document: CameraDocument; migratedFrom?: number }
  /** `details`: one line per problem (the first 20, then how many more), for the import-problem dialog. */
  | { ok: false; message: string; details: string[] };

/** True for a file the editor reads as a camera document (by extension, as the drop routes it). */
export function isDocumentFileName(name: string): boolean {
  return /\.json$/i.test(name);
}

/** Parses the text of `fileName` into a document, or a message naming what is wrong. */
export function readDocumentText(text: string, fileName: string): DocumentReadResult {
  const parsed = parseDocumentText(text);
  if (parsed.ok) return parsed;
  if (!parsed.notJson && isBakedCameraText(text)) {
    const what = 'a baked camera recording (Export… → Baked cameras, JSON), not a project: open it with Import camera path… to turn it into keyframes.';
    return { ok: false, message: `"${fileName}" is ${what} The current document is unchanged.`, details: [`This is ${what}`] };
  }
  const what = parsed.notJson ? `is not valid JSON (${parsed.reason})` : `is not a valid camera document: ${parsed.reason}`;
  return { ok: false, message: `"${fileName}" ${what}. The current document is unchanged.`, details: issueLines(parsed.issues) };
}

/** True when the text is this editor's per-frame camera export, which Import camera path… reads. */
function isBakedCameraText(text: string): boolean {
  try {
    const value: unknown = JSON.parse(text);
    return typeof value === 'object' && value !== null && (value as { format?: unknown }).format === BAKED_FORMAT;
  } catch {
    return false;
  }
}

export { documentFileText } from '../../../headless/model/parseText';
