/** Builders for tests of web/headless/model (not used by the app). */
import { DEFAULT_SETTINGS, DOCUMENT_FORMAT, DOCUMENT_VERSION, type CameraDocument, type Keyframe, type Vec3 } from './schema';
import { subVec3 } from './keyframeCamera';

/** Keyframe camera fields for an absolute `eye` looking at `poi`: `{ poi, eyeOffset: eye − poi }`. */
export function looking(eye: Vec3, poi: Vec3): Pick<Keyframe, 'poi' | 'eyeOffset'> {
  return { poi, eyeOffset: subVec3(eye, poi) };
}

/** A user keyframe at `time` looking from (0, 1, 5 + time) to the origin, fov 50°. */
export function testKey(id: string, time: number, patch: Partial<Keyframe> = {}): Keyframe {
  return { id, time, poi: [0, 0, 0], eyeOffset: [0, 1, 5 + time], up: [0, 1, 0], fov: 50, origin: 'user', ...patch };
}

/** A valid current-version document holding `keys` (sorted by the caller). */
export function testDocument(keys: Keyframe[] = [testKey('k1', 0), testKey('k2', 2), testKey('k3', 5)]): CameraDocument {
  return { format: DOCUMENT_FORMAT, version: DOCUMENT_VERSION, scene: { kind: 'sample', id: 'tabletop' }, settings: { ...DEFAULT_SETTINGS }, keyframes: keys };
}

/** One keyframe of a version-1 document: an absolute eye. */
export interface VersionOneKey {
  time: number;
  eye: Vec3;
  poi: Vec3;
  fov?: number;
  origin?: 'user' | 'inserted';
}

/** A document as the version-1 editor saved it (keyframes with absolute eyes, ids k1, k2, …), as untrusted JSON data. */
export function versionOneDocument(keys: readonly VersionOneKey[]): Record<string, unknown> {
  return {
    format: DOCUMENT_FORMAT,
    version: 1,
    scene: { kind: 'sample', id: 'tabletop' },
    settings: { method: 'optflowcam', parametrization: 'centripetal', rho: Math.SQRT2, fps: 30, aspect: 16 / 9 },
    keyframes: keys.map((k, i) => ({ id: `k${i + 1}`, time: k.time, eye: k.eye, poi: k.poi, up: [0, 1, 0], fov: k.fov ?? 50, origin: k.origin ?? 'user' })),
  };
}

/** `keys` with the version-2 global "Ease in/out" as version 3 stores it: the first eases out, the last eases in, both at full strength. */
export function easedEnds(keys: readonly Keyframe[]): Keyframe[] {
  return keys.map((k, i) => (i === 0 ? { ...k, easeOut: 1 } : i === keys.length - 1 ? { ...k, easeIn: 1 } : k));
}

/** A JSON round trip: what a saved file would give back, as untrusted input. */
export function asJson(value: unknown): Record<string, any> {
  return JSON.parse(JSON.stringify(value));
}
