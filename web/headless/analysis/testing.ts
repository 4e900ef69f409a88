/** Fixtures for tests of web/headless/analysis (not used by the app). */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { loadCoreSync, type Core } from '../core/index';
import { DEFAULT_SETTINGS, parseDocument, type CameraDocument, type DocumentSettings, type Keyframe, type Timing } from '../model/document';

const root = fileURLToPath(new URL('../../../', import.meta.url));

/** The real wasm core (build it first: `node scripts/build-core.mjs`). */
export function loadTestCore(): Core {
  return loadCoreSync(readFileSync(`${root}web/headless/core/pkg/optflowcam_core_bg.wasm`));
}

/** A sample scene's default document (`public/scenes/<id>.json`, field `document`), read through parseDocument. */
export function sceneDocument(id: string): CameraDocument {
  const manifest = JSON.parse(readFileSync(`${root}public/scenes/${id}.json`, 'utf8')) as { document: unknown };
  const result = parseDocument(manifest.document);
  if (!result.ok) throw new Error(`${id}: ${result.issues.map((i) => `${i.path}: ${i.message}`).join('; ')}`);
  return result.document;
}

/** The figures of the paper's Fig. 10 (Appendix B). */
export const FIG10 = Object.freeze({ startDistance: 0.651126, endDistance: 0.0651126, poiDistance: 47.3825 });

/**
 * The Fig. 10 case as two keyframes, 0 s and 10 s. Construction (the paper gives
 * only the three distances): POIs m0 = (0, 0, 0) and m1 = (47.3825, 0, 0); both
 * cameras look along −Z with up +Y, so the eye offsets are (0, 0, 0.651126) and
 * (0, 0, 0.0651126); vertical FOV 50°, aspect 16:9 (the paper's a_xz).
 */
export function fig10Keys(): Keyframe[] {
  const { startDistance, endDistance, poiDistance } = FIG10;
  return [
    { id: 'k1', time: 0, poi: [0, 0, 0], eyeOffset: [0, 0, startDistance], up: [0, 1, 0], fov: 50, origin: 'user' },
    { id: 'k2', time: 10, poi: [poiDistance, 0, 0], eyeOffset: [0, 0, endDistance], up: [0, 1, 0], fov: 50, origin: 'user' },
  ];
}

/** Default settings with the given changes. */
export function testSettings(patch: Partial<Omit<DocumentSettings, 'timing'>> = {}, timing: Partial<Timing> = {}): DocumentSettings {
  return { ...DEFAULT_SETTINGS, ...patch, timing: { ...DEFAULT_SETTINGS.timing, ...timing } };
}
