import { describe, expect, it } from 'vitest';
import { createDocument, type CameraDocument } from '../../web/headless/model/document';
import { parseRenderArgs, RenderUsageError, resolveRender } from './renderArgs';

const sample = (aspect = 16 / 9): CameraDocument => {
  const doc = createDocument({ kind: 'sample', id: 'tabletop' });
  return { ...doc, settings: { ...doc.settings, aspect } };
};
const resolve = (argv: string[], doc = sample(), frames = 101) => resolveRender(parseRenderArgs(argv), doc, frames);
const usageError = (f: () => unknown) => {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(RenderUsageError);
    return (e as Error).message;
  }
  throw new Error('expected a RenderUsageError');
};

describe('parseRenderArgs', () => {
  it('reads every option', () => {
    expect(parseRenderArgs(['p.json', '--out', 'f.webm', '--size', '1920x1080', '--format', 'webm', '--codec', 'av1', '--quality', 'draft', '--frames', '3:40', '--scene', 'x.glb', '--show-paths'])).toEqual({
      input: 'p.json', out: 'f.webm', size: { width: 1920, height: 1080 }, kind: 'webm', codec: 'av1', quality: 'draft', frames: { first: 3, last: 40 }, scene: 'x.glb', add: [], showPaths: true,
    });
    expect(parseRenderArgs(['p.json', '--size', '1080p']).size).toEqual({ preset: 1080 });
  });

  it('rejects unknown, repeated, malformed and missing values with a message naming them', () => {
    expect(usageError(() => parseRenderArgs([]))).toBe('missing <project.json>');
    expect(usageError(() => parseRenderArgs(['p.json', '--fps', '30']))).toBe('unknown option --fps');
    expect(usageError(() => parseRenderArgs(['p.json', '--size', '1920x1080', '--size', '720p']))).toBe('--size is given twice');
    expect(usageError(() => parseRenderArgs(['p.json', '--size', 'big']))).toMatch(/--size must be WIDTHxHEIGHT/);
    expect(usageError(() => parseRenderArgs(['p.json', '--size', '900p']))).toMatch(/preset must be one of 360p, 720p/);
    expect(usageError(() => parseRenderArgs(['p.json', '--size', '1x1']))).toMatch(/between 2 and 16384/);
    expect(usageError(() => parseRenderArgs(['p.json', '--format', 'gif']))).toBe('--format must be one of mp4, webm, png-zip; got "gif"');
    expect(usageError(() => parseRenderArgs(['p.json', '--codec', 'hevc']))).toMatch(/--codec must be one of avc, vp9, av1/);
    expect(usageError(() => parseRenderArgs(['p.json', '--frames', '10']))).toMatch(/FIRST:LAST/);
    expect(usageError(() => parseRenderArgs(['p.json', '--frames', '-1:5']))).toMatch(/whole number/);
    expect(usageError(() => parseRenderArgs(['p.json', '--out']))).toBe('--out needs a value');
    expect(usageError(() => parseRenderArgs(['p.json', '--out', '--size']))).toBe('--out needs a value');
    expect(usageError(() => parseRenderArgs(['a.json', 'b.json']))).toMatch(/one project file only/);
    expect(usageError(() => parseRenderArgs(['a.json', '--scene', 'model.obj']))).toMatch(/\.glb or \.gltf/);
  });
});

describe('resolveRender', () => {
  it('defaults to H.264 MP4 at 1280×720 of every frame, named after the project', () => {
    const r = resolve(['shots/p.json']);
    expect(r.format.id).toBe('mp4-avc');
    expect(r.size).toEqual({ width: 1280, height: 720 });
    expect(r.range).toEqual({ first: 0, last: 100 });
    expect(r.out).toBe('shots/p-1280x720.mp4');
    expect(r.warnings).toEqual([]);
  });

  it('takes the format from --out, the codec from --codec, presets at the document aspect', () => {
    expect(resolve(['p.json', '--out', 'a.webm']).format.id).toBe('webm-vp9');
    expect(resolve(['p.json', '--out', 'a.mp4', '--codec', 'av1']).format.id).toBe('mp4-av1');
    expect(resolve(['p.json', '--out', 'frames.zip']).format.id).toBe('png-zip');
    expect(resolve(['p.json', '--format', 'png-zip']).out).toBe('p-1280x720-png.zip');
    expect(resolve(['p.json', '--size', '1080p'], sample(2.39)).size).toEqual({ width: 2582, height: 1080 });
  });

  it('refuses what does not fit together or the document, and warns about another aspect', () => {
    expect(usageError(() => resolve(['p.json', '--out', 'a.avi']))).toMatch(/must end in \.mp4, \.webm or \.zip/);
    expect(usageError(() => resolve(['p.json', '--out', 'a.mp4', '--format', 'webm']))).toMatch(/does not match the file name/);
    expect(usageError(() => resolve(['p.json', '--format', 'mp4', '--codec', 'vp9']))).toMatch(/mp4 cannot hold --codec vp9/);
    expect(usageError(() => resolve(['p.json', '--format', 'png-zip', '--codec', 'avc']))).toMatch(/does not apply/);
    expect(usageError(() => resolve(['p.json', '--size', '641x360']))).toMatch(/must be even/);
    expect(resolve(['p.json', '--size', '641x361', '--format', 'png-zip']).size).toEqual({ width: 641, height: 361 });
    expect(usageError(() => resolve(['p.json', '--frames', '0:101']))).toBe('--frames 0:101: frames run from 0 to 100');
    expect(usageError(() => resolve(['p.json', '--frames', '9:3']))).toMatch(/comes after/);
    const fileScene = { ...sample(), scene: { kind: 'file' as const, name: 'rover.glb', sha256: 'a'.repeat(64) } };
    expect(usageError(() => resolve(['p.json'], fileScene))).toMatch(/made for the scene file "rover.glb"; pass it with --scene/);
    expect(resolve(['p.json', '--scene', 'rover.glb'], fileScene).format.id).toBe('mp4-avc');
    expect(resolve(['p.json', '--size', '1000x1000']).warnings[0]).toMatch(/not the document's aspect/);
  });

  it('takes --add once per file added to the scene, and refuses a count that does not match the document', () => {
    expect(parseRenderArgs(['p.json', '--scene', 's.spz', '--add', 'a.glb', '--add', 'b.ply']).add).toEqual(['a.glb', 'b.ply']);
    expect(usageError(() => parseRenderArgs(['p.json', '--add', 'notes.txt']))).toMatch(/^--add must be a \.glb or \.gltf/);
    const withParts = { ...sample(), version: 3 as const, scene: { kind: 'sample' as const, id: 'tabletop', parts: [{ name: 'a.glb', sha256: 'a'.repeat(64) }, { name: 'b.ply', sha256: 'b'.repeat(64) }] } };
    expect(usageError(() => resolve(['p.json', '--add', 'a.glb'], withParts))).toBe('the document\'s scene has 2 added files ("a.glb", "b.ply"); pass each with --add (got 1)');
    expect(resolve(['p.json', '--add', 'a.glb', '--add', 'b.ply'], withParts).format.id).toBe('mp4-avc');
    expect(usageError(() => resolve(['p.json', '--add', 'a.glb']))).toMatch(/^--add: the document's scene has no added files/);
  });
});

describe('the look flags (issue 21)', () => {
  it('reads --aspect-keep, --background, --supersample, --motion-blur, --subframes and --projection', () => {
    expect(parseRenderArgs(['p.json', '--aspect-keep', 'horizontal', '--background', 'transparent', '--supersample', '2', '--motion-blur', '180', '--subframes', '16', '--projection', 'equirect'])).toMatchObject({
      aspectKeep: 'horizontal', background: 'transparent', supersample: 2, shutterAngle: 180, subframes: 16, projection: 'equirect',
    });
    expect(parseRenderArgs(['p.json', '--motion-blur', '172.8']).shutterAngle).toBe(172.8);
  });

  it('rejects bad values with a message naming the flag and the allowed values', () => {
    expect(usageError(() => parseRenderArgs(['p.json', '--aspect-keep', 'diagonal']))).toBe('--aspect-keep must be one of vertical, horizontal; got "diagonal"');
    expect(usageError(() => parseRenderArgs(['p.json', '--background', 'glass']))).toBe('--background must be one of scene, transparent; got "glass"');
    expect(usageError(() => parseRenderArgs(['p.json', '--supersample', '3']))).toBe('--supersample must be one of 1, 2, 4; got "3"');
    expect(usageError(() => parseRenderArgs(['p.json', '--motion-blur', '400']))).toBe('--motion-blur must be a number from 0 to 360; got "400"');
    expect(usageError(() => parseRenderArgs(['p.json', '--motion-blur', '-5']))).toBe('--motion-blur must be a number from 0 to 360; got "-5"');
    expect(usageError(() => parseRenderArgs(['p.json', '--motion-blur', 'lots']))).toMatch(/--motion-blur must be a number/);
    expect(usageError(() => parseRenderArgs(['p.json', '--motion-blur', '90', '--subframes', '2']))).toBe('--subframes must be a whole number from 4 to 64; got "2"');
    expect(usageError(() => parseRenderArgs(['p.json', '--motion-blur', '90', '--subframes', '8.5']))).toMatch(/whole number/);
    expect(usageError(() => parseRenderArgs(['p.json', '--projection', 'fisheye']))).toBe('--projection must be one of perspective, equirect; got "fisheye"');
  });

  it('settles the look against the document: flags over its render block, formats that can hold it', () => {
    const plain = resolve(['p.json']);
    expect(plain.look).toEqual({ aspectKeep: 'vertical', background: 'scene', supersample: 1, shutterAngle: 0, subframes: 16, projection: 'perspective' });
    const saved = { ...sample(), render: { size: { width: 1080, height: 1920 }, aspectKeep: 'horizontal' as const, background: 'scene' as const, supersample: 2 as const, shutterAngle: 90, subframes: 8, projection: 'perspective' as const } };
    const fromDoc = resolve(['p.json'], saved);
    expect(fromDoc.size).toEqual({ width: 1080, height: 1920 });
    expect(fromDoc.look).toMatchObject({ aspectKeep: 'horizontal', supersample: 2, shutterAngle: 90, subframes: 8 });
    expect(fromDoc.warnings[0]).toMatch(/keeps the horizontal FOV/);
    expect(resolve(['p.json', '--supersample', '1', '--motion-blur', '0', '--size', '720p'], saved).look).toMatchObject({ supersample: 1, shutterAngle: 0 });
    // Transparent: WebM (VP9) by default, MP4 refused with the reason.
    expect(resolve(['p.json', '--background', 'transparent']).format.id).toBe('webm-vp9');
    expect(resolve(['p.json', '--background', 'transparent', '--out', 'f.zip']).format.id).toBe('png-zip');
    expect(usageError(() => resolve(['p.json', '--background', 'transparent', '--out', 'f.mp4']))).toBe('MP4 (H.264) has no alpha channel, so it cannot be transparent; choose WebM (VP9) or PNG sequence (.zip)');
    expect(usageError(() => resolve(['p.json', '--background', 'transparent', '--format', 'webm', '--codec', 'av1']))).toMatch(/WebM \(AV1\) has no alpha channel/);
    expect(usageError(() => resolve(['p.json', '--subframes', '8']))).toMatch(/--subframes needs motion blur/);
    // 360°: 2:1, 3840×1920 by default, presets at 2:1.
    expect(resolve(['p.json', '--projection', 'equirect']).size).toEqual({ width: 3840, height: 1920 });
    expect(resolve(['p.json', '--projection', 'equirect', '--size', '720p']).size).toEqual({ width: 1440, height: 720 });
    expect(resolve(['p.json', '--projection', 'equirect', '--size', '2048x1024']).warnings).toEqual([]);
    expect(usageError(() => resolve(['p.json', '--projection', 'equirect', '--size', '1920x1080']))).toMatch(/twice as wide as high/);
  });
});
