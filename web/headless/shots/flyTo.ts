/**
 * "New shot…" → Fly to and Tour: a keyframe that frames a point or an object,
 * appended with the duration that makes its segment's perceived speed (the paper's
 * image-flow metric, metric units per second) the shot's "Fly-to speed".
 *
 * Framing: the camera keeps the last keyframe's view direction, up and FOV and looks
 * at the target's centre from the distance where a sphere of the target's radius fills
 * the narrower of the two fields of view with FRAMING_MARGIN to spare. A bare point
 * (no bounds) keeps the last keyframe's distance to its POI.
 *
 * Pacing: the segment's metric length depends a little on its own duration (its
 * neighbours' knots shape the spline), so the duration is found by fixed-point
 * iteration, Δt ← L(Δt) / speed, measured by the core's arc-length table each time
 * (converges in a few steps: L varies slowly with Δt).
 */
import type { Core } from '../core/index';
import { keyframeFromView, newKeyframeId, viewOf } from '../model/document';
import { addKeyframe } from '../model/edit';
import { pathEnd } from '../model/time';
import type { CameraDocument, CameraView, Keyframe, Settings, Vec3 } from '../model/schema';

/** The target's sphere fills this fraction of the narrower field of view (1 / 1.2: some room around it). */
export const FRAMING_MARGIN = 1.2;
/** Fly-to speed when the shot cannot say (fewer than two keyframes, or a shot that does not move), metric units per second. */
export const DEFAULT_FLY_SPEED = 0.5;
/** The fixed-point iteration stops when the duration changes by less than this fraction. */
const PACE_RELATIVE_STEP = 1e-6;
const PACE_MAX_STEPS = 12;
/** Durations are kept within [this, LIMITS-friendly 1e5] seconds. */
const MIN_SEGMENT_SECONDS = 1e-3;
const MAX_SEGMENT_SECONDS = 1e5;

export interface FlyTarget {
  /** What to look at (the centre of an object's bounds, or the clicked point). */
  center: Vec3;
  /** Radius of the object's bounding sphere, scene units; null for a bare point. */
  radius: number | null;
}

type PathMaker = Pick<Core, 'path'>;

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const norm = (a: Vec3) => Math.hypot(a[0], a[1], a[2]);

/** The view that frames `target` from `from`'s direction (module docs). */
export function framingView(target: FlyTarget, from: CameraView, aspect: number): CameraView {
  const offset = sub(from.eye, from.poi);
  const length = norm(offset);
  const direction: Vec3 = [offset[0] / length, offset[1] / length, offset[2] / length];
  const halfV = (from.fov * Math.PI) / 360;
  const halfNarrow = Math.min(halfV, Math.atan(aspect * Math.tan(halfV)));
  const distance = target.radius !== null && target.radius > 0 ? (FRAMING_MARGIN * target.radius) / Math.sin(halfNarrow) : length;
  const c = target.center;
  return { eye: [c[0] + direction[0] * distance, c[1] + direction[1] * distance, c[2] + direction[2] * distance], poi: [...c], up: [...from.up], fov: from.fov };
}

/** The shot's mean perceived speed, metric length ÷ duration (metric units per second), or null without a moving path. */
export function meanSpeed(core: PathMaker, keys: readonly Keyframe[], settings: Settings): number | null {
  if (keys.length < 2) return null;
  const path = core.path(keys, settings);
  try {
    const table = path.arcLengthTable();
    const seconds = pathEnd(keys, settings) - keys[0]!.time;
    const speed = table.total / seconds;
    return speed > 0 && Number.isFinite(speed) ? speed : null;
  } finally {
    path.free();
  }
}

/** Metric length of the last segment of `keys` (the one ending at the last keyframe). */
function lastSegmentLength(core: PathMaker, keys: readonly Keyframe[], settings: Settings): number {
  const path = core.path(keys, { ...settings, loop: undefined });
  try {
    const { times, lengths } = path.arcLengthTable();
    const t = keys[keys.length - 2]!.time;
    const i = times.indexOf(t);
    return lengths[lengths.length - 1]! - lengths[i]!;
  } finally {
    path.free();
  }
}

export interface Appended {
  document: CameraDocument;
  /** The new keyframe's id. */
  id: string;
  /** Its segment's duration, seconds, and that segment's measured perceived speed. */
  seconds: number;
  speed: number;
}

/**
 * `doc` with a keyframe at `view` appended after its last keyframe, timed so the new
 * segment's perceived speed is `speed` (module docs). A document without keyframes first
 * gets `start` (the current view) at time 0. Throws a RangeError for a view the document
 * refuses, and the core's CoreError for a path it refuses.
 */
export function appendPaced(core: PathMaker, doc: CameraDocument, view: CameraView, speed: number, start: CameraView): Appended {
  if (!(speed > 0) || !Number.isFinite(speed)) throw new RangeError(`The fly-to speed must be a positive number of metric units per second; got ${speed}.`);
  let base = doc;
  if (base.keyframes.length === 0) base = add(base, { ...keyframeFromView(start), time: 0, origin: 'user' }).document;
  const last = base.keyframes[base.keyframes.length - 1]!;
  const camera = keyframeFromView(view);
  const candidate = (seconds: number): Keyframe[] => [...base.keyframes, { ...camera, id: newKeyframeId(base), time: last.time + seconds, origin: 'user' }];
  let seconds = 1;
  let length = 0;
  for (let step = 0; step < PACE_MAX_STEPS; step++) {
    length = lastSegmentLength(core, candidate(seconds), base.settings);
    const next = Math.min(MAX_SEGMENT_SECONDS, Math.max(MIN_SEGMENT_SECONDS, length / speed));
    const done = Math.abs(next - seconds) <= PACE_RELATIVE_STEP * seconds;
    seconds = next;
    if (done) break;
  }
  const result = add(base, { ...camera, time: last.time + seconds, origin: 'user' });
  return { document: result.document, id: result.id, seconds, speed: lastSegmentLength(core, result.document.keyframes, base.settings) / seconds };
}

function add(doc: CameraDocument, k: Omit<Keyframe, 'id'>) {
  const result = addKeyframe(doc, k);
  if (result.issues.length > 0) throw new RangeError(result.issues.map((i) => i.message).join(' '));
  return result;
}

/** Tour: one paced keyframe per target, in order, each framed from the previous keyframe's direction. */
export function appendTour(core: PathMaker, doc: CameraDocument, targets: readonly FlyTarget[], speed: number, start: CameraView): { document: CameraDocument; ids: string[]; seconds: number[] } {
  let next = doc;
  const ids: string[] = [];
  const seconds: number[] = [];
  for (const target of targets) {
    const from = next.keyframes.length > 0 ? viewOf(next.keyframes[next.keyframes.length - 1]!) : start;
    const step = appendPaced(core, next, framingView(target, from, doc.settings.aspect), speed, start);
    next = step.document;
    ids.push(step.id);
    seconds.push(step.seconds);
  }
  return { document: next, ids, seconds };
}
