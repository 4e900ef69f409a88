/**
 * Shot generators through the facade (web/headless/shots, New shot… in the editor):
 * - orbit_generate_ms: one full turn of an orbit around the first keyframe's POI of the
 *   benchmark tour (keys.mjs), as the Orbit dialog makes it: the core chooses the fewest
 *   keyframes within the tolerance (each candidate count sampled and measured) and the
 *   document is built;
 * - spiral_generate_ms: three turns zooming in by 1e-12 (the most a spiral allows).
 * Bundled and run by scripts/bench.mjs; prints one JSON object (milliseconds) and, on
 * stderr, the keyframe counts and deviations.
 */
import { loadNodeCore } from '../../cli/checkout';
import { DEFAULT_SETTINGS, DOCUMENT_FORMAT, DOCUMENT_VERSION, eyeOf, type CameraDocument } from '../../web/headless/model/document';
import { orbitShot, type OrbitShotOptions } from '../../web/headless/shots/orbitShot';
// @ts-expect-error -- plain ESM helpers
import { medianMs } from './timing.mjs';
// @ts-expect-error -- plain ESM helpers
import { tour } from './keys.mjs';

const core = loadNodeCore(process.env.OPTFLOWCAM_ROOT ?? process.cwd());
const doc: CameraDocument = { format: DOCUMENT_FORMAT, version: DOCUMENT_VERSION, scene: { kind: 'none' }, settings: { ...DEFAULT_SETTINGS }, keyframes: tour(20) };
const first = doc.keyframes[0]!;
const orbit: OrbitShotOptions = { center: first.poi, eye: eyeOf(first), turns: 1, direction: 1, zoom: 1, duration: 12, fov: first.fov };
const spiral: OrbitShotOptions = { ...orbit, turns: 3, zoom: 1e-12 };

const results: Record<string, number> = {};
for (const [key, options] of [['orbit_generate_ms', orbit], ['spiral_generate_ms', spiral]] as const) {
  const shot = orbitShot(core, doc, options);
  console.error(`bench: ${key}: ${shot.keyCount} keyframes, deviation ${shot.deviation.toExponential(2)}`);
  results[key] = medianMs(() => orbitShot(core, doc, options));
}
console.log(JSON.stringify(results));
