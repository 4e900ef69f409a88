/**
 * A recorded camera path as the importers read it from a file: one camera per frame with its
 * eye, view direction, up and vertical FOV. The point of interest is what a recording does
 * not know (poi.ts chooses it), except in our own baked CSV/JSON, which carry it.
 *
 * Conventions (ARCHITECTURE.md): world right-handed, Y up, scene units, seconds; `forward`
 * is the unit view direction (a glTF / three.js camera's local −Z in world space), `up` the
 * unit camera up (local +Y), exactly orthogonal to `forward`; `vfov` vertical, radians.
 */
import type { Vec3 } from '../model/document';

/** A file that cannot be imported; the message is for the user. */
export class ImportError extends Error {
  override name = 'ImportError';
}

export type RecordingFormat = 'gltf' | 'gsc' | 'csv' | 'json' | 'colmap' | 'transforms' | 'nerfstudio';

export interface RecordedFrame {
  /** Seconds. */
  time: number;
  eye: Vec3;
  /** Unit view direction. */
  forward: Vec3;
  /** Unit up, orthogonal to `forward`. */
  up: Vec3;
  /** Vertical field of view, radians. */
  vfov: number;
  /** The file's point of interest (our baked CSV/JSON only). */
  poi?: Vec3;
  /**
   * How far the file's number format can have moved this eye, scene units (glTF: float32
   * rounding of the animated translations); absent when the file is exact enough to ignore.
   */
  eyePrecision?: number;
  /** The image this camera took (captures), for messages. */
  image?: string;
}

export interface Recording {
  format: RecordingFormat;
  /** What was recorded, for messages: the camera's name, or the file's. */
  name: string;
  /** Strictly increasing times. */
  frames: RecordedFrame[];
  /** Frames per second of the recording (the imported document's fps). */
  fps: number;
  /** Output aspect (width / height) when the file states it (a glTF camera's aspectRatio). */
  aspect?: number;
  /** False when the file has no field of view and `vfov` is an assumption (.gsc). */
  fovFromFile: boolean;
  /** How the file was read, one sentence each (resampling, units, assumptions). */
  notes: string[];
}

/** Frames per second from the spacing of `times`: the median step, rounded to a whole rate when within 0.5 %. */
export function rateOf(times: readonly number[]): number | null {
  const steps = times.slice(1).map((t, i) => t - times[i]!).filter((d) => d > 0).sort((a, b) => a - b);
  if (steps.length === 0) return null;
  const rate = 1 / steps[Math.floor(steps.length / 2)]!;
  const whole = Math.round(rate);
  return Math.abs(rate - whole) <= 0.005 * rate ? whole : rate;
}
