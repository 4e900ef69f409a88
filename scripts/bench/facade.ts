/**
 * Benchmarks of the wasm core through the TypeScript facade in Node, against
 * three.js's CatmullRomCurve3 on the same keyframes. Bundled and run by
 * scripts/bench.mjs; prints one JSON object.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { CatmullRomCurve3, Vector3 } from 'three';
import { loadCoreSync } from '../../web/core/index';
import { keyframesFromVectors, type VectorCamera } from '../../web/core/vectorKeys';
import { eyeOf, type Keyframe, type Settings } from '../../web/model/document';
// @ts-expect-error -- plain ESM helpers
import { tour } from "./keys.mjs";
// @ts-expect-error -- plain ESM helpers
import { medianMs } from './timing.mjs';

const root = process.env.OPTFLOWCAM_ROOT ?? process.cwd();
const core = loadCoreSync(readFileSync(join(root, 'web/core/pkg/optflowcam_core_bg.wasm')));
const settings: Settings = { method: 'optflowcam', parametrization: 'centripetal', rho: Math.SQRT2, fps: 30, aspect: 16 / 9 };

function times(keys: Keyframe[], count: number): Float64Array {
  const [a, b] = [keys[0]!.time, keys[keys.length - 1]!.time];
  return Float64Array.from({ length: count }, (_, i) => a + ((b - a) * i) / (count - 1));
}

const six: Keyframe[] = tour(6);
const twenty: Keyframe[] = tour(20);
const t200 = times(six, 200);
const t2000 = times(twenty, 2000);

const wasm6 = medianMs(() => core.samplePath(six, settings, t200));
const wasm20 = medianMs(() => core.samplePath(twenty, settings, t2000));

// three.js: centripetal CatmullRomCurve3 on the eye points and on the POI points, 200 samples each.
const eyes = six.map((k) => new Vector3(...eyeOf(k)));
const pois = six.map((k) => new Vector3(...k.poi));
const target = new Vector3();
const threeOut = new Float64Array(200 * 6);
const three6 = medianMs(() => {
  const eyeCurve = new CatmullRomCurve3(eyes, false, 'centripetal');
  const poiCurve = new CatmullRomCurve3(pois, false, 'centripetal');
  for (let i = 0; i < 200; i++) {
    const u = i / 199;
    eyeCurve.getPoint(u, target);
    threeOut[6 * i] = target.x;
    threeOut[6 * i + 1] = target.y;
    threeOut[6 * i + 2] = target.z;
    poiCurve.getPoint(u, target);
    threeOut[6 * i + 3] = target.x;
    threeOut[6 * i + 4] = target.y;
    threeOut[6 * i + 5] = target.z;
  }
});

// Fig. 4-like gap case from the vectors (sp4_generic): detect and repair.
const spline = JSON.parse(readFileSync(join(root, 'core-rs/tests/vectors/spline.json'), 'utf8')) as { cases: { id: string; keys: VectorCamera[]; knots: number[] }[] };
const sp4 = spline.cases.find((c) => c.id === 'sp4_generic')!;
const gapKeys: Keyframe[] = keyframesFromVectors(sp4.keys, sp4.knots, 30);
const gapSettings = { ...settings, aspect: 1 };
const fix = core.fixGaps(gapKeys, gapSettings);
if (fix.inserted.length === 0 || fix.remaining.length > 0) throw new Error('the gap benchmark case no longer has a repairable gap');
const gapfix = medianMs(() => core.fixGaps(gapKeys, gapSettings));

console.log(
  JSON.stringify({
    wasm_spline_6key_200: wasm6,
    wasm_spline_20key_2000: wasm20,
    threejs_catmullrom_eye_poi_6key_200: three6,
    wasm_gapfix_fig4: gapfix,
  }),
);
