import { describe, expect, it } from 'vitest';
import { bitrateFor, formatBitrate, keyFrameInterval, rangeProblem, RENDER_FORMATS, sizeAtAspect, videoFormatFor } from './renderOptions';

describe('render options', () => {
  it('keeps the preset height and takes the width from the aspect, rounded to even pixels', () => {
    expect(sizeAtAspect(720, 16 / 9)).toEqual({ width: 1280, height: 720 });
    expect(sizeAtAspect(360, 16 / 9)).toEqual({ width: 640, height: 360 });
    expect(sizeAtAspect(1080, 2.39)).toEqual({ width: 2582, height: 1080 });
    expect(sizeAtAspect(1080, 1)).toEqual({ width: 1080, height: 1080 });
    expect(sizeAtAspect(720, 4 / 3)).toEqual({ width: 960, height: 720 });
    expect(sizeAtAspect(360, 0.001).width).toBe(2);
    expect(() => sizeAtAspect(720, 0)).toThrow(/aspect/);
  });

  it('lists the five formats with H.264 MP4 first, and finds a format by container and codec', () => {
    expect(RENDER_FORMATS.map((f) => f.label)).toEqual(['MP4 (H.264)', 'WebM (VP9)', 'WebM (AV1)', 'MP4 (AV1)', 'PNG sequence (.zip)']);
    expect(videoFormatFor('mp4', 'av1')?.id).toBe('mp4-av1');
    expect(videoFormatFor('mp4', 'vp9')).toBeUndefined();
  });

  it('scales the bitrate with pixels, frame rate and codec efficiency', () => {
    const hd = { width: 1280, height: 720 };
    expect(bitrateFor('high', 'avc', hd, 30)).toBe(6912000);
    expect(bitrateFor('high', 'avc', { width: 1920, height: 1080 }, 30)).toBe(15552000);
    expect(bitrateFor('high', 'avc', hd, 60)).toBe(2 * bitrateFor('high', 'avc', hd, 30));
    expect(bitrateFor('high', 'av1', hd, 30)).toBeLessThan(bitrateFor('high', 'vp9', hd, 30));
    expect(bitrateFor('draft', 'avc', hd, 30)).toBeLessThan(bitrateFor('standard', 'avc', hd, 30));
    expect(formatBitrate(6912000)).toBe('6.9 Mbit/s');
    expect(formatBitrate(15552000)).toBe('16 Mbit/s');
  });

  it('checks frame ranges against the frame count, naming the problem', () => {
    expect(rangeProblem({ first: 0, last: 100 }, 101)).toBeNull();
    expect(rangeProblem({ first: 5, last: 5 }, 101)).toBeNull();
    expect(rangeProblem({ first: 0, last: 101 }, 101)).toBe('frames run from 0 to 100');
    expect(rangeProblem({ first: 60, last: 50 }, 101)).toBe('the first frame (60) comes after the last (50)');
    expect(rangeProblem({ first: 1.5, last: 50 }, 101)).toBe('frame numbers must be whole numbers');
  });

  it('puts a key frame every two seconds', () => {
    expect(keyFrameInterval(30)).toBe(60);
    expect(keyFrameInterval(24)).toBe(48);
    expect(keyFrameInterval(0.2)).toBe(1);
  });
});
