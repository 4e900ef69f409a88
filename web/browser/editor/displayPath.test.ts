/**
 * The editor's path object: a one-keyframe change edits the CorePath in place
 * and re-samples only the changed range, with the same samples as building
 * everything anew; timing changes and a constant-speed drag's commit measure
 * the path again.
 */
import { describe, expect, it } from 'vitest';
import { SAMPLE_STRIDE } from '../../headless/core/layout';
import type { CameraDocument, Keyframe, Timing } from '../../headless/model/document';
import { looking, testDocument, testKey } from '../../headless/model/testing';
import { loadTestCore } from '../../headless/analysis/testing';
import { DisplayPath } from './displayPath';

const core = loadTestCore();
const COUNT = 1200;

function tourDoc(n: number, timing: Timing = { mode: 'keyframes' }): CameraDocument {
  const keys = Array.from({ length: n }, (_, i) =>
    testKey(`k${i}`, 1.5 * i, looking([4 * Math.cos(i), 1 + 0.2 * i, 4 * Math.sin(i)], [Math.cos(0.7 * i), 0, Math.sin(0.4 * i)])),
  );
  const doc = testDocument(keys);
  return { ...doc, settings: { ...doc.settings, timing } };
}

function moved(doc: CameraDocument, i: number, dx: number): CameraDocument {
  const k = doc.keyframes[i]!;
  const changed: Keyframe = { ...k, eyeOffset: [k.eyeOffset[0] + dx, k.eyeOffset[1], k.eyeOffset[2] - dx] };
  return { ...doc, keyframes: doc.keyframes.map((other, j) => (j === i ? changed : other)) };
}

/** Samples of a fresh DisplayPath for `doc`. */
function fresh(doc: CameraDocument): Float64Array {
  const d = new DisplayPath(core);
  d.update(doc, 'replace', COUNT);
  const samples = d.samples!.slice();
  d.clear();
  return samples;
}

function expectClose(a: Float64Array, b: Float64Array): void {
  expect(a.length).toBe(b.length);
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i]! - b[i]!) / Math.max(1, Math.abs(b[i]!)));
  expect(worst).toBeLessThan(1e-11);
}

describe('DisplayPath', () => {
  it('a drag move edits the path in place and re-samples only around the moved keyframe', () => {
    const doc = tourDoc(40);
    const d = new DisplayPath(core);
    d.update(doc, 'replace', COUNT);
    const path = d.corePath;
    const array = d.samples!;
    const before = array.slice();
    const next = moved(doc, 20, 0.3);
    d.update(next, 'update', COUNT);
    expect(d.corePath).toBe(path); // the same path in the core
    expect(d.samples).toBe(array); // the same array, rewritten in part
    const { first, last } = d.changed!;
    expect(first).toBeGreaterThan(0);
    expect(last).toBeLessThan(COUNT - 1);
    // Exactly the samples between keyframes 18 and 22 (path times 27 s … 33 s of 58.5 s).
    const t = (i: number) => array[i * SAMPLE_STRIDE]!;
    expect(t(first)).toBeGreaterThanOrEqual(27);
    expect(t(first - 1)).toBeLessThan(27);
    expect(t(last)).toBeLessThanOrEqual(33);
    expect(t(last + 1)).toBeGreaterThan(33);
    expect(array.subarray(0, first * SAMPLE_STRIDE)).toEqual(before.subarray(0, first * SAMPLE_STRIDE));
    expect(array.subarray((last + 1) * SAMPLE_STRIDE)).toEqual(before.subarray((last + 1) * SAMPLE_STRIDE));
    expectClose(array, fresh(next));
    // The commit changes nothing more; its gaps are those of the new path.
    d.update(next, 'commit', COUNT);
    expect(d.changed).toEqual({ first: 0, last: -1 });
    expect(d.gaps).toEqual(core.findGaps(next.keyframes, next.settings));
    d.clear();
  });

  it('measures again when the timing changes, and when a constant-speed drag commits', () => {
    const doc = tourDoc(12);
    const d = new DisplayPath(core);
    d.update(doc, 'replace', COUNT);
    expect(d.warp!.identity).toBe(true);
    const constant: CameraDocument = { ...doc, settings: { ...doc.settings, timing: { mode: 'constant-speed' } } };
    d.update(constant, 'apply', COUNT);
    expect(d.warp!.timing.mode).toBe('constant-speed');
    expect(d.changed).toBeNull();
    expectClose(d.samples!, fresh(constant));
    const warp = d.warp;
    // Live moves keep the warp (only the moved range is sampled again) …
    const dragged = moved(constant, 6, 0.5);
    d.update(dragged, 'update', COUNT);
    expect(d.warp).toBe(warp);
    expect(d.changed).not.toBeNull();
    // … the commit measures the moved path.
    d.update(dragged, 'commit', COUNT);
    expect(d.warp).not.toBe(warp);
    expectClose(d.samples!, fresh(dragged));
    // A cancelled drag is back on the warp measured for the path it returns to.
    const measured = d.warp;
    d.update(moved(dragged, 3, 0.4), 'update', COUNT);
    d.update(dragged, 'cancel', COUNT);
    expect(d.warp).toBe(measured);
    expectClose(d.samples!, fresh(dragged));
    d.clear();
  });

  it('an added or deleted keyframe edits the path in place; other changes build it anew', () => {
    const doc = tourDoc(10);
    const d = new DisplayPath(core);
    d.update(doc, 'replace', COUNT);
    const path = d.corePath;
    const added = { ...doc, keyframes: [...doc.keyframes.slice(0, 4), testKey('new', 5, looking([2, 2, 2], [0, 0, 0])), ...doc.keyframes.slice(4)] };
    d.update(added, 'apply', COUNT);
    expect(d.corePath).toBe(path);
    expectClose(d.samples!, fresh(added));
    d.update(doc, 'undo', COUNT);
    expect(d.corePath).toBe(path);
    expectClose(d.samples!, fresh(doc));
    const other = { ...doc, settings: { ...doc.settings, method: 'linear' as const } };
    d.update(other, 'apply', COUNT);
    expect(path!.freed).toBe(true);
    expectClose(d.samples!, fresh(other));
    d.clear();
    expect(d.corePath).toBeNull();
  });

  it('a path the core refuses clears everything and says why', () => {
    const doc = tourDoc(3);
    const uneven = { ...doc, keyframes: doc.keyframes.map((k, i) => ({ ...k, time: [0, 1e-5, 1][i]! })) };
    const d = new DisplayPath(core);
    expect(() => d.update(uneven, 'replace', COUNT)).toThrow(/keyframes 1 and 2 are 1e-5 s apart/);
    expect(d.samples).toBeNull();
    expect(d.corePath).toBeNull();
    d.update(doc, 'replace', COUNT);
    expect(d.samples!.length).toBe(COUNT * SAMPLE_STRIDE);
    d.clear();
  });
});
