import { describe, expect, it } from 'vitest';
import { describeProgress, formatDuration, ProgressMeter } from './progressMeter';

describe('ProgressMeter', () => {
  it('reports frames done, the recent rate and the time left', () => {
    const meter = new ProgressMeter(100, 0);
    expect(meter.progress()).toEqual({ done: 0, total: 100, fps: 0, secondsLeft: null });
    let p = meter.tick(100);
    expect(p.fps).toBeCloseTo(10, 9);
    expect(p.secondsLeft).toBeCloseTo(99 / 10, 9);
    for (let i = 2; i <= 20; i++) p = meter.tick(100 * i);
    expect(p.done).toBe(20);
    expect(p.fps).toBeCloseTo(10, 9);
    // Slower frames: the rate follows within the window.
    for (let i = 1; i <= 15; i++) p = meter.tick(2000 + 500 * i);
    expect(p.fps).toBeCloseTo(2, 9);
    expect(p.secondsLeft).toBeCloseTo(65 / 2, 9);
  });

  it('says it in one line', () => {
    expect(describeProgress({ done: 37, total: 101, fps: 12.34, secondsLeft: 5.6 })).toBe('37 / 101 frames · 12 fps · 6 s left');
    expect(describeProgress({ done: 0, total: 10, fps: 0, secondsLeft: null })).toBe('0 / 10 frames');
    expect(formatDuration(185)).toBe('3 min 05 s');
    expect(formatDuration(3725)).toBe('1 h 02 min');
  });
});
