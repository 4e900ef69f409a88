import { describe, expect, it } from 'vitest';
import { codecString } from './codecLevels';

describe('codecString', () => {
  it('picks the lowest H.264 level (High profile) whose frame size, macroblock rate and bitrate hold the render', () => {
    expect(codecString('avc', 640, 360, 30, 1.7e6)).toBe('avc1.64001e'); // 3.0: 920 MBs, 27 600 MB/s
    expect(codecString('avc', 1280, 720, 30, 6.9e6)).toBe('avc1.64001f'); // 3.1: 3600 MBs
    expect(codecString('avc', 1920, 1080, 30, 15.6e6)).toBe('avc1.640028'); // 4.0: 8160 MBs (1088 rows)
    expect(codecString('avc', 1920, 1080, 30, 31e6)).toBe('avc1.640029'); // 4.1: over 4.0's 25 Mbit/s
    expect(codecString('avc', 1920, 1080, 60, 15e6)).toBe('avc1.64002a'); // 4.2: 489 600 MB/s
    expect(codecString('avc', 2560, 1440, 30, 28e6)).toBe('avc1.640032'); // 5.0: 14 400 MBs
    expect(codecString('avc', 3840, 2160, 30, 62e6)).toBe('avc1.640033'); // 5.1: 32 400 MBs
    expect(codecString('avc', 3840, 2160, 60, 62e6)).toBe('avc1.640034'); // 5.2
  });

  it('refuses sizes no H.264 level holds, and sides longer than sqrt(8 · MaxFS) macroblocks', () => {
    expect(codecString('avc', 16384, 16384, 30, 1e6)).toBeNull();
    // 8192 px = 512 MBs wide fits level 5.1 (sqrt(8 · 36864) ≈ 543); 9216 px = 576 MBs needs level 6.
    expect(codecString('avc', 8192, 64, 30, 1e6)).toBe('avc1.640033');
    expect(codecString('avc', 9216, 64, 30, 1e6)).toBe('avc1.64003c');
  });

  it('names VP9 (profile 0) and AV1 (main tier) levels by picture size and sample rate', () => {
    expect(codecString('vp9', 640, 360, 30, 1e6)).toBe('vp09.00.21.08'); // 230 400 ≤ 245 760 samples
    expect(codecString('vp9', 1280, 720, 30, 1e6)).toBe('vp09.00.31.08');
    expect(codecString('vp9', 1920, 1080, 30, 1e6)).toBe('vp09.00.40.08');
    expect(codecString('vp9', 3840, 2160, 30, 1e6)).toBe('vp09.00.50.08');
    expect(codecString('av1', 1280, 720, 30, 1e6)).toBe('av01.0.05M.08'); // 921 600 > level 3.0's 665 856
    expect(codecString('av1', 1920, 1080, 30, 1e6)).toBe('av01.0.08M.08');
    expect(codecString('av1', 3840, 2160, 30, 1e6)).toBe('av01.0.12M.08');
    expect(codecString('av1', 3840, 2160, 60, 1e6)).toBe('av01.0.13M.08');
    expect(codecString('vp9', 20000, 20000, 30, 1e6)).toBeNull();
  });
});
