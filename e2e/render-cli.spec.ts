/**
 * `npm run render` from a shell: a sample document becomes an MP4 that a real decoder reads
 * with the document's frame count; bad options exit 2 with a message before any browser
 * starts. (The command's decisions are unit-tested in cli/renderCommand.test.ts.)
 */
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test } from '@playwright/test';
import { demux, probe, requireFfmpeg } from './media';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const OUT = join(ROOT, 'test-results', 'render-cli');

interface Run {
  code: number | null;
  stdout: string;
  stderr: string;
}

/** Runs `npm run render -- …`'s command (node cli/run.mjs render) and collects its output. */
function render(args: string[]): Promise<Run> {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, ['cli/run.mjs', 'render', ...args], { cwd: ROOT, stdio: ['ignore', 'pipe', 'pipe'] });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => (stdout += d));
    child.stderr.on('data', (d) => (stderr += d));
    child.on('error', reject);
    child.on('close', (code) => resolve({ code, stdout, stderr }));
  });
}

/** A sample scene's default document, written as a project file. */
function projectFile(id: string): string {
  const manifest = JSON.parse(readFileSync(join(ROOT, 'public', 'scenes', `${id}.json`), 'utf8')) as { document: unknown };
  const path = join(OUT, `${id}.json`);
  writeFileSync(path, `${JSON.stringify(manifest.document, null, 2)}\n`);
  return path;
}

test.beforeAll(() => {
  rmSync(OUT, { recursive: true, force: true });
  mkdirSync(OUT, { recursive: true });
});

test('npm run render writes a readable MP4 with the document\'s frame count', async () => {
  test.slow(); // starts vite and Chromium, then renders 101 frames in SwiftShader
  requireFfmpeg();
  const project = projectFile('fig4-gap');
  const out = join(OUT, 'flight.mp4');
  const run = await render([project, '--out', out, '--size', '320x180']);
  expect(run.code, run.stderr).toBe(0);
  expect(run.stdout).toMatch(/^wrote .*flight\.mp4: MP4 \(H\.264\) 320×180, frames 0–100 of 0–100, 101 frames at 30 fps \(3\.37 s\)/);
  expect(run.stderr).toMatch(/rendering .*flight\.mp4: 101 \/ 101 frames/);
  const facts = await demux(new Uint8Array(readFileSync(out)));
  expect(facts).toMatchObject({ format: 'MP4', codec: 'avc', width: 320, height: 180, packets: 101 });
  expect(probe(out)).toMatchObject({ codec: 'h264', width: 320, height: 180, frames: 101 });
  // Only the finished file is left (the download was saved under a temporary name, then renamed).
  expect(readdirSync(OUT).filter((f) => f.includes('flight'))).toEqual(['flight.mp4']);
});

test('bad options and invalid projects exit 2 with a message, and write nothing', async () => {
  const project = projectFile('fig4-gap');
  const broken = join(OUT, 'broken.json');
  writeFileSync(broken, '{"format": "optflowcam-document", "version": 1, "keyframes": "none"}');
  const cases: [string[], RegExp][] = [
    [[project, '--codec', 'hevc'], /error: --codec must be one of avc, vp9, av1; got "hevc"/],
    [[project, '--size', '641x360'], /error: video sizes must be even/],
    [[project, '--frames', '90:200', '--out', join(OUT, 'x.mp4')], /error: --frames 90:200: frames run from 0 to 100/],
    [[project, '--out', join(OUT, 'x.gif')], /error: --out must end in \.mp4, \.webm or \.zip/],
    [[project, '--format', 'mp4', '--codec', 'vp9'], /error: --format mp4 cannot hold --codec vp9/],
    [[broken], /is not a valid camera document:\n[^]*  keyframes: Must be a list of keyframes/],
  ];
  for (const [args, message] of cases) {
    const run = await render(args);
    expect(run.code, `${args.join(' ')}\n${run.stderr}`).toBe(2);
    expect(run.stderr).toMatch(message);
  }
  expect(existsSync(join(OUT, 'x.mp4'))).toBe(false);
  const missing = await render([join(OUT, 'nowhere.json')]);
  expect(missing.code).toBe(1);
  expect(missing.stderr).toMatch(/error: cannot read .*nowhere\.json/);
});
