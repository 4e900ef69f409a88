import { normalize } from 'node:path';
import { describe, expect, test } from 'vitest';
import * as THREE from 'three';
import { eyeOf, type Keyframe, type Settings } from '../../web/headless/model/document';
import type { PathSampler } from '../../web/headless/export/exportDocument';
import { parseBakedCsv } from '../../web/headless/export/baked';
import { parseGsc } from '../../web/headless/export/gsc';
import { parseNerfstudioCameraPath } from '../../web/headless/export/nerfstudio';
import { at } from '../../web/headless/export/testing/access';
import { editorLikeDocument } from '../../web/headless/export/testing/documents';
import { EXIT_INVALID, EXIT_IO, EXIT_OK, runExport, type CliIo } from './exportCommand';

/** Test double for the wasm core: piecewise-linear eye/POI/FOV with a three.js look-at rotation. */
const lerpSampler: PathSampler = {
  samplePath(keys: readonly Keyframe[], _settings: Settings, times: Float64Array): Float64Array {
    const out = new Float64Array(times.length * 13);
    const m = new THREE.Matrix4();
    const q = new THREE.Quaternion();
    times.forEach((t, i) => {
      const j = Math.min(keys.findIndex((k) => k.time > t) - 1, keys.length - 2);
      const a = at(keys, j < 0 ? keys.length - 2 : j, 'keyframe');
      const b = at(keys, (j < 0 ? keys.length - 2 : j) + 1, 'keyframe');
      const u = (t - a.time) / (b.time - a.time);
      const mix = (x: number[], y: number[]) => x.map((c, k) => c + u * (at(y, k) - c));
      const eye = mix(eyeOf(a), eyeOf(b));
      const poi = mix(a.poi, b.poi);
      m.lookAt(new THREE.Vector3(...eye), new THREE.Vector3(...poi), new THREE.Vector3(...mix(a.up, b.up)));
      q.setFromRotationMatrix(m);
      const fov = THREE.MathUtils.degToRad(a.fov + u * (b.fov - a.fov));
      out.set([t, ...eye, ...poi, q.x, q.y, q.z, q.w, 1, fov], i * 13);
    });
    return out;
  },
};

function fakeIo(files: Record<string, string>, core: () => PathSampler = () => lerpSampler) {
  const written = new Map<string, string | Uint8Array>();
  const out: string[] = [];
  const err: string[] = [];
  const read = (p: string) => {
    const text = Object.hasOwn(files, p) ? files[p] : undefined;
    if (text === undefined) throw new Error(`ENOENT: no such file '${p}'`);
    return text;
  };
  const io: CliIo = {
    fileSize: (p) => new TextEncoder().encode(read(p)).length,
    readText: read,
    writeFile: (p, parts) => {
      if (p.startsWith('/readonly/')) throw new Error('EACCES');
      const list = [...parts];
      const content = list.every((c) => typeof c === 'string') ? list.join('') : (list[0] as Uint8Array);
      written.set(p, content);
      return typeof content === 'string' ? new TextEncoder().encode(content).length : content.length;
    },
    samePath: (a, b) => normalize(a) === normalize(b),
    loadCore: core,
    out: (l) => out.push(l),
    err: (l) => err.push(l),
  };
  return { io, written, out, err };
}

const project = JSON.stringify(editorLikeDocument(4));

describe('export CLI', () => {
  test('writes each format with one summary line', () => {
    for (const format of ['glb', 'gltf', 'csv', 'json', 'gsc']) {
      const f = fakeIo({ 'p.json': project });
      expect(runExport(['p.json', '--format', format, '--fps', '24'], f.io), f.err.join('\n')).toBe(EXIT_OK);
      const name = format === 'json' ? 'p.baked.json' : `p.${format}`;
      expect([...f.written.keys()]).toEqual([name]);
      expect(f.out).toHaveLength(1);
      expect(f.out[0]).toMatch(new RegExp(`^wrote ${name.replace('.', '\\.')}: ${format}, \\d+ frames at 24 fps`));
    }
  });

  test('frames cover the document at --fps; --out and --origin-shift are honoured', () => {
    const f = fakeIo({ 'p.json': project });
    expect(runExport(['p.json', '--format', 'csv', '--out', 'x.csv', '--fps', '10'], f.io)).toBe(EXIT_OK);
    const parsed = parseBakedCsv(f.written.get('x.csv') as string);
    if (!parsed.ok) throw new Error(parsed.message);
    const doc = editorLikeDocument(4);
    expect(parsed.frames).toHaveLength(Math.floor((at(doc.keyframes, 3).time - at(doc.keyframes, 0).time) * 10) + 1);
    expect(at(parsed.frames, 0).eye).toEqual(eyeOf(at(doc.keyframes, 0)));
    expect(at(parsed.frames, 1).time).toBeCloseTo(0.1, 12);
    const g = fakeIo({ 'p.json': project });
    expect(runExport(['p.json', '--format', 'gltf', '--origin-shift'], g.io)).toBe(EXIT_OK);
    expect(runExport(['p.json', '--format', 'csv'], g.io)).toBe(EXIT_OK);
    const sameFps = parseBakedCsv(g.written.get('p.csv') as string);
    if (!sameFps.ok) throw new Error(sameFps.message);
    // The origin is the POI of the last exported frame.
    expect(JSON.parse(g.written.get('p.gltf') as string).nodes[0].extras.originShift).toEqual(sameFps.frames.at(-1)!.poi);
    const h = fakeIo({ 'p.json': project });
    expect(runExport(['p.json', '--format', 'gsc', '--unit-scale', '0.001'], h.io)).toBe(EXIT_OK);
    const gsc = parseGsc(h.written.get('p.gsc') as string);
    expect(gsc.ok && at(gsc.rows, 0).position[0]).toBeCloseTo(eyeOf(at(doc.keyframes, 0))[0] * 1e-3, 12);
  });

  test('bad arguments and invalid documents exit 2 with a message naming the problem', () => {
    const cases: [string[], RegExp][] = [
      [[], /missing <project.json>/],
      [['p.json'], /missing --format/],
      [['p.json', '--format', 'fbx'], /--format must be one of/],
      [['p.json', '--format', 'glb', '--fps', '-3'], /--fps needs a positive number/],
      [['p.json', '--format', 'glb', '--fps', '0x10'], /--fps needs a positive number from 1 to 240 \(a plain decimal\), got "0x10"/],
      [['p.json', '--format', 'glb', '--fps', '241'], /--fps needs a positive number from 1 to 240/],
      [['p.json', '--format', 'glb', '--fps', '0.5'], /--fps needs a positive number from 1 to 240/],
      [['p.json', '--format', 'glb', '--fps', 'Infinity'], /--fps needs a positive number/],
      [['p.json', '--format', 'glb', '--fps', '1e'], /--fps needs a positive number/],
      [['p.json', '--format', 'glb', '--fps', ' 30'], /--fps needs a positive number/],
      [['p.json', '--format', 'gsc', '--unit-scale', '1e31'], /--unit-scale needs a positive number from 1e-30 to 1e\+30/],
      [['p.json', '--format', 'gsc', '--unit-scale', '0b1'], /--unit-scale needs a positive number/],
      [['p.json', '--format', 'json', '--out', 'p.json'], /--out p\.json is the project file itself/],
      [['p.json', '--format', 'json', '--out', './sub/../p.json'], /is the project file itself/],
      [['p.json', '--format', 'glb', '--fps'], /--fps needs a value/],
      [['p.json', '--format', 'glb', '--bogus'], /unknown option --bogus/],
      [['bad.json', '--format', 'glb'], /not JSON/],
      [['invalid.json', '--format', 'glb'], /keyframes\[1\]\.fov/],
      [['one.json', '--format', 'glb'], /at least 2/],
    ];
    const one = editorLikeDocument(1);
    const invalid = editorLikeDocument(3);
    at(invalid.keyframes, 1).fov = 500;
    for (const [argv, pattern] of cases) {
      const f = fakeIo({ 'p.json': project, 'bad.json': '{oops', 'invalid.json': JSON.stringify(invalid), 'one.json': JSON.stringify(one) });
      expect(runExport(argv, f.io), argv.join(' ')).toBe(EXIT_INVALID);
      expect(f.err.join('\n'), argv.join(' ')).toMatch(pattern);
      expect(f.written.size).toBe(0);
    }
  });

  test('I/O failures exit 1', () => {
    const missing = fakeIo({});
    expect(runExport(['nope.json', '--format', 'glb'], missing.io)).toBe(EXIT_IO);
    expect(missing.err[0]).toMatch(/cannot read nope.json: ENOENT/);
    const readonly = fakeIo({ 'p.json': project });
    expect(runExport(['p.json', '--format', 'glb', '--out', '/readonly/x.glb'], readonly.io)).toBe(EXIT_IO);
    expect(readonly.err[0]).toMatch(/cannot write \/readonly\/x.glb: EACCES/);
    const noCore = fakeIo({ 'p.json': project }, () => { throw new Error('ENOENT optflowcam_core_bg.wasm'); });
    expect(runExport(['p.json', '--format', 'glb'], noCore.io)).toBe(EXIT_IO);
    expect(noCore.err[0]).toMatch(/build-core/);
  });
});

describe('export CLI: bounded, strict, never a non-finite number', () => {
  test('plain decimals within the document range are read as written', () => {
    for (const [fps, frames] of [['29.97', 2], ['2.4e2', 2], ['+24', 2], ['1', 2]] as const) {
      const f = fakeIo({ 'p.json': JSON.stringify({ ...editorLikeDocument(2), keyframes: editorLikeDocument(2).keyframes.map((k, i) => ({ ...k, time: i / Number(fps) })) }) });
      expect(runExport(['p.json', '--format', 'csv', '--fps', fps], f.io), f.err.join('\n')).toBe(EXIT_OK);
      expect(f.out[0]).toMatch(new RegExp(`${frames} frames at ${Number(fps)} fps`));
    }
  });

  test('an invalid document with a thousand problems lists the first 20 and counts the rest', () => {
    const doc = editorLikeDocument(1000);
    for (const k of doc.keyframes) k.fov = 500;
    const f = fakeIo({ 'p.json': JSON.stringify(doc) });
    expect(runExport(['p.json', '--format', 'csv'], f.io)).toBe(EXIT_INVALID);
    expect(f.err).toHaveLength(22);
    expect(f.err.at(-1)).toBe('  … and 980 more problems');
  });

  test('a path without a valid camera somewhere exits 2 with the place and writes nothing', () => {
    const nanCore: PathSampler = {
      samplePath: (keys, settings, times) => {
        const out = lerpSampler.samplePath(keys, settings, times);
        out.fill(Number.NaN, 13 * 3 + 1, 13 * 4);
        return out;
      },
    };
    const f = fakeIo({ 'p.json': project }, () => nanCore);
    expect(runExport(['p.json', '--format', 'gltf'], f.io)).toBe(EXIT_INVALID);
    expect(f.err[0]).toMatch(/^error: cannot export p\.json: the interpolation gives no valid camera at 0\.100 s, between keyframes A and B/);
    expect(f.written.size).toBe(0);
  });

  test('an export over the frame limit is refused before sampling', () => {
    const doc = editorLikeDocument(2);
    doc.keyframes[1]!.time = 1e6;
    const f = fakeIo({ 'p.json': JSON.stringify(doc) }, () => ({ samplePath: () => { throw new Error('sampled'); } }));
    expect(runExport(['p.json', '--format', 'csv', '--fps', '240'], f.io)).toBe(EXIT_INVALID);
    expect(f.err[0]).toMatch(/240,000,001 frames .*at most 1,000,000 frames/);
  });
});

describe('export CLI: --format nerfstudio', () => {
  test('writes a camera_path.json ns-render reads, --render-height sets its size; the option is refused for other formats', () => {
    const f = fakeIo({ 'p.json': project });
    expect(runExport(['p.json', '--format', 'nerfstudio', '--fps', '24', '--render-height', '720'], f.io), f.err.join('\n')).toBe(EXIT_OK);
    expect([...f.written.keys()]).toEqual(['p.camera_path.json']);
    expect(f.out[0]).toMatch(/^wrote p\.camera_path\.json: nerfstudio, \d+ frames at 24 fps/);
    const parsed = parseNerfstudioCameraPath(f.written.get('p.camera_path.json') as string);
    if (!parsed.ok) throw new Error(parsed.message);
    const doc = editorLikeDocument(4);
    expect(parsed.path.render_height).toBe(720);
    expect(parsed.path.render_width).toBe(1280);
    expect(parsed.path.camera_path).toHaveLength(Math.floor((at(doc.keyframes, 3).time - at(doc.keyframes, 0).time) * 24) + 1);
    expect(parsed.path.keyframes).toHaveLength(4);
    const first = at(parsed.path.camera_path, 0).camera_to_world;
    expect([first[3], first[7], first[11]]).toEqual(eyeOf(at(doc.keyframes, 0)));
    for (const [argv, pattern] of [
      [['p.json', '--format', 'glb', '--render-height', '720'], /--render-height is for --format nerfstudio/],
      [['p.json', '--format', 'nerfstudio', '--render-height', '1.5'], /--render-height needs a whole number of at least 2/],
      [['p.json', '--format', 'nerfstudio', '--render-height', '20000'], /--render-height is at most 16384 pixels/],
    ] as [string[], RegExp][]) {
      const g = fakeIo({ 'p.json': project });
      expect(runExport(argv, g.io), argv.join(' ')).toBe(EXIT_INVALID);
      expect(g.err.join('\n')).toMatch(pattern);
    }
  });
});
