import { describe, expect, it } from 'vitest';
import { eyeOf, keyframeFromView, viewOf, withEye, withPoi } from './keyframeCamera';
import { parseDocument } from './document';
import { asJson, testDocument, testKey } from './testing';

describe('keyframe cameras: POI plus eye offset', () => {
  it('reads the eye as poi + eyeOffset and converts to and from a look-at view', () => {
    const k = testKey('k1', 0, { poi: [1, 2, 3], eyeOffset: [0.5, -1, 4] });
    expect(eyeOf(k)).toEqual([1.5, 1, 7]);
    expect(viewOf(k)).toEqual({ eye: [1.5, 1, 7], poi: [1, 2, 3], up: [0, 1, 0], fov: 50 });
    expect(keyframeFromView(viewOf(k))).toEqual({ poi: [1, 2, 3], eyeOffset: [0.5, -1, 4], up: [0, 1, 0], fov: 50 });
  });

  it('moves the eye by changing only the offset', () => {
    const k = testKey('k1', 0, { poi: [1, 0, 0], eyeOffset: [0, 0, 5] });
    expect(withEye(k, [3, 0, 1])).toEqual({ eyeOffset: [2, 0, 1] });
  });

  it('moves the POI and keeps the eye exactly where it was, even 1e-12 from a POI at 1.2', () => {
    const k = testKey('k1', 0, { poi: [1.2, 0.3, -0.7], eyeOffset: [1.4e-12, -3e-13, 2e-14] });
    const moved = withPoi(k, [1.2 + 1e-13, 0.3, -0.7 - 2e-13]);
    expect(eyeOf({ ...k, ...moved })).toEqual(eyeOf(k));
    // The offset keeps its relative precision: the step is exact, never rounded at the POI's magnitude.
    expect(moved.eyeOffset[1]).toBe(-3e-13);
    expect(Math.abs(moved.eyeOffset[0] - (1.4e-12 - 1e-13)) / 1.3e-12).toBeLessThan(1e-15 / 1.3e-12 + 1e-3);
  });

  it('keeps every digit of a tiny offset through a JSON round trip (an absolute eye keeps about four)', () => {
    const offset: [number, number, number] = [1.2345678901234567e-12, -9.876543210987654e-13, 4.4e-15];
    const doc = testDocument([testKey('a', 0, { poi: [1.2, 0.3, -0.7], eyeOffset: offset }), testKey('b', 1)]);
    const read = parseDocument(asJson(doc));
    expect(read.ok && read.document.keyframes[0]!.eyeOffset).toEqual(offset);
    // What version 1 stored: the absolute eye. Its difference to the POI has lost digits
    // (up to 2⁻⁵³·|poi| absolute): for the 4.4e-15 component, about 1 % of it.
    const eye = eyeOf(doc.keyframes[0]!);
    const recovered = eye[2] - -0.7;
    expect(Math.abs(recovered - offset[2]) / Math.abs(offset[2])).toBeGreaterThan(1e-3);
  });
});
