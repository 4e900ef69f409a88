/**
 * Orbit and spiral keyframes through the wasm core (core-rs/src/orbit.rs, API in
 * wasm_shots.rs): part of the facade, called through `Core.orbitKeyframes`.
 *
 * Spec in (19 numbers, `packOrbitSpec`): centre xyz, axis xyz, start direction xyz,
 * radius, elevation (rad), turns, direction (±1), distance factor, duration (s),
 * vertical FOV (rad), aspect, ρ, tolerance. Out: `[N, closing (s; 0 = open),
 * deviation]`, then N keyframe records in the KEY_STRIDE layout.
 */
import * as wasm from './pkg/optflowcam_core.js';
import type { Vec3 } from '../model/document';
import { KEY, KEY_STRIDE } from './layout';

/**
 * Largest deviation of an orbit's path from its ideal circle or spiral, relative to the
 * distance (0.1 %). The spline through orbit keyframes lies on the ideal curve up to
 * rounding (core-rs/src/orbit.rs explains why), so this only guards the claim.
 */
export const ORBIT_TOLERANCE = 1e-3;

export interface OrbitSpec {
  /** The POI of every keyframe. */
  center: Vec3;
  /** The orbit's axis (every keyframe's up). */
  axis: Vec3;
  /** Where the orbit starts: a direction from the centre, not parallel to the axis. */
  start: Vec3;
  /** Distance from the centre at the start, scene units. */
  radius: number;
  /** Elevation above the plane ⊥ axis, degrees. */
  elevationDeg: number;
  turns: number;
  /** +1 counter-clockwise seen from above, −1 clockwise. */
  direction: 1 | -1;
  /** Distance at the end ÷ distance at the start (1: an orbit; a spiral: 1e-12 … 1e12). */
  zoom: number;
  /** Seconds from the first keyframe to the last (a loop: to the loop end). */
  duration: number;
  /** Vertical FOV, degrees. */
  fov: number;
  aspect: number;
  rho: number;
  /** Defaults to {@link ORBIT_TOLERANCE}. */
  tolerance?: number;
}

export interface OrbitKeyframes {
  /** Times from 0, POI = centre, eye offset, up = axis, FOV in degrees. */
  keys: { time: number; poi: Vec3; eyeOffset: Vec3; up: Vec3; fov: number }[];
  /** A closed loop's closing segment, seconds (one full turn of an orbit), else null. */
  closing: number | null;
  /** Measured deviation from the ideal curve, relative to the distance. */
  deviation: number;
}

const DEG = Math.PI / 180;

export function packOrbitSpec(s: OrbitSpec): Float64Array {
  return Float64Array.from([
    ...s.center, ...s.axis, ...s.start, s.radius, s.elevationDeg * DEG, s.turns, s.direction, s.zoom, s.duration,
    s.fov * DEG, s.aspect, s.rho, s.tolerance ?? ORBIT_TOLERANCE,
  ]);
}

export function orbitKeyframes(spec: OrbitSpec): OrbitKeyframes {
  const out = wasm.orbit_keyframes(packOrbitSpec(spec));
  const n = out[0]!;
  const vec = (o: number): Vec3 => [out[o]!, out[o + 1]!, out[o + 2]!];
  const keys = Array.from({ length: n }, (_, i) => {
    const o = 3 + i * KEY_STRIDE;
    return { time: out[o + KEY.time]!, poi: vec(o + KEY.poi), eyeOffset: vec(o + KEY.eyeOffset), up: vec(o + KEY.up), fov: out[o + KEY.vfov]! / DEG };
  });
  return { keys, closing: out[1]! > 0 ? out[1]! : null, deviation: out[2]! };
}
