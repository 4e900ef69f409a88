/**
 * The flat records of the wasm boundary, packed and unpacked in one place
 * (layouts: layout.ts, ARCHITECTURE.md).
 */
import type { CameraView, Keyframe, Parametrization, Vec3 } from '../model/document';
import type { Method } from '../model/document';
import { GAP_STRIDE, KEY, KEY_STRIDE } from './layout';

export const METHOD_CODE: Record<Method, number> = { optflowcam: 0, linear: 1, transformation: 2, 'euclidean-catmull-rom': 3 };
export const ALPHA: Record<Parametrization, number> = { uniform: 0, centripetal: 0.5, chordal: 1 };
const DEG = Math.PI / 180;

export type GapLevel = 'B0' | 'B1' | 'C';
const GAP_LEVELS: readonly GapLevel[] = ['B0', 'B1', 'C'];

/** A genuine discontinuity of the OptFlowCam spline (Sec. 4.5, Fig. 4). */
export interface Gap {
  /** Seconds. */
  time: number;
  /** Between keyframes `segment` and `segment + 1` (0-based, time order). */
  segment: number;
  /** The pyramid level whose shortest rotation flips. */
  level: GapLevel;
  /** Jump of the eye, scene units. */
  eyeJump: number;
  /** Jump of the view orientation, degrees. */
  rotationJumpDeg: number;
}

/** A keyframe inserted by gap repair: a look-at view (FOV vertical, degrees) at a time. */
export interface InsertedKey extends CameraView {
  time: number;
  /** `eye − poi` as the core computed it (−f·s·a, full precision at any zoom); `eye` is `poi + eyeOffset`. */
  eyeOffset: Vec3;
  /** Why it was inserted, in words. */
  reason: string;
  /** The gap it repairs. */
  gap: Gap;
}

export interface GapFix {
  inserted: InsertedKey[];
  /** Gaps still present (empty on success). */
  remaining: Gap[];
  iterations: number;
}

/** One keyframe as its `KEY_STRIDE` record (time, POI, eye offset, up, FOV in radians) at `out[offset]`. */
export function packKey(k: Keyframe, out: Float64Array = new Float64Array(KEY_STRIDE), offset = 0): Float64Array {
  const o = k.eyeOffset;
  out[offset + KEY.time] = k.time;
  for (let j = 0; j < 3; j++) {
    out[offset + KEY.poi + j] = k.poi[j]!;
    out[offset + KEY.eyeOffset + j] = o[j]!;
    out[offset + KEY.up + j] = k.up[j]!;
  }
  out[offset + KEY.vfov] = k.fov * DEG;
  return out;
}

/** Keyframes as the flat `KEY_STRIDE` array. */
export function packKeys(keys: readonly Keyframe[]): Float64Array {
  const out = new Float64Array(keys.length * KEY_STRIDE);
  keys.forEach((k, i) => packKey(k, out, i * KEY_STRIDE));
  return out;
}

function unpackGap(a: Float64Array, o: number): Gap {
  return {
    time: a[o]!,
    segment: a[o + 1]!,
    level: GAP_LEVELS[a[o + 2]!] ?? 'C',
    eyeJump: a[o + 3]!,
    rotationJumpDeg: a[o + 4]! / DEG,
  };
}

/** Gap records, `GAP_STRIDE` each. */
export function unpackGaps(a: Float64Array): Gap[] {
  return Array.from({ length: a.length / GAP_STRIDE }, (_, i) => unpackGap(a, i * GAP_STRIDE));
}

function vec(a: Float64Array, o: number): Vec3 {
  return [a[o]!, a[o + 1]!, a[o + 2]!];
}

/**
 * Why Fix gaps inserted a keyframe, in plain words (the Path panel shows it): where the view
 * would have jumped and by how much. The cause — one of the spline's in-between rotations
 * reaching 180° and flipping to the other way round (Sec. 4.5) — is said without its pyramid level.
 */
export function gapRepairReason(side: 'just before' | 'just after', gap: Gap): string {
  return `Repairs the gap at ${gap.time.toFixed(3)} s (placed ${side} it): without it the view would jump, turning ` +
    `${gap.rotationJumpDeg.toFixed(1)}° while the eye moves ${gap.eyeJump.toPrecision(3)} in an instant, ` +
    'because a rotation between the neighbouring keyframes would flip to the other way round.';
}

/** The result of `fix_gaps`: `[passes, N, M]`, N keyframe + gap records, M gap records. */
export function unpackFix(a: Float64Array): GapFix {
  const [iterations, nInserted, nRemaining] = [a[0]!, a[1]!, a[2]!];
  const record = KEY_STRIDE + GAP_STRIDE;
  const inserted: InsertedKey[] = [];
  for (let i = 0; i < nInserted; i++) {
    const o = 3 + i * record;
    const gap = unpackGap(a, o + KEY_STRIDE);
    const side = a[o]! < gap.time ? 'just before' : 'just after';
    const poi = vec(a, o + KEY.poi);
    const eyeOffset = vec(a, o + KEY.eyeOffset);
    inserted.push({
      time: a[o + KEY.time]!,
      eye: [poi[0] + eyeOffset[0], poi[1] + eyeOffset[1], poi[2] + eyeOffset[2]],
      eyeOffset,
      poi,
      up: vec(a, o + KEY.up),
      fov: a[o + KEY.vfov]! / DEG,
      gap,
      reason: gapRepairReason(side, gap),
    });
  }
  const base = 3 + nInserted * record;
  const remaining = Array.from({ length: nRemaining }, (_, i) => unpackGap(a, base + i * GAP_STRIDE));
  return { inserted, remaining, iterations };
}
