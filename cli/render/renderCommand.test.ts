/**
 * runRender's decisions before and after the browser: exit codes, messages, the job it
 * hands over. The browser part is a test double here; e2e/render-cli.spec.ts runs the real one.
 */
import { describe, expect, it } from 'vitest';
import { loadTestCore, sceneDocument } from '../../web/headless/analysis/testing';
import type { PathSampler } from '../../web/headless/export/exportDocument';
import { EXIT_FAILURE, EXIT_INVALID, EXIT_OK, runRender, type BrowserJob, type RenderIo } from './renderCommand';

const core = loadTestCore();
const FIG4 = JSON.stringify(sceneDocument('fig4-gap'));

function fakeIo(files: Record<string, string>, options: { render?: (job: BrowserJob) => Promise<number>; unwritable?: boolean; core?: () => PathSampler } = {}) {
  const out: string[] = [];
  const err: string[] = [];
  const jobs: BrowserJob[] = [];
  const progress: string[] = [];
  const io: RenderIo = {
    fileSize: (p) => {
      if (!Object.hasOwn(files, p)) throw new Error(`ENOENT: no such file, open '${p}'`);
      return new TextEncoder().encode(files[p]!).length;
    },
    readText: (p) => {
      if (!Object.hasOwn(files, p)) throw new Error(`ENOENT: no such file, open '${p}'`);
      return files[p]!;
    },
    checkReadable: (p) => {
      if (!Object.hasOwn(files, p)) throw new Error(`ENOENT: no such file, open '${p}'`);
    },
    checkWritable: (p) => {
      if (options.unwritable) throw new Error(`EACCES: permission denied, '${p}'`);
    },
    loadCore: options.core ?? (() => core),
    render: async (job, report) => {
      jobs.push(job);
      report({ done: 1, total: 2, fps: 4, secondsLeft: 0.25 });
      return (options.render ?? (async () => 1234))(job);
    },
    out: (l) => out.push(l),
    err: (l) => err.push(l),
    progress: (t) => progress.push(t),
  };
  return { io, out, err, jobs, progress };
}

describe('runRender', () => {
  it('renders a valid project: the browser gets the document, the format, the size and the frames', async () => {
    const { io, out, jobs, progress } = fakeIo({ 'fig4.json': FIG4 });
    expect(await runRender(['fig4.json', '--out', 'flight.mp4', '--size', '640x360'], io)).toBe(EXIT_OK);
    expect(jobs).toHaveLength(1);
    expect(jobs[0]).toMatchObject({ documentText: FIG4, format: 'mp4-avc', size: { width: 640, height: 360 }, range: { first: 0, last: 100 }, quality: 'high', showPaths: false, fileName: 'flight.mp4', scenePath: null, out: 'flight.mp4' });
    expect(progress).toContain('rendering flight.mp4: 1 / 2 frames · 4.0 fps · 0 s left');
    expect(out.at(-1)).toMatch(/^wrote flight\.mp4: MP4 \(H\.264\) 640×360, frames 0–100 of 0–100, 101 frames at 30 fps \(3\.37 s\), 0\.00 MB in /);
  });

  it('exits 2 with a message for bad options, an invalid project or a path the core rejects', async () => {
    const bad = { ...JSON.parse(FIG4), keyframes: [JSON.parse(FIG4).keyframes[0]] };
    const cases: [string[], RegExp][] = [
      [['fig4.json', '--codec', 'hevc'], /--codec must be one of avc, vp9, av1/],
      [['fig4.json', '--frames', '0:500'], /--frames 0:500: frames run from 0 to 100/],
      [['notjson.json'], /is not JSON/],
      [['invalid.json'], /is not a valid camera document/],
      [['one-key.json'], /cannot render one-key\.json: the document has 1 keyframe/],
    ];
    for (const [argv, message] of cases) {
      const { io, err, jobs } = fakeIo({ 'fig4.json': FIG4, 'notjson.json': '{', 'invalid.json': '{"format": "optflowcam-document", "version": 1}', 'one-key.json': JSON.stringify(bad) });
      expect(await runRender(argv, io), argv.join(' ')).toBe(EXIT_INVALID);
      expect(err.join('\n')).toMatch(message);
      expect(jobs, 'no browser for a bad call').toEqual([]);
    }
  });

  it('exits 1 when the project or the scene cannot be read, the output not written, or the browser fails', async () => {
    const missing = fakeIo({});
    expect(await runRender(['nowhere.json'], missing.io)).toBe(EXIT_FAILURE);
    expect(missing.err[0]).toMatch(/cannot read nowhere\.json: ENOENT/);
    const scene = fakeIo({ 'fig4.json': FIG4 });
    expect(await runRender(['fig4.json', '--scene', 'gone.glb'], scene.io)).toBe(EXIT_FAILURE);
    expect(scene.err[0]).toMatch(/cannot read the scene gone\.glb/);
    const unwritable = fakeIo({ 'fig4.json': FIG4 }, { unwritable: true });
    expect(await runRender(['fig4.json', '--out', '/root/x.mp4'], unwritable.io)).toBe(EXIT_FAILURE);
    expect(unwritable.err[0]).toMatch(/cannot write \/root\/x\.mp4: EACCES/);
    const broken = fakeIo({ 'fig4.json': FIG4 }, { render: async () => Promise.reject(new Error('this browser cannot encode MP4 (H.264) at 3840×2160')) });
    expect(await runRender(['fig4.json', '--size', '2160p'], broken.io)).toBe(EXIT_FAILURE);
    expect(broken.err.at(-1)).toBe('error: the render failed: this browser cannot encode MP4 (H.264) at 3840×2160');
    const noCore = fakeIo({ 'fig4.json': FIG4 }, { core: () => { throw new Error('no wasm'); } });
    expect(await runRender(['fig4.json'], noCore.io)).toBe(EXIT_FAILURE);
  });
});
