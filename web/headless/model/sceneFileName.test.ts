import { describe, expect, it } from 'vitest';
import { FALLBACK_SCENE_FILE_NAME, isValidSceneFileName, sanitizeSceneFileName } from './sceneFileName';
import { LIMITS, parseDocument } from './document';
import { asJson, testDocument } from './testing';

const hostileNames: [string, string][] = [
  ['a newline (legal on Linux and macOS)', 'city\nmodel.glb'],
  ['a tab, an escape and DEL', '\tcity\u001b[31m\u007f.glb'],
  ['C1 controls', 'city\u0085\u009b.glb'],
  ['only control characters', '\u0000\u0001\n'],
  ['300 characters', `${'a'.repeat(296)}.glb`],
  ['300 characters with a newline', `${'b\n'.repeat(150)}.gltf`],
  ['a long name ending in an astral character', `${'c'.repeat(254)}😀😀`],
];

describe('scene file names', () => {
  it.each(hostileNames)('cleans %s into a name the validator accepts, and a document holding it reads back', (_what, name) => {
    const clean = sanitizeSceneFileName(name);
    expect(isValidSceneFileName(clean)).toBe(true);
    expect(clean.length).toBeLessThanOrEqual(LIMITS.maxFileNameLength);
    expect(clean).not.toMatch(/\p{Cc}/u);
    const doc = { ...testDocument(), scene: { kind: 'file' as const, name: clean, sha256: 'a'.repeat(64) } };
    expect(parseDocument(asJson(doc))).toEqual({ ok: true, document: doc });
  });

  it('keeps the extension and whole characters when it cuts a long name', () => {
    expect(sanitizeSceneFileName(`${'a'.repeat(296)}.glb`)).toBe(`${'a'.repeat(251)}.glb`);
    expect(sanitizeSceneFileName(`${'c'.repeat(254)}😀😀`)).toBe('c'.repeat(254));
    expect(sanitizeSceneFileName('city\nmodel.glb')).toBe('citymodel.glb');
    expect(sanitizeSceneFileName('\n')).toBe(FALLBACK_SCENE_FILE_NAME);
  });

  it('leaves an ordinary name alone', () => {
    for (const name of ['tabletop.glb', 'Straße & Café (v2).gltf', 'x']) expect(sanitizeSceneFileName(name)).toBe(name);
  });

  it('the validator still refuses what the editor would have stored unchecked', () => {
    expect(isValidSceneFileName('city\nmodel.glb')).toBe(false);
    expect(isValidSceneFileName('a'.repeat(LIMITS.maxFileNameLength + 1))).toBe(false);
    expect(isValidSceneFileName('')).toBe(false);
  });

  it('refuses C1 controls and bidirectional overrides, which the editor strips (U+0085, U+009B, U+202E)', () => {
    for (const name of ['city\u0085.glb', 'city\u009b31m.glb', 'gpj\u202e.exe', 'a\u2066b.glb', 'a\u200fb.glb']) {
      expect(isValidSceneFileName(name), JSON.stringify(name)).toBe(false);
      expect(isValidSceneFileName(sanitizeSceneFileName(name)), JSON.stringify(name)).toBe(true);
    }
    const doc = { ...testDocument(), scene: { kind: 'file' as const, name: 'gpj\u202e.exe', sha256: 'a'.repeat(64) } };
    const parsed = parseDocument(asJson(doc));
    expect(parsed.ok).toBe(false);
    expect(parsed.ok ? [] : parsed.issues.map((i) => i.path)).toEqual(['scene.name']);
  });
});
