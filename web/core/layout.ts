/**
 * Flat array layouts of the wasm boundary (mirrors core-rs/src/wasm.rs).
 *
 * Keyframes in, `KEY_STRIDE` numbers each: time (s), POI xyz, eye offset xyz
 * (`eye − POI`, so extreme zooms keep their precision), up xyz, vertical FOV (rad).
 * Samples out, `SAMPLE_STRIDE` numbers each: time (s), eye xyz, POI xyz,
 * three.js camera quaternion xyzw, s (view width at the POI), vertical FOV (rad).
 * Worked example: sample `i`'s eye is `samples.subarray(13*i + 1, 13*i + 4)`.
 */
export const KEY_STRIDE = 11;
export const SAMPLE_STRIDE = 13;
export const GAP_STRIDE = 5;
export const MSR_STRIDE = 13;

/** Offsets inside one keyframe record (also the inserted keyframes of fixGaps). */
export const KEY = Object.freeze({ time: 0, poi: 1, eyeOffset: 4, up: 7, vfov: 10 });

/** Offsets inside one sample. */
export const SAMPLE = Object.freeze({ time: 0, eye: 1, poi: 4, quaternion: 7, scale: 11, vfov: 12 });
