/**
 * A version-2 document plays exactly as before once migrated to version 3: for every
 * sample scene's default document, in every version-2 timing (keyframes / constant
 * speed × no ease / "Ease in/out"), open and as a loop (settings.loop), the baked CSV
 * after migration is byte for byte the version-2 editor's. The reference digests
 * (testing/v2BakedCsv.json) were written by the version-2 editor itself (main at commit
 * 1e73879, the last version-2 main; see its `generatedBy`), exporting the same documents
 * with the same core.
 */
import { createHash } from 'node:crypto';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { loadTestCore } from '../analysis/testing';
import { parseDocument } from '../model/document';
import { exportDocument, exportText } from './exportDocument';

interface Reference {
  scene: string;
  mode: 'keyframes' | 'constant-speed';
  ease: 'none' | 'in-out';
  loop?: { closing: number };
  frames: number;
  sha256: string;
}

const root = fileURLToPath(new URL('../../../', import.meta.url));
const fixture = JSON.parse(readFileSync(`${root}web/headless/export/testing/v2BakedCsv.json`, 'utf8')) as { generatedBy: string; cases: Reference[] };
const core = loadTestCore();

describe('version 2 → 3 migration keeps the timing: bit-equal baked CSV', () => {
  it('covers every sample scene in every version-2 timing', () => {
    const scenes = JSON.parse(readFileSync(`${root}public/scenes/index.json`, 'utf8')) as { scenes?: { id: string }[] } | { id: string }[];
    const ids = (Array.isArray(scenes) ? scenes : scenes.scenes ?? []).map((s) => s.id).sort();
    expect([...new Set(fixture.cases.map((c) => c.scene))].sort()).toEqual(ids);
    expect(fixture.cases).toHaveLength(ids.length * 8);
  });

  it.each(fixture.cases.map((c) => ({ ...c, shape: c.loop ? `loop ${c.loop.closing} s` : 'open' })))('$scene, $shape, $mode, ease $ease: $frames frames, same bytes', ({ scene, mode, ease, loop, frames, sha256 }) => {
    const manifest = JSON.parse(readFileSync(`${root}public/scenes/${scene}.json`, 'utf8')) as { document: Record<string, any> };
    const v2 = JSON.parse(JSON.stringify(manifest.document));
    v2.version = 2;
    v2.settings.timing = { mode, ease };
    if (loop) v2.settings.loop = loop;
    const result = parseDocument(v2);
    expect(result.ok && result.migratedFrom).toBe(2);
    if (!result.ok) return;
    const keys = result.document.keyframes;
    expect(result.document.settings.loop).toEqual(loop);
    expect(keys[0]!.easeOut).toBe(ease === 'in-out' ? 1 : undefined);
    // The arrival at the end eases in: the last keyframe's, or a loop's end (keyframe 0 again).
    expect((loop ? keys[0]! : keys[keys.length - 1]!).easeIn).toBe(ease === 'in-out' ? 1 : undefined);
    if (loop) expect(keys[keys.length - 1]!.easeIn).toBeUndefined();
    const csv = exportText(exportDocument(result.document, core, 'csv'));
    expect(csv.split('\n').length - 2).toBe(frames);
    expect(createHash('sha256').update(csv).digest('hex')).toBe(sha256);
  });
});
