import { describe, expect, it } from 'vitest';
import { pathCentre, rotationMatrix, transformPath } from './transformPath';
import { testDocument } from './testing';
import { eyeOf } from './keyframeCamera';
import { setLoop } from './loop';
import type { Vec3 } from './schema';

const close = (a: Vec3, b: Vec3) => a.forEach((x, i) => expect(x).toBeCloseTo(b[i]!, 12));

describe('move / rotate / scale the whole path', () => {
  it('moves POI and eye together, keeps FOV, times and settings', () => {
    const doc = setLoop(testDocument(), 1);
    const next = transformPath(doc, { translate: [1, 2, 3], rotateDeg: [0, 0, 0], scale: 1, pivot: [0, 0, 0] });
    next.keyframes.forEach((k, i) => {
      const old = doc.keyframes[i]!;
      close(k.poi, [old.poi[0] + 1, old.poi[1] + 2, old.poi[2] + 3]);
      close(k.eyeOffset, old.eyeOffset);
      expect([k.time, k.fov, k.id]).toEqual([old.time, old.fov, old.id]);
    });
    expect(next.settings).toEqual(doc.settings);
  });

  it('rotates about Y and scales about the pivot: eyes follow the same map', () => {
    const doc = testDocument();
    const pivot = pathCentre(doc.keyframes);
    const next = transformPath(doc, { translate: [0, 0, 0], rotateDeg: [0, 90, 0], scale: 2, pivot });
    const m = rotationMatrix([0, 90, 0]);
    next.keyframes.forEach((k, i) => {
      const e = eyeOf(doc.keyframes[i]!);
      const rel = [e[0] - pivot[0], e[1] - pivot[1], e[2] - pivot[2]];
      const want = [0, 1, 2].map((r) => pivot[r]! + 2 * (m[r]![0] * rel[0]! + m[r]![1] * rel[1]! + m[r]![2] * rel[2]!)) as Vec3;
      close(eyeOf(k), want);
      close(k.up, [0, 1, 0]);
    });
    // 90° about Y takes +Z to +X.
    close([m[0]![2], m[1]![2], m[2]![2]], [1, 0, 0]);
  });

  it('returns the document itself for an identity or a bad scale', () => {
    const doc = testDocument();
    expect(transformPath(doc, { translate: [0, 0, 0], rotateDeg: [0, 0, 0], scale: 1, pivot: [0, 0, 0] })).toBe(doc);
    expect(transformPath(doc, { translate: [0, 0, 0], rotateDeg: [0, 0, 0], scale: 0, pivot: [0, 0, 0] })).toBe(doc);
    expect(transformPath(doc, { translate: [1e31, 0, 0], rotateDeg: [0, 0, 0], scale: 1, pivot: [0, 0, 0] })).toBe(doc);
  });
});
