/**
 * The camera document from text (a project file, a share link, the CLI's input):
 * a size check (LIMITS.maxDocumentBytes, before anything is parsed), JSON.parse, then
 * {@link parseDocument}. Failures say whether the text was not JSON at all or which
 * fields are wrong, and the helpers below turn the issues into the editor's and the
 * CLI's messages, bounded however many issues there are. Never throws.
 */
import { parseDocument } from './document';
import { savedDocument } from './sceneParts';
import { errorMessage } from './errors';
import { LIMITS, type CameraDocument, type Issue } from './schema';

export type TextParseResult =
  | { ok: true; document: CameraDocument; migratedFrom?: number }
  /** `notJson`: the text is not JSON (`reason` says why); otherwise `issues` lists the invalid fields. */
  | { ok: false; notJson: boolean; reason: string; issues: Issue[] };

/** Issues named in a one-line summary; the rest are counted. */
export const SUMMARY_ISSUES = 3;
/** Issues listed one per line (the import dialog, the CLI); the rest are counted. */
export const MAX_LISTED_ISSUES = 20;

/** Parses `text` as a camera document (migrated, validated). */
export function parseDocumentText(text: string): TextParseResult {
  const tooLarge = sizeProblem(text);
  if (tooLarge) return { ok: false, notJson: false, reason: tooLarge, issues: [{ path: '', message: `${tooLarge}.` }] };
  let json: unknown;
  try {
    json = JSON.parse(text);
  } catch (error) {
    const reason = errorMessage(error);
    return { ok: false, notJson: true, reason, issues: [{ path: '', message: `Not valid JSON: ${reason}` }] };
  }
  const parsed = parseDocument(json);
  if (parsed.ok) return parsed;
  return { ok: false, notJson: false, reason: summarizeIssues(parsed.issues), issues: parsed.issues };
}

/** `keyframes[0].fov: must be …` (or the message alone for the whole document). */
export function issueLine(issue: Issue): string {
  return issue.path ? `${issue.path}: ${issue.message}` : issue.message;
}

/** "keyframes[0].fov: must be …; settings.fps: …" for the first issues, plus a count of the rest. */
export function summarizeIssues(issues: readonly Issue[], shownCount = SUMMARY_ISSUES): string {
  const shown = issues.slice(0, shownCount).map((i) => issueLine(i).replace(/\.$/, '')); // joined with "; ", closed by the caller
  const rest = issues.length - shown.length;
  return `${shown.join('; ')}${rest > 0 ? ` (and ${rest} more problem${rest === 1 ? '' : 's'})` : ''}`;
}

/** One line per issue for the first `max`, then "… and N more problems". */
export function issueLines(issues: readonly Issue[], max: number = MAX_LISTED_ISSUES): string[] {
  const lines = issues.slice(0, max).map(issueLine);
  const rest = issues.length - max;
  if (rest > 0) lines.push(`… and ${rest} more problem${rest === 1 ? '' : 's'}`);
  return lines;
}

/** The document as the project JSON file holds it: pretty-printed, two spaces, final newline. */
export function documentFileText(doc: CameraDocument): string {
  return `${JSON.stringify(savedDocument(doc), null, 2)}\n`;
}

/** Why `text` is too large to be a document (without a final full stop), or null. */
export function sizeProblem(text: string): string | null {
  const limit = LIMITS.maxDocumentBytes;
  // A string of n UTF-16 units is n to 3n bytes of UTF-8: only count when it may be too large.
  if (text.length * 3 <= limit) return null;
  const bytes = utf8Length(text);
  if (bytes <= limit) return null;
  return `The text is ${bytes.toLocaleString('en-US')} bytes; a camera document is at most ${limit.toLocaleString('en-US')} bytes (${limit / 1024 / 1024} MiB)`;
}

/** Bytes of `text` in UTF-8 (a lone surrogate counts as the 3-byte replacement character). */
function utf8Length(text: string): number {
  let bytes = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x80) bytes += 1;
    else if (c < 0x800) bytes += 2;
    else if (c >= 0xd800 && c <= 0xdbff && i + 1 < text.length && (text.charCodeAt(i + 1) & 0xfc00) === 0xdc00) {
      bytes += 4;
      i++;
    } else bytes += 3;
  }
  return bytes;
}
