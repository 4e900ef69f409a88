/**
 * The public spline vectors through the *document* path the editor uses, at the strict
 * tier: each vector camera becomes a keyframe as the editor stores it (POI = m, eyeOffset
 * = −f·s·a, up = u, vertical FOV from f at aspect 1), the document is written as JSON and
 * read back through parseDocument, and the facade samples it at the vectors' times. The
 * samples' (m, s, R) and eye are compared with the expected cameras.

 */
import { describe, expect, it } from 'vitest';
import { loadTestCore } from '../analysis/testing';
import { createDocument, parseDocument, type CameraDocument, type Settings } from '../model/document';
import { cameraForward, cameraUp, rotate, type Quat } from '../export/pose';
import { SAMPLE, SAMPLE_STRIDE } from './layout';
import { keyframesFromVectors } from './vectorKeys';
import { loadCases, strictMisses, type VCase } from './testing';

const core = loadTestCore();
const settings: Settings = { method: 'optflowcam', parametrization: 'centripetal', rho: Math.SQRT2, fps: 30, aspect: 1 };

/** The document the editor would hold for case `c`: keyframe times are the knots (seconds). */
function documentOf(c: VCase): CameraDocument {
  const keyframes = keyframesFromVectors(c.keys!, c.knots!, 1, c.f ?? 1);
  return { ...createDocument({ kind: 'none' }), settings: { ...createDocument().settings, ...settings }, keyframes };
}

/** Through JSON and parseDocument, as an export → import, a share link or an autosave would. */
function throughDocument(doc: CameraDocument): CameraDocument {
  const read = parseDocument(JSON.parse(JSON.stringify(doc)));
  if (!read.ok) throw new Error(read.issues.map((i) => `${i.path}: ${i.message}`).join('; '));
  return read.document;
}

/** R (row-major, columns r, u, a) of a three.js camera quaternion: its world rotation is (−r, u, −a). */
function rotationOf(q: Quat): number[] {
  const r = rotate(q, [-1, 0, 0]);
  const u = cameraUp(q);
  const a = cameraForward(q);
  return [0, 1, 2].flatMap((i) => [r[i]!, u[i]!, a[i]!]);
}

function misses(c: VCase): string[] {
  const doc = throughDocument(documentOf(c));
  const expected = c.expected.samples ?? [];
  const out = core.samplePath(doc.keyframes, doc.settings, Float64Array.from(expected, (e) => e.t));
  return expected.flatMap((e, i) => {
    if (c.expected.sensitive_samples?.includes(i)) return [];
    const o = i * SAMPLE_STRIDE;
    const q = Array.from(out.subarray(o + SAMPLE.quaternion, o + SAMPLE.quaternion + 4)) as Quat;
    return strictMisses(c, e, {
      m: Array.from(out.subarray(o + SAMPLE.poi, o + SAMPLE.poi + 3)),
      s: out[o + SAMPLE.scale]!,
      R: rotationOf(q),
      eye: Array.from(out.subarray(o + SAMPLE.eye, o + SAMPLE.eye + 3)),
    });
  });
}

const splines = loadCases().filter((c) => c.kind === 'catmull_rom');

describe('spline vectors through the document path (keyframes as stored, JSON, facade; strict tier)', () => {
  it('finds the spline cases', () => expect(splines.length).toBeGreaterThan(0));
  it.each(splines.map((c) => [c.id, c] as const))('%s', (_id, c) => {
    expect(misses(c)).toEqual([]);
  });
});
