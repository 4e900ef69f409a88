/**
 * A project file given on a command line: read, then parsed as every caller parses it
 * (parseDocumentText: JSON → migrate → validate), with the one way the command-line
 * tools report a file that is not a camera document.
 */
import type { CameraDocument } from '../web/model/document';
import { errorMessage } from '../web/model/errors';
import { parseDocumentText } from '../web/model/parseText';

export type ProjectRead =
  | { ok: true; text: string; document: CameraDocument }
  /** `unreadable`: an I/O failure (exit 1); otherwise the file is not a valid document (exit 2). */
  | { ok: false; unreadable: boolean; lines: string[] };

/** Reads and parses project `path`; on failure, the error lines to print. */
export function readProject(path: string, readText: (path: string) => string): ProjectRead {
  let text: string;
  try {
    text = readText(path);
  } catch (e) {
    return { ok: false, unreadable: true, lines: [`error: cannot read ${path}: ${errorMessage(e)}`] };
  }
  const parsed = parseDocumentText(text);
  if (parsed.ok) return { ok: true, text, document: parsed.document };
  if (parsed.notJson) return { ok: false, unreadable: false, lines: [`error: ${path} is not JSON: ${parsed.reason}`] };
  return { ok: false, unreadable: false, lines: [`error: ${path} is not a valid camera document:`, ...parsed.issues.map((i) => `  ${i.path || '(document)'}: ${i.message}`)] };
}
