import { describe, expect, test } from 'vitest';
import { loadNodeCore } from '../checkout';
import { exportBytes, exportDocument } from '../../web/headless/export/exportDocument';
import { parseDocumentText } from '../../web/headless/model/parseText';
import { editorLikeDocument } from '../../web/headless/export/testing/documents';
import { EXIT_INVALID, EXIT_IO, EXIT_OK } from '../args';
import { runImport, type ImportIo } from './importCommand';
import { findPycolmap, inCi, orbitSpec, writeCapture } from '../../web/headless/import/testing/pycolmap';

const core = loadNodeCore();
// Keyframes on frames (a recording can return keyframes only where it has samples).
const source = editorLikeDocument(4);
const doc = { ...source, keyframes: source.keyframes.map((k) => ({ ...k, time: Math.round(k.time * 30) / 30 })) };
const glb = exportBytes(exportDocument(doc, core, 'glb'));
const csv = exportBytes(exportDocument(doc, core, 'csv'));

function fakeIo(files: Record<string, Uint8Array>) {
  const written = new Map<string, string>();
  const out: string[] = [];
  const err: string[] = [];
  const io: ImportIo = {
    readBytes: (p) => {
      const bytes = files[p];
      if (!bytes) throw new Error(`ENOENT: no such file '${p}'`);
      return bytes;
    },
    listFolder: (p) => {
      const prefix = `${p.replace(/\/+$/, '')}/`;
      const inside = Object.keys(files).filter((f) => f.startsWith(prefix)).map((f) => f.slice(prefix.length));
      return inside.length > 0 ? inside : null;
    },
    writeFile: (p, c) => {
      if (p.startsWith('/readonly/')) throw new Error('EACCES');
      written.set(p, c);
    },
    loadCore: () => core,
    out: (l) => out.push(l),
    err: (l) => err.push(l),
  };
  return { io, written, out, err };
}

describe('import CLI', () => {
  test('a glTF export comes back as a project with its keyframe count, one summary line', () => {
    const f = fakeIo({ 'shot.glb': glb });
    expect(runImport(['shot.glb'], f.io), f.err.join('\n')).toBe(EXIT_OK);
    const parsed = parseDocumentText(f.written.get('shot.project.json')!);
    if (!parsed.ok) throw new Error(parsed.reason);
    expect(parsed.document.keyframes).toHaveLength(doc.keyframes.length);
    expect(parsed.document.settings.fps).toBe(30);
    expect(f.out).toHaveLength(1);
    expect(f.out[0]).toMatch(/^wrote shot\.project\.json: 4 keyframes from \d+ frames at 30 fps .* within the tolerance 0\.00025$/);
    expect(f.err.join('\n')).toMatch(/POI: where the view rays/);
  });

  test('--tolerance, --max-keys and --out are honoured; CSV keeps its POIs', () => {
    const f = fakeIo({ 'c.csv': csv });
    expect(runImport(['c.csv', '--out', 'p.json', '--max-keys', '2', '--tolerance', '1e-6'], f.io)).toBe(EXIT_OK);
    const parsed = parseDocumentText(f.written.get('p.json')!);
    expect(parsed.ok && parsed.document.keyframes.length).toBe(2);
    expect(f.out[0]).toMatch(/ABOVE the tolerance 0\.000001/);
    expect(f.err.join('\n')).toMatch(/--max-keys 2 stopped the fit/);
    const g = fakeIo({ 'c.csv': csv });
    expect(runImport(['c.csv', '--out', 'p.json'], g.io)).toBe(EXIT_OK);
    const exact = parseDocumentText(g.written.get('p.json')!);
    if (!exact.ok) throw new Error(exact.reason);
    expect(exact.document.keyframes.map((k) => k.time)).toEqual(doc.keyframes.map((k) => k.time));
    exact.document.keyframes.forEach((k, i) => {
      const want = doc.keyframes[i]!;
      for (const field of ['eyeOffset', 'poi'] as const) {
        const error = Math.hypot(...k[field].map((c, j) => c - want[field][j]!));
        expect(error, `keyframe ${i + 1} ${field}`).toBeLessThan(1e-12);
      }
    });
  });

  test('bad arguments and files that are no recording exit 2 and write nothing', () => {
    const cases: [string[], RegExp][] = [
      [[], /missing <recording>/],
      [['shot.glb', '--tolerance', '0'], /--tolerance needs a positive number/],
      [['shot.glb', '--max-keys', '1'], /--max-keys needs a whole number of at least 2/],
      [['shot.glb', '--max-keys', '5000'], /at most 1000/],
      [['shot.glb', '--camera', '2'], /has 1 animated camera/],
      [['shot.glb', '--bogus'], /unknown option --bogus/],
      [['project.json'], /a project document, not a recorded camera path; open it with Import JSON/],
      [['empty.glb'], /cannot import empty\.glb/],
      [['broken.csv'], /CSV header must be/],
    ];
    const files = {
      'shot.glb': glb,
      'project.json': new TextEncoder().encode(JSON.stringify(doc)),
      'empty.glb': exportBytes(exportDocument(doc, core, 'glb')),
      'broken.csv': new TextEncoder().encode('a,b\n1,2\n'),
    };
    files['empty.glb'] = files['empty.glb'].slice(0, 16);
    for (const [argv, pattern] of cases) {
      const f = fakeIo(files);
      expect(runImport(argv, f.io), argv.join(' ')).toBe(EXIT_INVALID);
      expect(f.err.join('\n'), argv.join(' ')).toMatch(pattern);
      expect(f.written.size).toBe(0);
    }
  });

  test('I/O failures exit 1', () => {
    const missing = fakeIo({});
    expect(runImport(['nope.glb'], missing.io)).toBe(EXIT_IO);
    expect(missing.err[0]).toMatch(/cannot read nope\.glb: ENOENT/);
    const readonly = fakeIo({ 'shot.glb': glb });
    expect(runImport(['shot.glb', '--out', '/readonly/p.json'], readonly.io)).toBe(EXIT_IO);
    expect(readonly.err.join('\n')).toMatch(/cannot write \/readonly\/p\.json: EACCES/);
  });
});

const python = findPycolmap();
if (!python && !inCi) console.warn('importCommand.test.ts (captures) skipped: no Python with pycolmap 4 (see web/headless/import/testing/pycolmap.ts)');

describe.runIf(python || inCi)('import CLI: capture cameras written by pycolmap', () => {
  const capture = python ? writeCapture(python, orbitSpec(60)) : null;
  const model = (kind: 'text' | 'binary') => Object.fromEntries(capture!.text.concat(capture!.binary).filter((f) => f.path.startsWith(`${kind}/`)).map((f) => [`sparse/0/${f.path.slice(kind.length + 1)}`, f.bytes]));

  test('a COLMAP model folder (binary) → project.json in the folder; its images.txt with --fps and --out (text)', () => {
    const f = fakeIo(model('binary'));
    expect(runImport(['sparse/0/'], f.io), f.err.join('\n')).toBe(EXIT_OK);
    const parsed = parseDocumentText(f.written.get('sparse/0/project.json')!);
    if (!parsed.ok) throw new Error(parsed.reason);
    expect(parsed.document.settings.fps).toBe(30);
    expect(f.out[0]).toMatch(/^wrote sparse\/0\/project\.json: \d+ keyframes from 60 frames at 30 fps \(1\.967 s\) of sparse\/0; worst deviation .*, within the tolerance 0\.01$/);
    expect(f.err.join('\n')).toMatch(/COLMAP model \(binary\): 60 registered images/);
    expect(f.err.join('\n')).toMatch(/the path departs from the raw poses by at most .* \(at frame_\d+\.jpg\), on average/);

    // The text model (17 digits) holds the binary's doubles: the same document.
    const g = fakeIo(model('text'));
    expect(runImport(['sparse/0/images.txt', '--out', 'doc.json'], g.io), g.err.join('\n')).toBe(EXIT_OK);
    const text = parseDocumentText(g.written.get('doc.json')!);
    if (!text.ok) throw new Error(text.reason);
    expect(text.document.keyframes).toEqual(parsed.document.keyframes);
    const h = fakeIo(model('text'));
    expect(runImport(['sparse/0/images.txt', '--fps', '24', '--out', 'doc.json'], h.io), h.err.join('\n')).toBe(EXIT_OK);
    const slower = parseDocumentText(h.written.get('doc.json')!);
    if (!slower.ok) throw new Error(slower.reason);
    expect(slower.document.settings.fps).toBe(24);
    expect(slower.document.keyframes.at(-1)!.time).toBeCloseTo(59 / 24, 12);
  });

  test('transforms.json, with --tolerance; --fps is refused for a recording with times', () => {
    const f = fakeIo({ 'transforms.json': capture!.transforms.bytes });
    expect(runImport(['transforms.json', '--tolerance', '1e-3'], f.io), f.err.join('\n')).toBe(EXIT_OK);
    expect(f.out[0]).toMatch(/^wrote transforms\.project\.json: \d+ keyframes from 60 frames at 30 fps .* within the tolerance 0\.001$/);
    const g = fakeIo({ 'shot.glb': glb });
    expect(runImport(['shot.glb', '--fps', '24'], g.io)).toBe(EXIT_INVALID);
    expect(g.err.join('\n')).toMatch(/--fps is for a capture's cameras/);
    const h = fakeIo({ 'empty/readme.md': new Uint8Array(1) });
    expect(runImport(['empty'], h.io)).toBe(EXIT_INVALID);
    expect(h.err.join('\n')).toMatch(/empty is a folder without a COLMAP model/);
  });
});
