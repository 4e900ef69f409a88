import { describe, expect, it } from 'vitest';
import {
  DOCUMENT_VERSION,
  LIMITS,
  parseDocument,
  savedDocument,
  sceneFilesOf,
  sceneHoldsFile,
  scenePartsOf,
  withScene,
  withSceneParts,
  type CameraDocument,
  type ScenePart,
} from './document';
import { documentFileText, parseDocumentText } from './parseText';
import { asJson, testDocument } from './testing';
import { decodeShareFragment, encodeShareFragment } from '../export/share';

const sha = (c: string) => c.repeat(64);
const part = (name: string, c: string): ScenePart => ({ name, sha256: sha(c) });
const SPLAT = { kind: 'file' as const, name: 'capture.spz', sha256: sha('a') };

/** A document for `scene` with parts, as untrusted JSON at `version`. */
function withParts(parts: unknown, version: number = DOCUMENT_VERSION, scene: Record<string, unknown> = SPLAT): Record<string, unknown> {
  return { ...asJson(testDocument()), version, scene: { ...scene, parts } };
}

function issuesOf(input: unknown): { path: string; message: string }[] {
  const result = parseDocument(input);
  return result.ok ? [] : result.issues;
}

describe('scene parts in the document', () => {
  it('reads a file scene and a sample scene with parts, in the order added', () => {
    const parts = [part('tree.glb', 'b'), part('scan.ply', 'c')];
    for (const scene of [SPLAT, { kind: 'sample', id: 'garden' }]) {
      const result = parseDocument(withParts(parts, DOCUMENT_VERSION, scene));
      expect(result.ok ? [] : result.issues).toEqual([]);
      if (!result.ok) continue;
      expect(result.document.version).toBe(DOCUMENT_VERSION);
      expect(scenePartsOf(result.document.scene)).toEqual(parts);
      expect(result).not.toHaveProperty('migratedFrom');
    }
  });

  it('leaves documents without parts as they were: no parts member', () => {
    const doc = testDocument();
    const result = parseDocument(asJson(doc));
    expect(result).toEqual({ ok: true, document: doc });
    expect(result.ok && 'parts' in result.document.scene).toBe(false);
  });

  it('reads a document whose parts list is empty as one without parts', () => {
    const result = parseDocument(withParts([]));
    expect(result.ok && result.document.scene).toEqual(SPLAT);
  });

  it('reads parts in a version-2 document, migrated to the current version (no editor wrote parts at 2)', () => {
    const result = parseDocument(withParts([part('tree.glb', 'b')], 2));
    expect(result.ok && result.document.version).toBe(DOCUMENT_VERSION);
    expect(result.ok && scenePartsOf(result.document.scene).map((p) => p.name)).toEqual(['tree.glb']);
  });

  it('refuses parts on a document without a scene', () => {
    const issues = issuesOf({ ...asJson(testDocument()), version: DOCUMENT_VERSION, scene: { kind: 'none', parts: [part('tree.glb', 'b')] } });
    expect(issues.map((i) => i.path)).toEqual(['scene.parts']);
  });

  it.each([
    ['not a list', { name: 'x' }, 'scene.parts'],
    ['a part that is not an object', ['tree.glb'], 'scene.parts[0]'],
    ['a bad name', [{ name: 'a\u202eb.glb', sha256: sha('b') }], 'scene.parts[0].name'],
    ['a missing name', [{ sha256: sha('b') }], 'scene.parts[0].name'],
    ['an uppercase hash', [{ name: 'x.glb', sha256: 'B'.repeat(64) }], 'scene.parts[0].sha256'],
    ['a short hash', [{ name: 'x.glb', sha256: 'b'.repeat(63) }], 'scene.parts[0].sha256'],
    ['the scene file again', [part('again.spz', 'a')], 'scene.parts[0].sha256'],
    ['one file twice', [part('x.glb', 'b'), part('y.glb', 'b')], 'scene.parts[1].sha256'],
  ])('reports %s by its path', (_name, parts, path) => {
    expect(issuesOf(withParts(parts)).map((i) => i.path)).toEqual([path]);
  });

  it(`allows at most ${LIMITS.maxSceneParts} parts`, () => {
    const many = Array.from({ length: LIMITS.maxSceneParts + 1 }, (_, i) => ({ name: `p${i}.ply`, sha256: (i + 1).toString(16).padStart(64, '0') }));
    expect(parseDocument(withParts(many.slice(0, -1))).ok).toBe(true);
    const issues = issuesOf(withParts(many));
    expect(issues.map((i) => i.path)).toEqual(['scene.parts']);
    expect(issues[0]!.message).toContain(`at most ${LIMITS.maxSceneParts}`);
  });

  it('refuses a document with parts from a newer editor, saying so', () => {
    const issues = issuesOf({ ...withParts([part('tree.glb', 'b')]), version: DOCUMENT_VERSION + 1 });
    expect(issues[0]!.message).toMatch(new RegExp(`newer version ${DOCUMENT_VERSION + 1} of the editor`));
  });
});

describe('editing and saving scene parts', () => {
  const base: CameraDocument = { ...testDocument(), scene: SPLAT };

  it('withScene adds and removes parts; removing the last leaves the scene as it was', () => {
    const added = withScene(base, withSceneParts(base.scene, [part('tree.glb', 'b')]));
    expect(added.version).toBe(DOCUMENT_VERSION);
    expect(sceneFilesOf(added.scene).map((f) => f.name)).toEqual(['capture.spz', 'tree.glb']);
    const removed = withScene(added, withSceneParts(added.scene, []));
    expect(removed.scene).toEqual(SPLAT);
  });

  it('savedDocument writes the current version whatever the object says', () => {
    const stale = { ...base, version: 2 } as unknown as CameraDocument;
    expect(savedDocument(stale).version).toBe(DOCUMENT_VERSION);
    expect(savedDocument(base)).toBe(base);
  });

  it('sceneHoldsFile finds the scene file and the parts', () => {
    const scene = withSceneParts(SPLAT, [part('tree.glb', 'b')]);
    expect([sha('a'), sha('b'), sha('c')].map((h) => sceneHoldsFile(scene, h))).toEqual([true, true, false]);
    expect(scenePartsOf({ kind: 'none' })).toEqual([]);
  });

  it('JSON files and share links keep the parts and read back equal', () => {
    const doc = withScene(base, withSceneParts(base.scene, [part('tree.glb', 'b'), part('scan.pcd', 'c')]));
    const text = documentFileText(doc);
    expect(JSON.parse(text).version).toBe(DOCUMENT_VERSION);
    const read = parseDocumentText(text);
    expect(read.ok && read.document).toEqual(doc);
    const shared = decodeShareFragment(encodeShareFragment(doc));
    expect(shared.ok && shared.document).toEqual(doc);
    const plain = parseDocumentText(documentFileText(base));
    expect(plain.ok && plain.document.version).toBe(DOCUMENT_VERSION);
  });
});
