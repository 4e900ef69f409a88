/**
 * Property tests (fast-check, fixed seeds): mutated share links and mutated project files
 * never throw. Each gives either a message for the user (short, never empty) or a
 * document that is valid as it stands — so the editor, which replaces its document only on
 * success (ShareLinks.open, ProjectFiles.importFile; e2e/robust.spec.ts drives both), keeps
 * the previous document intact on every failure.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseDocument, type CameraDocument } from '../model/document';
import { History } from '../model/history';
import { MAX_LISTED_ISSUES, parseDocumentText } from '../model/parseText';
import { documentFileText, readDocumentText } from '../../browser/editor/io/documentFile';
import { decodeShareFragment, encodeShareFragment, SHARE_PREFIX } from './share';
import { editorLikeDocument } from './testing/documents';

const SEED = 20_250_611;

/** One edit of a string: replace, delete, insert or duplicate a span, or cut it short. */
type Edit = { at: number; length: number; kind: 'replace' | 'delete' | 'insert' | 'duplicate' | 'truncate'; text: string };
const edit: fc.Arbitrary<Edit> = fc.record({
  at: fc.nat(),
  length: fc.integer({ min: 1, max: 40 }),
  kind: fc.constantFrom('replace', 'delete', 'insert', 'duplicate', 'truncate'),
  text: fc.oneof(fc.string({ maxLength: 6 }), fc.constantFrom('A', '-', '_', '%', '=', '.', '"', '{', '}', ',', '1e999', 'null', '\u0000', '😀')),
});

function applyEdit(s: string, e: Edit): string {
  const at = s.length === 0 ? 0 : e.at % s.length;
  const end = Math.min(s.length, at + e.length);
  switch (e.kind) {
    case 'replace':
      return s.slice(0, at) + e.text + s.slice(end);
    case 'delete':
      return s.slice(0, at) + s.slice(end);
    case 'insert':
      return s.slice(0, at) + e.text + s.slice(at);
    case 'duplicate':
      return s.slice(0, end) + s.slice(at, end) + s.slice(end);
    case 'truncate':
      return s.slice(0, at);
  }
}

/** Replaces `previous` only with a successfully read document, as the editor does. */
function openInEditor(previous: CameraDocument, read: { ok: true; document: CameraDocument } | { ok: false }): CameraDocument {
  const history = new History(previous);
  if (read.ok) history.replace('Open', read.document);
  return history.document;
}

function expectValidDocument(doc: CameraDocument): void {
  expect(parseDocument(JSON.parse(JSON.stringify(doc)))).toEqual({ ok: true, document: doc });
}

const previous = editorLikeDocument(3, { kind: 'sample', id: 'gallery' }, 99);

describe('mutated share links', () => {
  it('give a message or a valid document, never an exception, and the previous document stays on failure', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 12 }), fc.integer({ min: 1, max: 1000 }), fc.array(edit, { minLength: 1, maxLength: 4 }), (keys, seed, edits) => {
        const fragment = edits.reduce(applyEdit, encodeShareFragment(editorLikeDocument(keys, { kind: 'sample', id: 'tabletop' }, seed)));
        let decoded: ReturnType<typeof decodeShareFragment>;
        expect(() => (decoded = decodeShareFragment(fragment))).not.toThrow();
        if (decoded!.ok) expectValidDocument(decoded!.document);
        else {
          expect(decoded!.message.length).toBeGreaterThan(0);
          expect(decoded!.message.length).toBeLessThan(500);
          expect(openInEditor(previous, decoded!)).toBe(previous);
        }
      }),
      { seed: SEED, numRuns: 300 },
    );
  });

  it('a damaged payload of an otherwise well-formed link is always reported, never opened', () => {
    const fragment = encodeShareFragment(editorLikeDocument(5));
    const payloadStart = fragment.indexOf('.') + 1;
    fc.assert(
      fc.property(fc.nat(), (n) => {
        // Cut the payload anywhere before its end: the compressed data ends early.
        const cut = fragment.slice(0, payloadStart + (n % (fragment.length - payloadStart)));
        const decoded = decodeShareFragment(cut);
        expect(decoded.ok).toBe(false);
        expect(!decoded.ok && decoded.message).toMatch(/damaged|truncated|not valid/);
      }),
      { seed: SEED + 1, numRuns: 100 },
    );
    expect(fragment.startsWith(`#${SHARE_PREFIX}`)).toBe(true);
  });
});

describe('mutated project files', () => {
  it('give a bounded list of problems or a valid document, never an exception', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 12 }), fc.array(edit, { minLength: 1, maxLength: 4 }), (keys, edits) => {
        const text = edits.reduce(applyEdit, documentFileText(editorLikeDocument(keys)));
        const parsed = parseDocumentText(text);
        const read = readDocumentText(text, 'project.json');
        expect(read.ok).toBe(parsed.ok);
        if (read.ok) return expectValidDocument(read.document);
        expect(read.message).toMatch(/^"project\.json" is not (valid JSON|a valid camera document).*The current document is unchanged\.$/s);
        expect(read.message.length).toBeLessThan(1500);
        expect(read.details.length).toBeGreaterThan(0);
        expect(read.details.length).toBeLessThanOrEqual(MAX_LISTED_ISSUES + 1);
        expect(openInEditor(previous, read)).toBe(previous);
      }),
      { seed: SEED + 2, numRuns: 300 },
    );
  });
});
