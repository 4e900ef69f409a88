import { describe, expect, it } from 'vitest';
import { createDocument } from './document';
import { issueLines, parseDocumentText, summarizeIssues } from './parseText';

describe('parseDocumentText', () => {
  it('reads a document from its JSON text', () => {
    const doc = createDocument({ kind: 'sample', id: 'tabletop' });
    expect(parseDocumentText(JSON.stringify(doc))).toEqual({ ok: true, document: doc });
  });

  it('says when the text is not JSON, with the parser\'s reason', () => {
    const read = parseDocumentText('{"format": ');
    expect(read.ok).toBe(false);
    if (!read.ok) {
      expect(read.notJson).toBe(true);
      expect(read.reason.length).toBeGreaterThan(0);
      expect(read.issues).toEqual([{ path: '', message: `Not valid JSON: ${read.reason}` }]);
    }
  });

  it('names the invalid fields of valid JSON', () => {
    const bad = { ...createDocument(), settings: { ...createDocument().settings, fps: 0 } };
    const read = parseDocumentText(JSON.stringify(bad));
    expect(read.ok).toBe(false);
    if (!read.ok) {
      expect(read.notJson).toBe(false);
      expect(read.reason).toContain('settings.fps');
      expect(read.issues.map((i) => i.path)).toContain('settings.fps');
    }
  });
});

describe('issue summaries', () => {
  const issues = Array.from({ length: 5 }, (_, i) => ({ path: `keyframes[${i}].id`, message: 'must be text' }));

  it('lists at most three issues and counts the rest', () => {
    expect(summarizeIssues(issues)).toBe('keyframes[0].id: must be text; keyframes[1].id: must be text; keyframes[2].id: must be text (and 2 more problems)');
  });

  it('gives one line per issue up to a limit, then a count', () => {
    expect(issueLines(issues, 2)).toEqual(['keyframes[0].id: must be text', 'keyframes[1].id: must be text', '… and 3 more problems']);
    expect(issueLines([{ path: '', message: 'The document could not be read.' }], 2)).toEqual(['The document could not be read.']);
  });
});
