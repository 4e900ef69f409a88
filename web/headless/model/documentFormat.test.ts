import { describe, it, expect } from 'vitest';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { DOCUMENT_VERSION, LIMITS, parseDocument, SAME_POINT_RELATIVE_TOLERANCE } from './document';
import { DEFAULT_RENDER_SETTINGS } from './renderSettings';

/** The JSON examples in docs/document-format.md must stay valid documents, and its tables must match the schema. */
const markdown = readFileSync(fileURLToPath(new URL('../../../docs/document-format.md', import.meta.url)), 'utf8');
const examples = [...markdown.matchAll(/```json\n([\s\S]*?)```/g)].map((m) => m[1]!);

/** The first column (`field`) of the table under a heading. */
function tableFields(heading: string): string[] {
  const section = markdown.split(`\n## ${heading}\n`)[1]?.split('\n## ')[0] ?? '';
  return [...section.matchAll(/^\| `([A-Za-z]+)` \|/gm)].map((m) => m[1]!);
}

describe('docs/document-format.md', () => {
  it('has the complete and the minimal example', () => {
    expect(examples).toHaveLength(2);
  });
  it.each(examples.map((text, i) => [i, text] as const))('example %i parses', (_i, text) => {
    const result = parseDocument(JSON.parse(text));
    expect(result.ok ? [] : result.issues).toEqual([]);
  });
  it('the complete example is the current version and the minimal one is migrated from version 0', () => {
    const [complete, minimal] = examples.map((text) => parseDocument(JSON.parse(text)));
    expect(complete).toMatchObject({ ok: true, document: { version: DOCUMENT_VERSION } });
    expect(complete && 'migratedFrom' in complete).toBe(false);
    expect(minimal).toMatchObject({ ok: true, migratedFrom: 0 });
  });
  it('names the current version in its title and lists exactly the fields a validated keyframe has', () => {
    expect(markdown.split('\n')[0]).toBe(`# Camera document format (version ${DOCUMENT_VERSION})`);
    const complete = parseDocument(JSON.parse(examples[0]!));
    // Some fields are optional (hold, eases): every field any keyframe of the example has.
    const fields = new Set((complete.ok ? complete.document.keyframes : []).flatMap((k) => Object.keys(k)));
    expect([...tableFields('`keyframes[i]`')].sort()).toEqual([...fields].sort());
    expect(tableFields('Top level')).toEqual(['format', 'version', 'scene', 'settings', 'keyframes', 'render']);
    expect(tableFields('`render`')).toEqual(Object.keys(DEFAULT_RENDER_SETTINGS));
  });
  it('states the limits the model enforces', () => {
    expect(markdown).toContain(`0 to ${LIMITS.maxKeyframes} keyframes`);
    expect(markdown).toContain(`each \\|component\\| ≤ ${LIMITS.maxAbsCoordinate.toExponential().replace('e+', 'e')}`);
    expect(markdown).toContain(`each \\|component\\| ≤ ${LIMITS.maxAbsOffset.toExponential().replace('e+', 'e')}`);
    expect(markdown).toContain(`|eyeOffset| ≤ ${SAME_POINT_RELATIVE_TOLERANCE} · max(|poi|, |eye|)`);
    expect(markdown).toContain(`larger than ${LIMITS.maxDocumentBytes / 1024 / 1024} MiB`);
  });
});
