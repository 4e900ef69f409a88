/**
 * `npm run render` from a shell: a sample document becomes an MP4 that a real decoder reads
 * with the document's frame count; bad options exit 2 with a message before any browser
 * starts. (The command's decisions are unit-tested in cli/renderCommand.test.ts.)
 */
import { spawn, spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { expect, test } from '@playwright/test';
import { unzipSync } from 'fflate';
import { demux, probe, requireFfmpeg } from './media';
import { decodePng } from './pixels';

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

test('npm run render: the look flags reach the renderer (portrait, Keep, supersampling, motion blur; 360° transparent WebM)', async () => {
  test.slow(); // two renders, each starting vite and Chromium
  requireFfmpeg();
  const project = projectFile('fig4-gap');
  const zip = join(OUT, 'portrait.zip');
  const portrait = await render([project, '--out', zip, '--size', '216x384', '--aspect-keep', 'horizontal', '--supersample', '2', '--motion-blur', '180', '--subframes', '4', '--frames', '50:51']);
  expect(portrait.code, portrait.stderr).toBe(0);
  expect(portrait.stdout).toMatch(/^wrote .*portrait\.zip: PNG sequence \(\.zip\) 216×384, 2× supersampling, motion blur 180° × 4 sub-frames, frames 50–51 of 0–100/);
  expect(portrait.stderr).toMatch(/warning: 216x384 is not the document's aspect .*keeps the horizontal FOV/);
  const entries = unzipSync(new Uint8Array(readFileSync(zip)));
  expect(Object.keys(entries).sort()).toEqual(['frame_0050.png', 'frame_0051.png']);
  const png = decodePng(Buffer.from(entries['frame_0050.png']!));
  expect([png.width, png.height]).toEqual([216, 384]);

  const webm = join(OUT, 'tour-360.webm');
  const sphere = await render([project, '--out', webm, '--projection', 'equirect', '--size', '256x128', '--background', 'transparent', '--frames', '0:2']);
  expect(sphere.code, sphere.stderr).toBe(0);
  expect(sphere.stdout).toMatch(/WebM \(VP9\) 256×128, 360° equirectangular, transparent background, frames 0–2/);
  const probed = spawnSync('ffprobe', ['-v', 'error', '-select_streams', 'v:0', '-show_entries', 'stream=width,height:stream_side_data:stream_tags', '-of', 'json', webm], { encoding: 'utf8' });
  const stream = JSON.parse(probed.stdout).streams[0];
  expect(stream).toMatchObject({ width: 256, height: 128 });
  expect(stream.side_data_list).toContainEqual(expect.objectContaining({ side_data_type: 'Spherical Mapping', projection: 'equirectangular' }));
  expect(stream.tags).toMatchObject({ alpha_mode: '1' });
});

test('bad look flags exit 2 with a message and write nothing', async () => {
  const project = projectFile('fig4-gap');
  const out = join(OUT, 'never.mp4');
  const cases: [string[], RegExp][] = [
    [['--aspect-keep', 'diagonal'], /error: --aspect-keep must be one of vertical, horizontal; got "diagonal"/],
    [['--background', 'glass'], /error: --background must be one of scene, transparent; got "glass"/],
    [['--background', 'transparent'], /error: MP4 \(H\.264\) has no alpha channel, so it cannot be transparent; choose WebM \(VP9\) or PNG sequence/],
    [['--supersample', '3'], /error: --supersample must be one of 1, 2, 4; got "3"/],
    [['--motion-blur', '361'], /error: --motion-blur must be a number from 0 to 360; got "361"/],
    [['--motion-blur', '180', '--subframes', '65'], /error: --subframes must be a whole number from 4 to 64; got "65"/],
    [['--subframes', '8'], /error: --subframes needs motion blur/],
    [['--projection', 'fisheye'], /error: --projection must be one of perspective, equirect; got "fisheye"/],
    [['--projection', 'equirect', '--size', '1920x1080'], /error: a 360° equirectangular picture is twice as wide as high/],
  ];
  for (const [args, message] of cases) {
    const run = await render([project, '--out', out, ...args]);
    expect(run.code, `${args.join(' ')}\n${run.stderr}`).toBe(2);
    expect(run.stderr).toMatch(message);
  }
  expect(existsSync(out)).toBe(false);
});

test('npm run render -- doc.json --scene capture.spz renders a splat scene, each frame after its sort', async () => {
  test.slow(); // starts vite and Chromium; SwiftShader draws the garden's splats on the CPU
  const project = projectFile('garden');
  const zip = join(OUT, 'garden.zip');
  const run = await render([project, '--scene', join(ROOT, 'public', 'scenes', 'garden.spz'), '--out', zip, '--size', '320x180', '--frames', '0:1']);
  expect(run.code, run.stderr).toBe(0);
  expect(run.stdout).toMatch(/^wrote .*garden\.zip: PNG sequence \(\.zip\) 320×180, frames 0–1 of 0–/);
  const entries = unzipSync(new Uint8Array(readFileSync(zip)));
  expect(Object.keys(entries).sort()).toEqual(['frame_0000.png', 'frame_0001.png']);
  for (const name of Object.keys(entries)) {
    const png = decodePng(Buffer.from(entries[name]!));
    expect([png.width, png.height]).toEqual([320, 180]);
    // The garden fills the frame with texture (boulder, grass, hedge); a frame without splats is the flat background.
    let sum = 0;
    let sumSq = 0;
    let count = 0;
    for (let i = 0; i < png.rgba.length; i += 4) {
      for (let c = 0; c < 3; c++) {
        const v = png.rgba[i + c]!;
        sum += v;
        sumSq += v * v;
        count++;
      }
    }
    const mean = sum / count;
    expect(Math.sqrt(sumSq / count - mean * mean), `${name}: pixel spread`).toBeGreaterThan(20);
  }
});
