/**
 * The point of interest of each recorded camera — what a recording does not say.
 *
 * Any POI on the view ray shows the same image, and the fit measures deviations to the
 * nearest of them (core-rs/src/fit/mod.rs), so the POI only shapes the keyframes: where the
 * user will find each keyframe's POI and how the spline between them zooms. The rules, in
 * order of preference:
 *
 * 1. **file**: our baked CSV/JSON carry the POI; it is kept.
 * 2. **surface**: with a scene, the first surface along the view ray (the editor raycasts,
 *    as Add keyframe does at the screen centre), probed every {@link SURFACE_PROBE_STEP_S} s
 *    (at most {@link SURFACE_PROBES_MAX} rays, {@link surfaceProbes}); other frames, and
 *    probes whose ray misses, take the distance interpolated (in log) from the nearest hits.
 * 3. **converge**: without hits, the point nearest to the view rays of the frames within
 *    ±{@link CONVERGE_WINDOW_S} s: the orbit centre of a turntable, the target of a zoom-in.
 *    Only where those rays span at least {@link CONVERGE_MIN_ANGLE_DEG}° and the point lies
 *    ahead of the camera; other frames are interpolated as above.
 * 4. **extent**: when nothing else applies, the distance to the scene's centre, or without
 *    a scene half the extent of the recorded eye path (1 scene unit if the eye never moves).
 *
 * Distances of rules 2 and 3 are smoothed — a running median then a running mean of
 * `ln d` over ±{@link SMOOTH_WINDOW_S} s — so the POI does not jump where the ray crosses
 * a silhouette (a jump would cost keyframes and look wrong in the editor).
 */
import type { Vec3 } from '../model/document';
import type { Recording } from './recording';
import { add, cross, dot, length, scale, sub } from './vec';

export const CONVERGE_WINDOW_S = 1;
export const CONVERGE_MIN_ANGLE_DEG = 2;
export const SMOOTH_WINDOW_S = 0.25;
export const SURFACE_PROBE_STEP_S = 0.1;
export const SURFACE_PROBES_MAX = 150;

/** The frames whose view ray is raycast for the surface rule: evenly spread, first and last included. */
export function surfaceProbes(frames: number, fps: number): number[] {
  const count = Math.min(frames, SURFACE_PROBES_MAX, Math.max(2, Math.ceil(frames / Math.max(1, SURFACE_PROBE_STEP_S * fps))));
  if (count >= frames) return Array.from({ length: frames }, (_, i) => i);
  return [...new Set(Array.from({ length: count }, (_, i) => Math.round((i * (frames - 1)) / (count - 1))))];
}

export type PoiRule = 'file' | 'surface' | 'converge' | 'extent';

export interface PoiChoice {
  rule: PoiRule;
  /** One sentence for the import dialog / CLI. */
  description: string;
  /** Per frame. */
  pois: Vec3[];
  /** Per frame: eye − POI (exact for the distance rules, so precision survives any zoom). */
  offsets: Vec3[];
}

export interface PoiContext {
  /**
   * Per frame: the distance from the eye along the view ray to the first scene surface;
   * null where the ray missed, undefined where it was not probed ({@link surfaceProbes}).
   */
  surface?: readonly (number | null | undefined)[];
  /** The scene's bounding sphere. */
  bounds?: { center: Vec3; radius: number };
}

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

const usable = (v: number | null | undefined): v is number => v !== null && v !== undefined && v > 0 && Number.isFinite(v);

/** Fills the unknowns of `d` by log-linear interpolation between known neighbours (ends: the nearest). */
function fillGaps(d: readonly (number | null | undefined)[]): number[] {
  const known = d.flatMap((v, i) => (usable(v) ? [i] : []));
  return d.map((v, i) => {
    if (usable(v)) return v;
    const after = known.find((k) => k > i);
    const before = [...known].reverse().find((k) => k < i);
    if (before === undefined) return d[after!]!;
    if (after === undefined) return d[before]!;
    const u = (i - before) / (after - before);
    return Math.exp(Math.log(d[before]!) * (1 - u) + Math.log(d[after]!) * u);
  });
}

function windowed(values: readonly number[], half: number, reduce: (w: number[]) => number): number[] {
  return values.map((_, i) => reduce(values.slice(Math.max(0, i - half), i + half + 1)));
}

const median = (w: number[]) => [...w].sort((a, b) => a - b)[w.length >> 1]!;
const mean = (w: number[]) => w.reduce((s, v) => s + v, 0) / w.length;

/** Running median, then running mean, of ln d over ±SMOOTH_WINDOW_S. */
function smooth(d: readonly number[], fps: number): number[] {
  const half = Math.max(1, Math.round(SMOOTH_WINDOW_S * fps));
  const logs = d.map(Math.log);
  return windowed(windowed(logs, half, median), half, mean).map(Math.exp);
}

/**
 * The point nearest (least squares) to the view rays of frames `lo..hi`, as a distance
 * along frame `i`'s ray; null when the rays are too close to parallel or the point is not
 * ahead. Coordinates relative to frame `i`'s eye, so a zoom to 10⁻¹¹ keeps its digits.
 */
function convergence(rec: Recording, i: number, lo: number, hi: number): number | null {
  const origin = rec.frames[i]!.eye;
  const m = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  const b = [0, 0, 0];
  for (let j = lo; j <= hi; j++) {
    const { eye, forward: a } = rec.frames[j]!;
    const e = sub(eye, origin);
    for (let r = 0; r < 3; r++) {
      for (let c = 0; c < 3; c++) {
        const p = (r === c ? 1 : 0) - a[r]! * a[c]!;
        m[3 * r + c]! += p;
        b[r]! += p * e[c]!;
      }
    }
  }
  const n = hi - lo + 1;
  const col = (c: number): Vec3 => [m[c]!, m[3 + c]!, m[6 + c]!];
  const det = dot(col(0), cross(col(1), col(2)));
  // Rays spread by θ make the smallest eigenvalue of Σ(I − aaᵀ)/n about θ²/4 (the others are about 1).
  const spread = (CONVERGE_MIN_ANGLE_DEG * Math.PI) / 180;
  if (!(det / n ** 3 > (spread * spread) / 4)) return null;
  const bv: Vec3 = [b[0]!, b[1]!, b[2]!];
  const p: Vec3 = [
    dot(bv, cross(col(1), col(2))) / det,
    dot(col(0), cross(bv, col(2))) / det,
    dot(col(0), cross(col(1), bv)) / det,
  ];
  const forward = rec.frames[i]!.forward;
  const d = dot(p, forward);
  // Ahead of the camera and within a 45° cone of its view.
  return d > 0 && length(sub(p, scale(forward, d))) <= d ? d : null;
}

function extentDistance(rec: Recording, context: PoiContext): { d: number[]; description: string } {
  const bounds = context.bounds;
  if (bounds && bounds.radius > 0) {
    const d = rec.frames.map((f) => Math.max(length(sub(bounds.center, f.eye)), bounds.radius * 1e-6));
    return { d, description: 'the distance from the eye to the centre of the scene, along the view' };
  }
  const lo: Vec3 = [Infinity, Infinity, Infinity];
  const hi: Vec3 = [-Infinity, -Infinity, -Infinity];
  for (const f of rec.frames) for (let k = 0; k < 3; k++) (lo[k] = Math.min(lo[k]!, f.eye[k]!)), (hi[k] = Math.max(hi[k]!, f.eye[k]!));
  const half = 0.5 * length(sub(hi, lo));
  return half > 0
    ? { d: rec.frames.map(() => half), description: `half the extent of the recorded eye path (${half.toPrecision(3)} scene units) ahead of the eye` }
    : { d: rec.frames.map(() => 1), description: 'one scene unit ahead of the eye (the eye never moves and there is no scene)' };
}

function alongRays(rec: Recording, d: readonly number[]): { pois: Vec3[]; offsets: Vec3[] } {
  const offsets = rec.frames.map((f, i) => scale(f.forward, -d[i]!));
  return { offsets, pois: rec.frames.map((f, i) => add(f.eye, scale(f.forward, d[i]!))) };
}

/** Chooses the POI of every frame of `rec` (module docs). */
export function choosePoi(rec: Recording, context: PoiContext = {}): PoiChoice {
  const frames = rec.frames;
  if (frames.every((f) => f.poi && length(sub(f.eye, f.poi)) > 0)) {
    return { rule: 'file', description: 'POI: as stored in the file.', pois: frames.map((f) => f.poi!), offsets: frames.map((f) => sub(f.eye, f.poi!)) };
  }
  const surface = context.surface;
  const probed = surface?.filter((h) => h !== undefined).length ?? 0;
  const hits = surface?.filter(usable).length ?? 0;
  if (surface && hits > 0) {
    const d = smooth(fillGaps(surface), rec.fps);
    const missed = probed - hits;
    const note = missed > 0 ? `; ${plural(missed, 'ray')} missed` : '';
    return { rule: 'surface', description: `POI: the scene surface along the view ray (${hits} of ${plural(probed, 'probe')} hit it${note}; interpolated between), smoothed over ±${SMOOTH_WINDOW_S} s.`, ...alongRays(rec, d) };
  }
  const half = Math.max(1, Math.round(CONVERGE_WINDOW_S * rec.fps));
  const converged = frames.map((_, i) => convergence(rec, i, Math.max(0, i - half), Math.min(frames.length - 1, i + half)));
  const valid = converged.filter((d) => d !== null).length;
  const sceneNote = context.surface ? 'the view rays never hit the scene, so ' : '';
  if (valid > 0) {
    const d = smooth(fillGaps(converged), rec.fps);
    const note = valid < frames.length ? `; ${plural(frames.length - valid, 'frame')} interpolated` : '';
    return { rule: 'converge', description: `POI: ${sceneNote}where the view rays of the surrounding ±${CONVERGE_WINDOW_S} s converge (${valid} of ${frames.length} frames${note}), smoothed over ±${SMOOTH_WINDOW_S} s.`, ...alongRays(rec, d) };
  }
  const extent = extentDistance(rec, context);
  return { rule: 'extent', description: `POI: ${sceneNote}${extent.description} (the view rays do not converge).`, ...alongRays(rec, extent.d) };
}
