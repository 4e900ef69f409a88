/**
 * Spherical metadata written into real files: ffmpeg makes small H.264 MP4s (index at the end,
 * and fast start with the index first) and a VP9 WebM; after withSphericalMetadata, ffprobe
 * shows "Spherical Mapping" side data (equirectangular) and ffmpeg still decodes every frame
 * and seeks. Needs ffmpeg/ffprobe: skipped with a message without them, a failure in CI.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { mp4SphericalBoxes, withSphericalMetadata } from './sphericalMetadata';

const hasFfmpeg = ['ffmpeg', 'ffprobe'].every((t) => spawnSync(t, ['-version']).status === 0);
const inCi = process.env.CI === 'true' || process.env.CI === '1';
if (!hasFfmpeg && !inCi) console.warn('sphericalMetadata.test.ts skipped: ffmpeg/ffprobe are not installed (apt-get install ffmpeg); CI=true makes this a failure');
const dir = mkdtempSync(join(tmpdir(), 'spherical-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function ffmpeg(args: string[]): void {
  const r = spawnSync('ffmpeg', ['-v', 'error', '-y', ...args], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`ffmpeg ${args.join(' ')}: ${r.stderr}`);
}

/** Side data of the first video stream and the number of frames ffprobe decodes. */
function probe(path: string): { sideData: Record<string, unknown>[]; frames: number } {
  const r = spawnSync('ffprobe', ['-v', 'error', '-count_frames', '-select_streams', 'v:0', '-show_entries', 'stream=nb_read_frames:stream_side_data', '-of', 'json', path], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`ffprobe ${path}: ${r.stderr}`);
  const s = (JSON.parse(r.stdout) as { streams: { nb_read_frames: string; side_data_list?: Record<string, unknown>[] }[] }).streams[0]!;
  return { sideData: s.side_data_list ?? [], frames: Number(s.nb_read_frames) };
}

async function spherical(name: string, container: 'mp4' | 'webm'): Promise<string> {
  const source = join(dir, name);
  const out = join(dir, `360-${name}`);
  const blob = await withSphericalMetadata(new Blob([readFileSync(source)]), container);
  writeFileSync(out, new Uint8Array(await blob.arrayBuffer()));
  return out;
}

const sample = ['-f', 'lavfi', '-i', 'testsrc=size=128x64:rate=10:duration=3'];

describe.skipIf(!hasFfmpeg && !inCi)('withSphericalMetadata', () => {
  it('the MP4 boxes are st3d (mono) and sv3d { svhd, proj { prhd, equi } }', () => {
    const boxes = mp4SphericalBoxes();
    const text = String.fromCharCode(...boxes);
    expect(['st3d', 'sv3d', 'svhd', 'proj', 'prhd', 'equi'].map((t) => text.indexOf(t) > 0)).toEqual([true, true, true, true, true, true]);
    expect(boxes.length).toBe(13 + 8 + 23 + 8 + 24 + 28);
  });

  for (const [name, extra] of [['tail-index.mp4', []], ['fast-start.mp4', ['-movflags', '+faststart']]] as const) {
    it(`MP4 (${name}): ffprobe shows equirectangular spherical side data and decodes all 30 frames`, async () => {
      ffmpeg([...sample, '-c:v', 'libx264', '-pix_fmt', 'yuv420p', ...extra, join(dir, name)]);
      expect(probe(join(dir, name)).sideData).toEqual([]);
      const out = await spherical(name, 'mp4');
      const { sideData, frames } = probe(out);
      expect(frames).toBe(30);
      expect(sideData).toContainEqual(expect.objectContaining({ side_data_type: 'Spherical Mapping', projection: 'equirectangular' }));
      expect(sideData).toContainEqual(expect.objectContaining({ side_data_type: 'Stereo 3D', type: '2D' }));
    });
  }

  it('WebM (VP9): ffprobe shows equirectangular spherical side data, decodes all frames and seeks by the cues', async () => {
    ffmpeg([...sample, '-c:v', 'libvpx-vp9', '-deadline', 'realtime', '-g', '10', join(dir, 'clip.webm')]);
    const out = await spherical('clip.webm', 'webm');
    const { sideData, frames } = probe(out);
    expect(frames).toBe(30);
    expect(sideData).toContainEqual(expect.objectContaining({ side_data_type: 'Spherical Mapping', projection: 'equirectangular' }));
    // A seek goes through the Cues, whose cluster positions moved with the grown Tracks.
    const seek = spawnSync('ffmpeg', ['-v', 'error', '-ss', '2', '-i', out, '-frames:v', '1', '-f', 'null', '-'], { encoding: 'utf8' });
    expect(seek.status, seek.stderr).toBe(0);
    expect(seek.stderr).toBe('');
    // Written twice, it still has one Projection (the element is replaced, not repeated).
    const twice = await withSphericalMetadata(new Blob([readFileSync(out)]), 'webm');
    expect(twice.size).toBe(readFileSync(out).length);
  });
});
