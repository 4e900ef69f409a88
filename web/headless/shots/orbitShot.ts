/**
 * "New shot…" → Orbit and Spiral: keyframes around a centre (the current POI or a
 * picked point) from the current view, made by the core (core-rs/src/orbit.rs: the
 * fewest keyframes whose geodesic Catmull-Rom stays within ORBIT_TOLERANCE of the
 * ideal circle or logarithmic spiral; one full turn of an orbit is a closed loop).
 * The shot replaces the document's keyframes with ordinary user keyframes; the
 * editor applies it as one undo entry.
 */
import type { Core, OrbitSpec } from '../core/index';
import { newKeyframeId } from '../model/document';
import { setLoop } from '../model/loop';
import type { CameraDocument, Keyframe, Vec3 } from '../model/schema';

/** The world's up (Y up): the orbit's axis. */
export const ORBIT_AXIS: Vec3 = [0, 1, 0];
/** Elevations are kept within ±this many degrees (the core refuses the pole, where the azimuth is undefined). */
export const MAX_ELEVATION_DEG = 89;

export interface OrbitShotOptions {
  center: Vec3;
  /** Where the camera is now: the orbit starts at its azimuth. */
  eye: Vec3;
  /** Distance from the centre at the start; default the current distance |eye − centre|. */
  distance?: number;
  /** Degrees above the horizontal plane through the centre; default the current elevation. */
  elevationDeg?: number;
  turns: number;
  direction: 1 | -1;
  /** Distance at the end ÷ at the start: 1 an orbit, otherwise a spiral (1e-12 … 1e12). */
  zoom: number;
  /** Seconds. */
  duration: number;
  /** Vertical FOV of every keyframe, degrees. */
  fov: number;
}

export interface OrbitShot {
  document: CameraDocument;
  keyCount: number;
  /** The closing segment of a loop, seconds; null for an open path. */
  closing: number | null;
  /** The core's measured deviation from the ideal curve, relative to the distance. */
  deviation: number;
}

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const norm = (a: Vec3) => Math.hypot(a[0], a[1], a[2]);

/** The current view's distance from `center` and elevation (degrees, clamped to ±MAX_ELEVATION_DEG). */
export function viewAround(center: Vec3, eye: Vec3): { distance: number; elevationDeg: number } {
  const offset = sub(eye, center);
  const distance = norm(offset);
  const sine = distance > 0 ? dot(offset, ORBIT_AXIS) / distance : 0;
  const elevationDeg = Math.max(-MAX_ELEVATION_DEG, Math.min(MAX_ELEVATION_DEG, (Math.asin(Math.max(-1, Math.min(1, sine))) * 180) / Math.PI));
  return { distance, elevationDeg };
}

/** The spec the core takes for `options` in `doc`'s settings. */
export function orbitSpec(doc: CameraDocument, o: OrbitShotOptions): OrbitSpec {
  const around = viewAround(o.center, o.eye);
  const offset = sub(o.eye, o.center);
  // Straight above or below the centre the azimuth is undefined: start towards +Z.
  const planar = norm(sub(offset, ORBIT_AXIS.map((a) => a * dot(offset, ORBIT_AXIS)) as Vec3));
  const start: Vec3 = planar > 1e-9 * Math.max(norm(offset), 1e-300) ? offset : [0, 0, 1];
  return {
    center: o.center,
    axis: ORBIT_AXIS,
    start,
    radius: o.distance ?? around.distance,
    elevationDeg: o.elevationDeg ?? around.elevationDeg,
    turns: o.turns,
    direction: o.direction,
    zoom: o.zoom,
    duration: o.duration,
    fov: o.fov,
    aspect: doc.settings.aspect,
    rho: doc.settings.rho,
  };
}

/**
 * The orbit or spiral as a document: `doc` with its keyframes replaced (times from the
 * first keyframe's, or 0), `settings.loop` set for one full turn of an orbit and removed
 * otherwise. Throws the core's CoreError for options it refuses (the message says which).
 */
export function orbitShot(core: Pick<Core, 'orbitKeyframes'>, doc: CameraDocument, o: OrbitShotOptions): OrbitShot {
  const made = core.orbitKeyframes(orbitSpec(doc, o));
  const t0 = doc.keyframes[0]?.time ?? 0;
  const keyframes: Keyframe[] = [];
  for (const k of made.keys) {
    const id = newKeyframeId({ ...doc, keyframes });
    keyframes.push({ id, time: t0 + k.time, poi: k.poi, eyeOffset: k.eyeOffset, up: k.up, fov: o.fov, origin: 'user' });
  }
  const document = setLoop({ ...doc, keyframes }, made.closing);
  return { document, keyCount: keyframes.length, closing: made.closing, deviation: made.deviation };
}
