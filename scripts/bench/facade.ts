/**
 * Benchmarks of the wasm core through the TypeScript facade in Node, against
 * three.js's CatmullRomCurve3 on the same keyframes, and of the path handle
 * (core.path): what a drag's commit costs on a 1000-keyframe path, gap repair
 * on 200 keyframes, and whole-path queries on 20 / 200 / 1000 keyframes
 * (2000 / 20000 / 100000 samples; the tour generator, 2 s per keyframe).
 * Bundled and run by scripts/bench.mjs; prints a table on stderr and one JSON
 * object on stdout.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { CatmullRomCurve3, Vector3 } from 'three';
import type { CorePath } from '../../web/headless/core/index';
import { loadNodeCore } from '../../cli/checkout';
import { buildTimeWarp, evenTimes, samplePlayback, timeWarpFromTable } from '../../web/headless/analysis/timing';
import { keyframesFromVectors, type VectorCamera } from '../../web/headless/core/vectorKeys';
import { eyeOf, type DocumentSettings, type Keyframe, type Settings, type Timing } from '../../web/headless/model/document';
// @ts-expect-error -- plain ESM helpers
import { tour } from "./keys.mjs";
// @ts-expect-error -- plain ESM helpers
import { medianMs } from './timing.mjs';

// The checkout whose core is measured (scripts/bench.mjs sets it; an A/B run points it at another build).
const root = process.env.OPTFLOWCAM_ROOT ?? process.cwd();
const core = loadNodeCore(root);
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

// ---- the path handle ----

/** Keyframe `i` of `keys` with its eye moved (the POI kept) by a small step that alternates, so every edit changes the path. */
function nudged(keys: Keyframe[], i: number, round: number): Keyframe {
  const k = keys[i]!;
  const d = 0.05 * ((round % 7) - 3);
  return { ...k, eyeOffset: [k.eyeOffset[0] + d, k.eyeOffset[1] + 0.5 * d, k.eyeOffset[2] - d] };
}

const SAMPLES_PER_KEY = 100;
const results: Record<string, number> = {};

/**
 * A drag's commit on a 1000-keyframe path at 100000 samples, as the editor runs it
 * (web/browser/editor/displayPath.ts): the in-place edit of the moved keyframe, the gaps (only
 * its four segments are searched again), the warp, and the display samples of the
 * changed range. With constant speed, the warp is measured again and every sample moves.
 */
function commitCost(timing: Timing): number {
  const keys = tour(1000);
  const s: DocumentSettings = { ...settings, timing };
  const count = SAMPLES_PER_KEY * keys.length;
  const path = core.path(keys, s);
  path.gaps();
  let round = 0;
  const middle = 500;
  const time = medianMs(() => {
    const change = path.replaceKey(middle, nudged(keys, middle, round++));
    path.gaps();
    const warp = buildTimeWarp(path, keys, s);
    if (warp.identity) {
      const [t0, t1] = [keys[0]!.time, keys[keys.length - 1]!.time];
      const first = Math.ceil(((change.start - t0) / (t1 - t0)) * (count - 1));
      const last = Math.floor(((change.end - t0) / (t1 - t0)) * (count - 1));
      path.sampleUniform(count, first, last);
    } else {
      samplePlayback(path, keys, s, warp, evenTimes(warp.start, warp.end, count));
    }
  }, { reps: 21 });
  path.free();
  return time;
}
results.wasm_commit_1000key = commitCost({ mode: 'keyframes' });
results.wasm_commit_1000key_constant_speed = commitCost({ mode: 'constant-speed' });

/**
 * Re-timing a 1000-keyframe path (web/headless/analysis/timing.ts) with holds (every 7th keyframe,
 * 0.5 s), eases (every 5th eases in and out, strength 0.6) and a speed limit (half the
 * path's peak speed, so it binds): the warp built from the measured arc length (the core's
 * `arcLengthTable`, measured once outside the timing; see wasm_arclength_1000key) plus the
 * path times of 100000 display samples — what the editor computes after a timing change.
 */
function retimeCost(): { ms: number; extension: number; bound: number } {
  const keys: Keyframe[] = tour(1000).map((k: Keyframe, i: number) => ({
    ...k,
    ...(i % 7 === 3 ? { hold: 0.5 } : {}),
    ...(i % 5 === 2 ? { easeIn: 0.6, easeOut: 0.6 } : {}),
  }));
  const path = core.path(keys, settings);
  const table = path.arcLengthTable();
  path.free();
  let peak = 0;
  for (let j = 0; j < table.startSpeeds.length; j++) peak = Math.max(peak, table.startSpeeds[j]!, table.endSpeeds[j]!);
  const timing: Timing = { mode: 'keyframes', maxSpeed: 0.5 * peak };
  let warp = timeWarpFromTable(keys, { timing }, table);
  const ms = medianMs(() => {
    warp = timeWarpFromTable(keys, { timing }, table);
    warp.pathTimes(evenTimes(warp.start, warp.end, SAMPLES_PER_KEY * keys.length));
  }, { reps: 21 });
  return { ms, extension: warp.limit!.extension, bound: warp.limit!.bound.length };
}
const retime = retimeCost();
results.timing_retime_1000key_ms = retime.ms;
console.error(`timing_retime_1000key_ms: ${retime.ms.toFixed(2)} ms (the limit binds in ${retime.bound} stretches and adds ${retime.extension.toFixed(1)} s)`);

// Gap repair on 200 keyframes (one-shot: validation, path, search, insertion passes).
const keys200: Keyframe[] = tour(200);
results.wasm_fixgaps_200key = medianMs(() => core.fixGaps(keys200, settings), { reps: 21 });

// Whole-path series: cost linear in keyframes and samples.
const series: string[] = [];
for (const n of [20, 200, 1000]) {
  const keys = tour(n);
  const count = SAMPLES_PER_KEY * n;
  const path: CorePath = core.path(keys, settings);
  const timed = {
    build: medianMs(() => core.path(keys, settings).free(), { reps: 11 }),
    sample: medianMs(() => core.sampleUniform(keys, settings, count), { reps: 11 }),
    gaps: medianMs(() => core.findGaps(keys, settings), { reps: 11 }),
    fixgaps: medianMs(() => core.fixGaps(keys, settings), { reps: 11 }),
    arclength: medianMs(() => path.arcLengthTable(), { reps: 11 }),
  };
  path.free();
  for (const [what, ms] of Object.entries(timed)) results[`wasm_${what}_${n}key`] = ms;
  series.push(`  ${String(n).padStart(4)} keys, ${String(count).padStart(6)} samples: ` +
    Object.entries(timed).map(([what, ms]) => `${what} ${ms.toFixed(2)} ms`).join(', ') +
    ` (${((1e3 * timed.sample) / count).toFixed(2)} µs/sample, ${((1e3 * timed.gaps) / (n - 1)).toFixed(1)} µs/segment for gaps)`);
}
console.error(`whole-path series (median):\n${series.join('\n')}`);

console.log(
  JSON.stringify({
    wasm_spline_6key_200: wasm6,
    wasm_spline_20key_2000: wasm20,
    threejs_catmullrom_eye_poi_6key_200: three6,
    wasm_gapfix_fig4: gapfix,
    ...results,
  }),
);
