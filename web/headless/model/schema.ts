/**
 * The camera document's types, defaults and limits (version 3).
 *
 * Conventions (stated once for the whole model):
 * - Time in **seconds**. Keyframe times strictly increase once sorted.
 * - Positions in **scene units**; world is right-handed, **Y up**.
 * - The camera looks **from the eye to `poi`** (point of interest). A keyframe
 *   stores the POI and the eye's offset from it, `eyeOffset = eye − poi`, so the
 *   view keeps its full relative precision at any zoom (an eye 1e-12 from a POI
 *   at 1.2 would keep only four digits of the offset as an absolute position).
 *   `up` is any vector not parallel to the view direction; it only sets the roll.
 * - `fov` is the **vertical** field of view in **degrees** (three.js `PerspectiveCamera.fov`).
 *
 * `document.ts` re-exports everything here; import from there.
 */

import type { RenderSettings } from './renderSettings';

export const DOCUMENT_FORMAT = 'optflowcam-document';
/**
 * The version this editor writes. Version 3 adds per-keyframe timing (hold, ease in/out), the
 * speed limit and `scene.parts` (files added with Add to scene…); older versions migrate
 * (migrate.ts), and an older editor refuses a version-3 document as "from a newer version".
 */
export const DOCUMENT_VERSION = 3;
/** The newest version this editor reads. */
export const NEWEST_DOCUMENT_VERSION = DOCUMENT_VERSION;
export type DocumentVersion = typeof DOCUMENT_VERSION;

export type Vec3 = [number, number, number];
export type Method = 'optflowcam' | 'linear' | 'transformation' | 'euclidean-catmull-rom';
export type Parametrization = 'uniform' | 'centripetal' | 'chordal';
export type KeyframeOrigin = 'user' | 'inserted';
/** How playback time maps to the path's keyframe time, see {@link Timing}. */
export type TimingMode = 'keyframes' | 'constant-speed';

export const METHODS: readonly Method[] = ['optflowcam', 'linear', 'transformation', 'euclidean-catmull-rom'];
export const PARAMETRIZATIONS: readonly Parametrization[] = ['uniform', 'centripetal', 'chordal'];
export const KEYFRAME_ORIGINS: readonly KeyframeOrigin[] = ['user', 'inserted'];
export const TIMING_MODES: readonly TimingMode[] = ['keyframes', 'constant-speed'];

/**
 * A look-at camera with an absolute eye: where it is, what it looks at, its roll and its
 * vertical field of view. The navigation view and the scene manifests' initial views use
 * it; keyframes store {@link KeyframeCamera} instead (see keyframeCamera.ts to convert).
 */
export interface CameraView {
  /** Camera position, scene units. */
  eye: Vec3;
  /** Point of interest the camera looks at, scene units. Must differ from `eye`. */
  poi: Vec3;
  /** Any vector not parallel to `poi − eye`; sets the roll. Need not be unit length. */
  up: Vec3;
  /** Vertical field of view, degrees. */
  fov: number;
}

/**
 * A keyframe's camera: the POI and the eye as an offset from it (full relative precision
 * at any zoom). The eye is `poi + eyeOffset`; read it with `eyeOf` (keyframeCamera.ts).
 */
export interface KeyframeCamera {
  /** Point of interest the camera looks at, scene units. */
  poi: Vec3;
  /** The eye relative to the POI, `eye − poi`, scene units. Not zero; the camera looks along `−eyeOffset`. */
  eyeOffset: Vec3;
  /** Any vector not parallel to `eyeOffset`; sets the roll. Need not be unit length. */
  up: Vec3;
  /** Vertical field of view, degrees. */
  fov: number;
}

export interface Keyframe extends KeyframeCamera {
  /** Stable identifier, see {@link ID_PATTERN}. Never shown to the user; labels are derived. */
  id: string;
  /**
   * Path time, seconds: the spline's knot. Without holds, eases and re-timing it is also
   * when the camera arrives here; holds and eases only move *playback* time
   * (web/headless/analysis/timing.ts), never this.
   */
  time: number;
  /** `'inserted'` = added by "Fix gaps", otherwise `'user'`. */
  origin: KeyframeOrigin;
  /** Seconds the camera rests at this keyframe after arriving (playback time; later keyframes play later by it). Absent = 0. */
  hold?: number;
  /** Ease in: the camera arrives here at rest; the strength (0–1] is the share of the approach spent slowing down. Absent = 0 (no ease). */
  easeIn?: number;
  /** Ease out: the camera leaves here from rest; the strength (0–1] is the share of the departure spent speeding up. Absent = 0. */
  easeOut?: number;
}

/** The playback-timing fields of a keyframe (each absent = 0). */
export type KeyTiming = Pick<Keyframe, 'hold' | 'easeIn' | 'easeOut'>;
export const KEY_TIMING_FIELDS = ['hold', 'easeIn', 'easeOut'] as const;

/** Interpolation and output settings: what the core needs to build a path (see also {@link DocumentSettings}). */
export interface Settings {
  method: Method;
  /** Used by "Redistribute times". */
  parametrization: Parametrization;
  /** Zoom-out amount ρ of van Wijk & Nuij; √2 is the paper's value. */
  rho: number;
  /** Frames per second of playback and export. */
  fps: number;
  /** Output width / height. */
  aspect: number;
  /**
   * A closed path ("Loop path"): the last keyframe joins back to the first over
   * `loop.closing` seconds, with the spline as smooth there as everywhere else
   * (the periodic geodesic Catmull-Rom, core-rs/src/spline.rs). Optional: absent
   * (every version-2 document) means an open path. See {@link Loop}.
   */
  loop?: Loop;
}

/**
 * A closed path. Playback, exports and renders run from the first keyframe time to the
 * *loop end*, last keyframe time + `closing`, where the camera is at the first keyframe
 * again; a video of a loop stops one frame before the loop end, so played on repeat
 * its last frame is one step before its first. See {@link loopEnd} (time.ts).
 */
export interface Loop {
  /** Duration of the closing segment, from the last keyframe back to the first, seconds (> 0). */
  closing: number;
}

/**
 * Playback timing. It changes *when* the camera is where, never the path's shape.
 * Playback starts at the first keyframe time; it ends at the last keyframe time plus
 * every keyframe's hold (and what the speed limit adds).
 * - `mode: 'keyframes'`: the camera moves from keyframe to keyframe in the time
 *   between their `time`s.
 * - `mode: 'constant-speed'`: the moving time is re-timed so the image-flow speed
 *   (the paper's metric) is constant; keyframes land at other times.
 * - `maxSpeed` (optional): the image-flow speed never exceeds it (metric units per
 *   second); where it would, playback slows down and the shot gets longer.
 * Per-keyframe holds and eases ({@link Keyframe}) shape it further. The warp itself is
 * web/headless/analysis/timing.ts.
 */
export interface Timing {
  mode: TimingMode;
  /** Max perceived speed, metric units per second (LIMITS.maxSpeedMin–maxSpeedMax); absent = no limit. */
  maxSpeed?: number;
}

/**
 * The document's settings: the interpolation {@link Settings} (what the core
 * needs) plus playback {@link Timing}. A `DocumentSettings` is a `Settings`, so
 * `doc.settings` can be passed to the core as it is.
 */
export interface DocumentSettings extends Settings {
  timing: Timing;
}

/** A file added to the scene (Add to scene…), in the same world coordinates as the scene: named and content-addressed like a file scene. */
export interface ScenePart {
  name: string;
  sha256: string;
}

/**
 * The scene the path is made for. A sample or a file scene may have `parts`: further files
 * (glTF, splats, point clouds) shown with it in one world, in the order they were added.
 * Absent when there are none (never an empty list); present only in version-3 documents.
 */
export type SceneRef =
  | { kind: 'sample'; id: string; parts?: ScenePart[] }
  | { kind: 'file'; name: string; sha256: string; parts?: ScenePart[] }
  | { kind: 'none' };

export interface CameraDocument {
  format: typeof DOCUMENT_FORMAT;
  /** {@link DOCUMENT_VERSION}: every document is written at the current version. */
  version: DocumentVersion;
  scene: SceneRef;
  settings: DocumentSettings;
  /** Sorted by time, strictly increasing. 0 or 1 keyframes are allowed (the editor starts empty). */
  keyframes: Keyframe[];
  /** How the shot is rendered to video (renderSettings.ts); absent → DEFAULT_RENDER_SETTINGS. Optional within version 2. */
  render?: RenderSettings;
}

/** Keyframe timing without a speed limit. Documents without `timing` get this. */
export const DEFAULT_TIMING: Readonly<Timing> = Object.freeze({ mode: 'keyframes' });

export const DEFAULT_SETTINGS: Readonly<DocumentSettings> = Object.freeze({
  method: 'optflowcam',
  parametrization: 'centripetal',
  rho: Math.SQRT2,
  fps: 30,
  aspect: 16 / 9,
  timing: DEFAULT_TIMING,
});

/** Allowed ranges, all inclusive. */
export const LIMITS = Object.freeze({
  /** Vertical field of view, degrees. */
  fovMin: 0.01,
  fovMax: 179,
  rhoMin: 0.1,
  rhoMax: 10,
  fpsMin: 1,
  fpsMax: 240,
  aspectMin: 0.1,
  aspectMax: 10,
  maxKeyframes: 1000,
  /** Largest allowed |component| of poi and up, scene units. */
  maxAbsCoordinate: 1e30,
  /**
   * Largest allowed |component| of eyeOffset, scene units: twice maxAbsCoordinate, so every
   * version-1 keyframe (eye and poi each within maxAbsCoordinate) has a valid offset.
   */
  maxAbsOffset: 2e30,
  /** Keyframe times lie in [0, maxTime] seconds (about 11.6 days); so does each keyframe's hold. */
  maxTime: 1e6,
  /** `settings.timing.maxSpeed`, metric units per second (one metric unit: a shift by one view width). */
  maxSpeedMin: 1e-6,
  maxSpeedMax: 1e6,
  /** Longest keyframe id / sample-scene id, characters. */
  maxIdLength: 64,
  /** Longest scene file name, characters. */
  maxFileNameLength: 255,
  /** Most files added to one scene with Add to scene… (besides the scene itself). */
  maxSceneParts: 16,
  /**
   * Largest document text read (a project file, an autosave, the CLI's input), bytes of
   * UTF-8 (4 MiB). Checked before parsing, so an oversized file is refused at once; 1000
   * keyframes pretty-printed at full precision take about 0.6 MB.
   */
  maxDocumentBytes: 4 * 1024 * 1024,
} as const);

/** Vertical field of view given to keyframes that lack one in a version-0 (hand-written) file, degrees. */
export const DEFAULT_FOV = 50;
/** Default gap between a new keyframe and the last one, and between version-0 keyframes without times, seconds. */
export const DEFAULT_KEY_SPACING = 2;

/** Ids are opaque data: 1–64 of the characters A–Z a–z 0–9 `_` `-`. */
export const ID_PATTERN = /^[A-Za-z0-9_-]{1,64}$/;
/** A SHA-256 digest as 64 lowercase hexadecimal digits. */
export const SHA256_PATTERN = /^[0-9a-f]{64}$/;

/**
 * The eye counts as at the POI when |eyeOffset| ≤ this × max(|poi|, |eye|) (or the
 * offset is zero): the two positions could not be told apart once written as absolute
 * coordinates (drawn, exported). Relative, so it works at every scene scale; the core
 * applies the same rule (core-rs/src/input.rs).
 */
export const SAME_POINT_RELATIVE_TOLERANCE = 1e-12;
/**
 * The eye, `poi + eyeOffset`, may exceed LIMITS.maxAbsCoordinate by this relative
 * rounding (four ulps; the core allows the same).
 */
export const EYE_ROUNDING_SLACK = 4 * Number.EPSILON;
/**
 * `up` counts as parallel to the view direction (`eyeOffset`) when the sine of the
 * angle between them is at most this (≈ 6e-5 degrees).
 */
export const UP_PARALLEL_SINE_TOLERANCE = 1e-6;
/**
 * The eye offset (`eye − poi`) and `up` count as zero when shorter than this:
 * the camera's scale `|eye − poi| / f` must stay an ordinary number for every
 * allowed FOV and aspect. Not a scene unit: about the range of doubles.
 *
 * These rules and LIMITS are the core's too (core-rs/src/input.rs); both sides
 * are tested against one table, core-rs/tests/validation-cases.json.
 */
export const MIN_VECTOR_LENGTH = 1e-300;

/** One problem found in a document. `path` is like `keyframes[2].fov`; `''` is the whole document. */
export interface Issue {
  path: string;
  message: string;
}
