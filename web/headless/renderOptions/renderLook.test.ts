import { describe, expect, it } from 'vitest';
import { DEFAULT_LOOK, describeLook, drawsPerFrame, keptVerticalFov, lookProblem, pictureInDocumentFrame, subframeTimes } from './renderLook';
import { renderFormat } from './renderOptions';

const deg = (d: number) => (d * Math.PI) / 180;
const hfov = (v: number, aspect: number) => 2 * Math.atan(Math.tan(v / 2) * aspect);

describe('keptVerticalFov', () => {
  it('keeps the vertical FOV as it is, or the horizontal FOV of the document frame', () => {
    const v = deg(50);
    expect(keptVerticalFov(v, 16 / 9, 9 / 16, 'vertical')).toBe(v);
    const portrait = keptVerticalFov(v, 16 / 9, 9 / 16, 'horizontal');
    expect(hfov(portrait, 9 / 16)).toBeCloseTo(hfov(v, 16 / 9), 12);
    expect(portrait).toBeGreaterThan(v);
    expect(keptVerticalFov(v, 16 / 9, 16 / 9, 'horizontal')).toBe(v);
  });

  it('frames the picture inside the document frame', () => {
    expect(pictureInDocumentFrame(16 / 9, 9 / 16, 'vertical').width).toBeCloseTo(81 / 256, 12);
    expect(pictureInDocumentFrame(16 / 9, 9 / 16, 'vertical').height).toBe(1);
  });
});

describe('subframeTimes', () => {
  it('centres N sub-frames on the frame over shutter/360 of a frame interval', () => {
    const times = subframeTimes(1, { shutterAngle: 180, subframes: 4 }, 30, 0, 10);
    const open = 0.5 / 30;
    expect(times.map((t) => (t - 1) / open)).toEqual([-0.375, -0.125, 0.125, 0.375].map((x) => expect.closeTo(x, 12)));
    expect(subframeTimes(1, { shutterAngle: 0, subframes: 16 }, 30, 0, 10)).toEqual([1]);
  });

  it('stays within the path span at its ends', () => {
    const first = subframeTimes(0, { shutterAngle: 360, subframes: 8 }, 30, 0, 2);
    expect(Math.min(...first)).toBe(0);
    expect(first).toHaveLength(8);
  });
});

describe('lookProblem', () => {
  it('refuses transparency without an alpha channel and 360° that is not 2:1', () => {
    const transparent = { ...DEFAULT_LOOK, background: 'transparent' as const };
    expect(lookProblem(transparent, renderFormat('mp4-avc'), { width: 640, height: 360 })).toMatch(/^MP4 \(H\.264\) has no alpha channel/);
    expect(lookProblem(transparent, renderFormat('webm-av1'), { width: 640, height: 360 })).toMatch(/^WebM \(AV1\) has no alpha channel/);
    expect(lookProblem(transparent, renderFormat('webm-vp9'), { width: 640, height: 360 })).toBeNull();
    expect(lookProblem(transparent, renderFormat('png-zip'), { width: 641, height: 361 })).toBeNull();
    const sphere = { ...DEFAULT_LOOK, projection: 'equirect' as const };
    expect(lookProblem(sphere, renderFormat('mp4-avc'), { width: 4096, height: 2048 })).toBeNull();
    expect(lookProblem(sphere, renderFormat('mp4-avc'), { width: 1920, height: 1080 })).toMatch(/twice as wide as high/);
  });

  it('names the look for the size estimate and counts the draws', () => {
    expect(describeLook(DEFAULT_LOOK)).toEqual([]);
    const all = { ...DEFAULT_LOOK, supersample: 2 as const, shutterAngle: 180, subframes: 16, projection: 'equirect' as const, background: 'transparent' as const };
    expect(describeLook(all)).toEqual(['360° equirectangular', 'transparent background', '2× supersampling', 'motion blur 180° × 16 sub-frames']);
    expect(drawsPerFrame(all)).toBe(4 * 16 * 6);
    expect(drawsPerFrame(DEFAULT_LOOK)).toBe(1);
  });
});
