import { describe, it, expect } from 'vitest';
import { DEFAULT_PREFERENCES, POINT_SIZE_LIMITS, PREFERENCES_KEY, loadPreferences, savePreferences } from './preferences';
import { FakeStorage } from './storage.testing';

describe('preferences', () => {
  it('defaults when nothing is saved', () => {
    expect(loadPreferences(new FakeStorage())).toEqual(DEFAULT_PREFERENCES);
  });

  it('round-trips, storing only known fields', () => {
    const storage = new FakeStorage();
    const prefs = { cameraView: true, loop: false, helpSeen: true, compare: true, speedHeatmap: false, pointSize: 3.5 };
    savePreferences(storage, { ...prefs, extra: 1 } as typeof prefs);
    expect(JSON.parse(storage.items.get(PREFERENCES_KEY)!)).toEqual(prefs);
    expect(loadPreferences(storage)).toEqual(prefs);
  });

  it('falls back per field for malformed data', () => {
    const storage = new FakeStorage();
    storage.items.set(PREFERENCES_KEY, JSON.stringify({ cameraView: 'yes', loop: false }));
    expect(loadPreferences(storage)).toEqual({ ...DEFAULT_PREFERENCES, loop: false });
    storage.items.set(PREFERENCES_KEY, '{broken');
    expect(loadPreferences(storage)).toEqual(DEFAULT_PREFERENCES);
    storage.items.set(PREFERENCES_KEY, '[true]');
    expect(loadPreferences(storage)).toEqual(DEFAULT_PREFERENCES);
  });

  it('keeps a point size only inside its range', () => {
    const storage = new FakeStorage();
    for (const [saved, loaded] of [[5, 5], [POINT_SIZE_LIMITS.max + 1, 2], [0, 2], ['4', 2], [Number.NaN, 2]] as const) {
      storage.items.set(PREFERENCES_KEY, JSON.stringify({ pointSize: saved }));
      expect(loadPreferences(storage).pointSize, `saved ${String(saved)}`).toBe(loaded);
    }
  });

  it('never throws on full or disabled storage', () => {
    const full = new FakeStorage();
    full.fullFor.add('*');
    expect(() => savePreferences(full, { ...DEFAULT_PREFERENCES })).not.toThrow();
    const broken = new FakeStorage();
    broken.brokenWith = new Error('disabled');
    expect(loadPreferences(broken)).toEqual(DEFAULT_PREFERENCES);
  });
});
