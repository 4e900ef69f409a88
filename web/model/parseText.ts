/**
 * The camera document from text (a project file, a share link, the CLI's input):
 * JSON.parse, then {@link parseDocument}. Failures say whether the text was not
 * JSON at all or which fields are wrong, and the helpers below turn the issues
 * into the editor's and the CLI's messages. Never throws.
 */
import { parseDocument } from './document';
import { errorMessage } from './errors';
import type { CameraDocument, Issue } from './schema';

export type TextParseResult =
  | { ok: true; document: CameraDocument; migratedFrom?: number }
  /** `notJson`: the text is not JSON (`reason` says why); otherwise `issues` lists the invalid fields. */
  | { ok: false; notJson: boolean; reason: string; issues: Issue[] };

/** Issues named in a one-line summary; the rest are counted. */
export const SUMMARY_ISSUES = 3;

/** Parses `text` as a camera document (migrated, validated). */
export function parseDocumentText(text: string): TextParseResult {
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

/** One line per issue for the first `max`, then "… and N more". */
export function issueLines(issues: readonly Issue[], max: number): string[] {
  const lines = issues.slice(0, max).map(issueLine);
  if (issues.length > max) lines.push(`… and ${issues.length - max} more`);
  return lines;
}
