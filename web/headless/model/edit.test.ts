import { describe, it, expect } from 'vitest';
import { createDocument, LIMITS, parseDocument, type CameraDocument } from './document';
import {
  addKeyframe,
  deleteKeyframe,
  duplicateKeyframe,
  insertionTime,
  retimeKeyframe,
  scaleDuration,
  setKeyframeTimes,
  updateKeyframe,
  updateSettings,
} from './edit';
import { asJson, testDocument, testKey } from './testing';

const ids = (doc: CameraDocument) => doc.keyframes.map((k) => k.id);
const times = (doc: CameraDocument) => doc.keyframes.map((k) => k.time);
/** Deep-frozen so any mutation by an edit throws. */
function frozen(doc: CameraDocument): CameraDocument {
  const freeze = (v: unknown): void => {
    if (typeof v === 'object' && v !== null) {
      Object.values(v).forEach(freeze);
      Object.freeze(v);
    }
  };
  freeze(doc);
  return doc;
}

describe('addKeyframe', () => {
  it('inserts in time order with a fresh id, without mutating', () => {
    const doc = frozen(testDocument());
    const { id: _drop, ...fields } = testKey('x', 3);
    const result = addKeyframe(doc, fields);
    expect(result.id).toBe('k4');
    expect(result.issues).toEqual([]);
    expect(ids(result.document)).toEqual(['k1', 'k2', 'k4', 'k3']);
    expect(parseDocument(asJson(result.document)).ok).toBe(true);
    expect(result.document.keyframes[0]).toBe(doc.keyframes[0]);
  });
  it('uses a given id when it is free and valid, else a fresh one', () => {
    const doc = testDocument();
    expect(addKeyframe(doc, testKey('mine', 1)).id).toBe('mine');
    expect(addKeyframe(doc, testKey('k1', 1)).id).toBe('k4');
    expect(addKeyframe(doc, testKey('not valid!', 1)).id).toBe('k4');
  });
  it('refuses a taken time or bad values, returning the same document and the issues', () => {
    const doc = testDocument();
    const clash = addKeyframe(doc, testKey('n', 2));
    expect(clash.document).toBe(doc);
    expect(clash.id).toBe('');
    expect(clash.issues.map((i) => i.path)).toEqual(['keyframes[1].time', 'keyframes[2].time']);
    expect(addKeyframe(doc, testKey('n', 1, { fov: 500 })).issues.map((i) => i.path)).toEqual(['keyframes[1].fov']);
  });
  it('refuses more than the keyframe limit', () => {
    const full = testDocument(Array.from({ length: LIMITS.maxKeyframes }, (_, i) => testKey(`k${i}`, i)));
    expect(addKeyframe(full, testKey('one', 5000)).issues[0]!.path).toBe('keyframes');
  });
  it('adds the first keyframe to an empty document', () => {
    const result = addKeyframe(createDocument(), testKey('a', 0));
    expect(ids(result.document)).toEqual(['a']);
  });
});

describe('updateKeyframe / retimeKeyframe / deleteKeyframe', () => {
  it('patches fields and keeps the id', () => {
    const doc = frozen(testDocument());
    const next = updateKeyframe(doc, 'k2', { fov: 20, id: 'evil' } as never);
    expect(next.keyframes[1]).toEqual({ ...doc.keyframes[1], fov: 20 });
  });
  it('re-sorts when the time changes', () => {
    const doc = frozen(testDocument());
    expect(ids(retimeKeyframe(doc, 'k1', 9))).toEqual(['k2', 'k3', 'k1']);
    expect(times(retimeKeyframe(doc, 'k3', 1))).toEqual([0, 1, 2]);
  });
  it('returns the same document for an unknown id, a taken time or an invalid value', () => {
    const doc = testDocument();
    expect(updateKeyframe(doc, 'nope', { fov: 20 })).toBe(doc);
    expect(retimeKeyframe(doc, 'k1', 5)).toBe(doc);
    expect(retimeKeyframe(doc, 'k1', NaN)).toBe(doc);
    expect(updateKeyframe(doc, 'k1', { eyeOffset: [0, 0, 0] })).toBe(doc);
    expect(deleteKeyframe(doc, 'nope')).toBe(doc);
  });
  it('deletes by id', () => {
    expect(ids(deleteKeyframe(frozen(testDocument()), 'k2'))).toEqual(['k1', 'k3']);
  });
});

describe('duplicateKeyframe', () => {
  it('puts the copy at the given time with a new id', () => {
    const doc = frozen(testDocument([testKey('a', 0, { origin: 'inserted', fov: 33 }), testKey('b', 4)]));
    const result = duplicateKeyframe(doc, 'a', 2);
    expect(result.document.keyframes[1]).toEqual({ ...doc.keyframes[0], id: 'k1', time: 2, origin: 'user' });
  });
  it('goes after the last keyframe when the time is taken (within half a frame)', () => {
    const doc = testDocument();
    expect(duplicateKeyframe(doc, 'k1', 2 + 0.4 / 30).document.keyframes.at(-1)!.time).toBe(7);
  });
  it('reports an unknown id', () => {
    const doc = testDocument();
    expect(duplicateKeyframe(doc, 'gone', 1)).toMatchObject({ document: doc, id: '', issues: [{ path: 'keyframes' }] });
  });
});

describe('setKeyframeTimes / scaleDuration', () => {
  it('sets times in the current order', () => {
    expect(times(setKeyframeTimes(frozen(testDocument()), [1, 3, 4]))).toEqual([1, 3, 4]);
  });
  it('refuses a wrong count or non-increasing times', () => {
    const doc = testDocument();
    expect(setKeyframeTimes(doc, [1, 2])).toBe(doc);
    expect(setKeyframeTimes(doc, [1, 1, 4])).toBe(doc);
    expect(setKeyframeTimes(doc, [1, NaN, 4])).toBe(doc);
  });
  it('scales about the first keyframe, hitting the new end exactly', () => {
    const doc = frozen(testDocument([testKey('a', 1), testKey('b', 2), testKey('c', 4)]));
    expect(times(scaleDuration(doc, 6))).toEqual([1, 3, 7]);
    expect(times(scaleDuration(doc, 0.3))).toEqual([1, 1.1, 1.3]);
  });
  it('leaves documents with fewer than 2 keys or a bad duration unchanged', () => {
    const one = testDocument([testKey('a', 1)]);
    expect(scaleDuration(one, 5)).toBe(one);
    const doc = testDocument();
    expect(scaleDuration(doc, 0)).toBe(doc);
    expect(scaleDuration(doc, -1)).toBe(doc);
    expect(scaleDuration(doc, Infinity)).toBe(doc);
  });
});

describe('updateSettings', () => {
  it('patches settings', () => {
    expect(updateSettings(frozen(testDocument()), { fps: 60, method: 'linear' }).settings).toMatchObject({ fps: 60, method: 'linear' });
  });
  it('refuses out-of-range values', () => {
    const doc = testDocument();
    expect(updateSettings(doc, { rho: 0 })).toBe(doc);
    expect(updateSettings(doc, { method: 'spline' as never })).toBe(doc);
  });
  it('merges a partial timing and keeps the other timing field', () => {
    const doc = frozen(testDocument());
    const constant = updateSettings(doc, { timing: { mode: 'constant-speed' } });
    expect(constant.settings.timing).toEqual({ mode: 'constant-speed' });
    const limited = updateSettings(constant, { timing: { maxSpeed: 0.5 } });
    expect(limited.settings.timing).toEqual({ mode: 'constant-speed', maxSpeed: 0.5 });
    expect(updateSettings(limited, { timing: { mode: 'keyframes' } }).settings.timing).toEqual({ mode: 'keyframes', maxSpeed: 0.5 });
    expect(updateSettings(limited, { timing: { maxSpeed: null } }).settings.timing).toEqual({ mode: 'constant-speed' });
    expect(updateSettings(constant, { fps: 24 }).settings.timing).toBe(constant.settings.timing);
  });
  it('refuses an unknown timing value', () => {
    const doc = testDocument();
    expect(updateSettings(doc, { timing: { mode: 'fast' as never } })).toBe(doc);
    expect(updateSettings(doc, { timing: { maxSpeed: 0 } })).toBe(doc);
    expect(updateSettings(doc, { timing: { maxSpeed: Number.NaN } })).toBe(doc);
  });
});

describe('insertionTime', () => {
  const doc = testDocument(); // keys at 0, 2, 5; 30 fps
  it('is the playhead when no keyframe is within half a frame', () => {
    expect(insertionTime(doc, 3.3)).toBe(3.3);
    expect(insertionTime(doc, 2 + 0.6 / 30)).toBeCloseTo(2.02, 12);
    expect(insertionTime(createDocument(), 1.5)).toBe(1.5);
  });
  it('is the last time + spacing when the playhead is on a keyframe', () => {
    expect(insertionTime(doc, 2)).toBe(7);
    expect(insertionTime(doc, 2 - 0.4 / 30, 0.5)).toBe(5.5);
  });
  it('never returns a negative or non-finite time', () => {
    expect(insertionTime(createDocument(), -3)).toBe(0);
    expect(insertionTime(createDocument(), NaN)).toBe(0);
  });
});
