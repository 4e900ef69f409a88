import { describe, expect, it } from 'vitest';
import { visibleRange } from './timeline';
import { sampleCountFor, MIN_SAMPLES, MAX_SAMPLES, SAMPLES_PER_SECOND } from '../editor';
import { groupOfIssuePath } from './inspector';

describe('visibleRange', () => {
  it('shows 0–10 s for an empty document', () => {
    expect(visibleRange(0, 0, 0)).toEqual([0, 10]);
  });
  it('starts at 0 and leaves max(1 s, 8 %) after the last keyframe for new ones', () => {
    expect(visibleRange(2, 12, 3)).toEqual([0, 13]);
    expect(visibleRange(0, 100, 3)).toEqual([0, 108]);
  });
  it('starts at a negative first keyframe time', () => {
    expect(visibleRange(-5, 5, 2)[0]).toBe(-5);
  });
});

describe('sampleCountFor', () => {
  it('is 60 per second, at least MIN_SAMPLES and at most MAX_SAMPLES', () => {
    expect(sampleCountFor(0)).toBe(MIN_SAMPLES);
    expect(sampleCountFor(10)).toBe(10 * SAMPLES_PER_SECOND);
    expect(sampleCountFor(1e6)).toBe(MAX_SAMPLES);
  });
});

describe('groupOfIssuePath', () => {
  it('maps model issue paths to inspector field groups', () => {
    expect(groupOfIssuePath('keyframes[2].fov')).toBe('fov');
    expect(groupOfIssuePath('keyframe.eyeOffset[1]')).toBe('eyeOffset');
    expect(groupOfIssuePath('keyframes[1].poi')).toBe('poi');
    expect(groupOfIssuePath('keyframes[0].time')).toBe('time');
    expect(groupOfIssuePath('settings.rho')).toBeNull();
  });
});
