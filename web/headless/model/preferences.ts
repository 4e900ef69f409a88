/**
 * User preferences: saved in browser storage, not part of the document, not undoable.
 * Stored as JSON under {@link PREFERENCES_KEY}; unknown or malformed fields fall back to defaults.
 */
import type { StorageLike } from './storage';

export const PREFERENCES_KEY = 'optflowcam.preferences.v1';

export interface Preferences {
  /** Viewport shows the path camera's view instead of the free orbit camera. */
  cameraView: boolean;
  /** Playback restarts at the end. */
  loop: boolean;
  /** The help panel has been shown once. */
  helpSeen: boolean;
  /** "Compare": ghost paths and speed curves of the other interpolation methods. */
  compare: boolean;
  /** "Speed heatmap": the eye path coloured by perceived speed instead of plain blue. */
  speedHeatmap: boolean;
  /** "Point size": the smallest on-screen diameter of a point-cloud point, CSS px (POINT_SIZE_LIMITS). */
  pointSize: number;
}

/** The range "Point size" accepts, CSS px; a saved value outside it falls back to the default. */
export const POINT_SIZE_LIMITS = { min: 0.5, max: 12, default: 2 } as const;

export const DEFAULT_PREFERENCES: Readonly<Preferences> = Object.freeze({
  cameraView: false,
  loop: true,
  helpSeen: false,
  compare: false,
  speedHeatmap: false,
  pointSize: POINT_SIZE_LIMITS.default,
});

const FIELDS = Object.keys(DEFAULT_PREFERENCES) as (keyof Preferences)[];

/** Saved preferences, each field that is missing or of the wrong type (or a point size out of range) taken from the defaults. Never throws. */
export function loadPreferences(storage: StorageLike): Preferences {
  const prefs: Preferences = { ...DEFAULT_PREFERENCES };
  let saved: unknown;
  try {
    const raw = storage.getItem(PREFERENCES_KEY);
    saved = raw === null ? undefined : JSON.parse(raw);
  } catch {
    return prefs;
  }
  if (typeof saved !== 'object' || saved === null) return prefs;
  for (const field of FIELDS) {
    const value = (saved as Record<string, unknown>)[field];
    if (field === 'pointSize') {
      if (typeof value === 'number' && value >= POINT_SIZE_LIMITS.min && value <= POINT_SIZE_LIMITS.max) prefs.pointSize = value;
    } else if (typeof value === 'boolean') prefs[field] = value;
  }
  return prefs;
}

/**
 * Saves preferences. Best effort: a storage failure (full, disabled) is ignored because
 * preferences are conveniences and the document's autosave reports storage trouble already.
 */
export function savePreferences(storage: StorageLike, p: Preferences): void {
  const known: Preferences = { cameraView: p.cameraView, loop: p.loop, helpSeen: p.helpSeen, compare: p.compare, speedHeatmap: p.speedHeatmap, pointSize: p.pointSize };
  try {
    storage.setItem(PREFERENCES_KEY, JSON.stringify(known));
  } catch {
    // Ignored on purpose, see above.
  }
}
