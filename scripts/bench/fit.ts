/**
 * Keyframe fitting through the wasm core, as "Import camera path…" and `npm run import` run
 * it (web/headless/import → Core.fitKeyframes), on 1500-frame recordings:
 * - import_fit_1500: a hand-held-like orbit (zoom, roll, FOV breathing; no spline behind
 *   it, so greedy insertion and removal do the work), POIs where the view rays converge;
 * - import_fit_1500_spline: the tabletop sample path (15 s) exported at 100 fps as glTF by
 *   our exporter and read back (float32), POIs where the view rays converge.
 * Bundled and run by scripts/bench.mjs; prints one JSON object (milliseconds) and, on
 * stderr, the keyframe counts.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { DEFAULT_FIT_TOLERANCE } from '../../web/headless/core/index';
import { loadNodeCore } from '../../cli/checkout';
import { exportBytes, exportDocument } from '../../web/headless/export/exportDocument';
import { parseDocument } from '../../web/headless/model/document';
import { packRecording } from '../../web/headless/import/fitRecording';
import { openRecording } from '../../web/headless/import/openRecording';
import { choosePoi } from '../../web/headless/import/poi';
import type { Recording } from '../../web/headless/import/recording';
import { orthonormalView } from '../../web/headless/import/vec';
// @ts-expect-error -- plain ESM helpers
import { medianMs } from './timing.mjs';

// The checkout whose core is measured (scripts/bench.mjs sets it; an A/B run points it at another build).
const root = process.env.OPTFLOWCAM_ROOT ?? process.cwd();
const core = loadNodeCore(root);
const FRAMES = 1500;
const settings = { rho: Math.SQRT2, aspect: 16 / 9 };
const options = { tolerance: DEFAULT_FIT_TOLERANCE, maxKeys: 1000 };

function handheldOrbit(): Recording {
  const frames = Array.from({ length: FRAMES }, (_, i) => {
    const t = i / 30;
    const a = 0.12 * t;
    const r = 6 * (1 + 0.35 * Math.cos(0.21 * t));
    const eye: [number, number, number] = [r * Math.cos(a), 1.5 + 0.8 * Math.sin(0.33 * t), r * Math.sin(a)];
    const target: [number, number, number] = [0.4 * Math.sin(0.17 * t), 0.5, 0.3 * Math.cos(0.13 * t)];
    const forward: [number, number, number] = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
    const view = orthonormalView(forward, [0.08 * Math.sin(0.5 * t), 1, 0])!;
    return { time: t, eye, ...view, vfov: ((45 + 8 * Math.sin(0.27 * t)) * Math.PI) / 180 };
  });
  return { format: 'csv', name: 'hand-held orbit', frames, fps: 30, fovFromFile: true, notes: [] };
}

function tabletopAsGltf(): Recording {
  const parsed = parseDocument(JSON.parse(readFileSync(join(root, 'public/scenes/tabletop.json'), 'utf8')).document);
  if (!parsed.ok) throw new Error('the tabletop manifest is not a valid document');
  const doc = parsed.document;
  const fps = (FRAMES - 1) / doc.keyframes[doc.keyframes.length - 1]!.time;
  return openRecording('tabletop.glb', exportBytes(exportDocument(doc, core, 'glb', { fps }))).record(0);
}

const results: Record<string, number> = {};
for (const [key, rec] of [['import_fit_1500', handheldOrbit()], ['import_fit_1500_spline', tabletopAsGltf()]] as const) {
  const packed = packRecording(rec, choosePoi(rec));
  const fit = core.fitKeyframes(packed, settings, options);
  console.error(`bench: ${key}: ${rec.frames.length} frames → ${fit.keys.length} keyframes, worst deviation ${fit.worst.toExponential(2)}`);
  results[key] = medianMs(() => core.fitKeyframes(packed, settings, options), { reps: 21, minRepMs: 0, warmupMs: 0 });
}
console.log(JSON.stringify(results));
