/**
 * A project file given on a command line: its size checked (LIMITS.maxDocumentBytes,
 * before it is read), then read and parsed as every caller parses it (parseDocumentText:
 * JSON → migrate → validate), with the one way the command-line tools report a file that
 * is not a camera document (the first 20 problems, then how many more).
 */
import type { CameraDocument } from '../web/headless/model/document';
import { errorMessage } from '../web/headless/model/errors';
import { issueLines, parseDocumentText } from '../web/headless/model/parseText';
import { LIMITS } from '../web/headless/model/schema';

export type ProjectRead =
  | { ok: true; text: string; document: CameraDocument }
  /** `unreadable`: an I/O failure (exit 1); otherwise the file is not a valid document (exit 2). */
  | { ok: false; unreadable: boolean; lines: string[] };

/** How a command reads files: the size (without reading) and the text. */
export interface ProjectSource {
  fileSize(path: string): number;
  readText(path: string): string;
}

/** Reads and parses project `path`; on failure, the error lines to print. */
export function readProject(path: string, source: ProjectSource): ProjectRead {
  let text: string;
  try {
    const size = source.fileSize(path);
    if (size > LIMITS.maxDocumentBytes) {
      const limit = LIMITS.maxDocumentBytes;
      return { ok: false, unreadable: false, lines: [`error: ${path} is ${size.toLocaleString('en-US')} bytes; project files are limited to ${limit.toLocaleString('en-US')} bytes (${limit / 1024 / 1024} MiB)`] };
    }
    text = source.readText(path);
  } catch (e) {
    return { ok: false, unreadable: true, lines: [`error: cannot read ${path}: ${errorMessage(e)}`] };
  }
  const parsed = parseDocumentText(text);
  if (parsed.ok) return { ok: true, text, document: parsed.document };
  if (parsed.notJson) return { ok: false, unreadable: false, lines: [`error: ${path} is not JSON: ${parsed.reason}`] };
  return { ok: false, unreadable: false, lines: [`error: ${path} is not a valid camera document:`, ...issueLines(parsed.issues).map((line) => `  ${line}`)] };
}
