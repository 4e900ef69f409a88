import { describe, it, expect } from 'vitest';
import { DEFAULT_FOV, DEFAULT_SETTINGS, DOCUMENT_FORMAT, DOCUMENT_VERSION, LIMITS, migrations, parseDocument } from './document';
import { asJson, testDocument, testKey, versionOneDocument } from './testing';

const handKey = (x: number) => ({ eye: [x, 1, 5], poi: [0, 0, 0] });

describe('migration table', () => {
  it('has a step from every older version to the current one', () => {
    expect(Object.keys(migrations)).toEqual(['0', '1', '2']);
  });

  it('does not report migratedFrom for a current document', () => {
    const result = parseDocument(asJson(testDocument()));
    expect(result.ok && 'migratedFrom' in result).toBe(false);
  });
});

describe('version 0: hand-written files', () => {
  it('reads a bare array of keyframes and fills every default', () => {
    const result = parseDocument([handKey(0), handKey(1)]);
    expect(result).toEqual({
      ok: true,
      migratedFrom: 0,
      document: {
        format: DOCUMENT_FORMAT,
        version: DOCUMENT_VERSION,
        scene: { kind: 'none' },
        settings: DEFAULT_SETTINGS,
        keyframes: [
          { id: 'k1', time: 0, poi: [0, 0, 0], eyeOffset: [0, 1, 5], up: [0, 1, 0], fov: DEFAULT_FOV, origin: 'user' },
          { id: 'k2', time: 2, poi: [0, 0, 0], eyeOffset: [1, 1, 5], up: [0, 1, 0], fov: DEFAULT_FOV, origin: 'user' },
        ],
      },
    });
  });

  it('reads { keyframes } with partial settings, keeps given fields and skips ids in use', () => {
    const result = parseDocument({
      settings: { fps: 60 },
      scene: { kind: 'sample', id: 'solar' },
      keyframes: [{ ...handKey(0), time: 1, fov: 30 }, { ...handKey(1), id: 'k1', time: 4 }, { ...handKey(2), time: 3 }],
    });
    expect(result.ok).toBe(true);
    if (!result.ok) return;
    expect(result.migratedFrom).toBe(0);
    expect(result.document.settings).toEqual({ ...DEFAULT_SETTINGS, fps: 60 });
    expect(result.document.settings.timing).toEqual({ mode: 'keyframes' });
    expect(result.document.scene).toEqual({ kind: 'sample', id: 'solar' });
    expect(result.document.keyframes.map((k) => [k.id, k.time, k.fov])).toEqual([
      ['k2', 1, 30],
      ['k3', 3, DEFAULT_FOV],
      ['k1', 4, DEFAULT_FOV],
    ]);
  });

  it('reads an empty list as an empty document', () => {
    expect(parseDocument([])).toMatchObject({ ok: true, migratedFrom: 0, document: { keyframes: [] } });
  });

  it('still validates after filling defaults, with paths into the input', () => {
    const result = parseDocument({ keyframes: [handKey(0), { eye: [0, 0, 0], poi: [0, 0, 0] }] });
    expect(result).toEqual({ ok: false, issues: [{ path: 'keyframes[1].eyeOffset', message: expect.stringContaining('eye is at the point of interest') }] });
  });

  it('does not invent times for a partly timed list', () => {
    const result = parseDocument([{ ...handKey(0), time: 0 }, handKey(1)]);
    expect(result.ok || result.issues.map((i) => i.path)).toEqual(['keyframes[1].time']);
  });

  it('rejects garbage inside a version-0 file without throwing', () => {
    const result = parseDocument({ keyframes: 'none', settings: 3 });
    expect(result.ok || result.issues.map((i) => i.path)).toEqual(['settings', 'keyframes']);
    expect(parseDocument([1, null]).ok || (parseDocument([1, null]) as { issues: { path: string }[] }).issues.map((i) => i.path))
      .toEqual(['keyframes[0]', 'keyframes[1]']);
  });
});

describe('version 1: absolute eyes', () => {
  const v1 = () =>
    asJson(versionOneDocument([
      { time: 0, eye: [0, 1, 5], poi: [0, 0, 0] },
      { time: 2, eye: [1.2000000000014, 0.5, 0], poi: [1.2, 0.5, 0], fov: 40, origin: 'inserted' },
    ]));

  it('turns each eye into eyeOffset = eye − poi, exactly, and drops eye', () => {
    const result = parseDocument(v1());
    expect(result.ok && result.migratedFrom).toBe(1);
    if (!result.ok) return;
    expect(result.document.version).toBe(DOCUMENT_VERSION);
    expect(result.document.keyframes.map((k) => k.eyeOffset)).toEqual([[0, 1, 5], [1.2000000000014 - 1.2, 0, 0]]);
    expect(result.document.keyframes.every((k) => !('eye' in k))).toBe(true);
    expect(result.document.keyframes[1]!.origin).toBe('inserted');
  });

  it('reports an invalid version-1 eye or POI under its own path', () => {
    const badEye = v1();
    badEye.keyframes[0].eye[1] = 'up';
    expect(parseDocument(badEye)).toEqual({ ok: false, issues: [{ path: 'keyframes[0].eye[1]', message: expect.stringContaining('finite number') }] });
    const badPoi = v1();
    badPoi.keyframes[1].poi = [1, 2];
    expect(parseDocument(badPoi)).toEqual({ ok: false, issues: [{ path: 'keyframes[1].poi', message: expect.stringContaining('3 numbers') }] });
  });

  it('reports an eye at the POI as a zero offset', () => {
    const same = v1();
    same.keyframes[0].eye = [0, 0, 0];
    expect(parseDocument(same)).toEqual({ ok: false, issues: [{ path: 'keyframes[0].eyeOffset', message: expect.stringContaining('eye is at the point of interest') }] });
  });
});

describe('version 2: one global ease', () => {
  /** A version-2 document as the version-2 editor saved it, keyframes out of time order. */
  const v2 = (timing?: unknown) => {
    const doc = asJson(testDocument([testKey('k1', 0), testKey('k2', 2), testKey('k3', 5)]));
    doc.version = 2;
    doc.keyframes = [doc.keyframes[1], doc.keyframes[2], doc.keyframes[0]];
    if (timing === undefined) delete doc.settings.timing;
    else doc.settings.timing = timing;
    return doc;
  };

  it('turns "in-out" into the first keyframe\'s ease out and the last one\'s ease in, and drops ease', () => {
    const result = parseDocument(v2({ mode: 'constant-speed', ease: 'in-out' }));
    expect(result.ok && result.migratedFrom).toBe(2);
    if (!result.ok) return;
    expect(result.document.version).toBe(DOCUMENT_VERSION);
    expect(result.document.settings.timing).toEqual({ mode: 'constant-speed' });
    expect(result.document.keyframes.map((k) => [k.id, k.easeIn, k.easeOut, k.hold])).toEqual([
      ['k1', undefined, 1, undefined],
      ['k2', undefined, undefined, undefined],
      ['k3', 1, undefined, undefined],
    ]);
  });

  it('adds nothing for "none" or without timing', () => {
    for (const timing of [{ mode: 'keyframes', ease: 'none' }, undefined]) {
      const result = parseDocument(v2(timing));
      expect(result.ok && result.document.settings.timing).toEqual({ mode: 'keyframes' });
      expect(result.ok && result.document.keyframes.every((k) => k.easeIn === undefined && k.easeOut === undefined)).toBe(true);
    }
  });

  it('reports an unknown ease under its version-2 path, and a version-3 document with one', () => {
    expect(parseDocument(v2({ mode: 'keyframes', ease: 'bounce' }))).toEqual({
      ok: false,
      issues: [{ path: 'settings.timing.ease', message: expect.stringContaining('"none" or "in-out"; got the text "bounce"') }],
    });
    const v3 = asJson(testDocument());
    v3.settings.timing = { mode: 'keyframes', ease: 'in-out' };
    expect(parseDocument(v3)).toMatchObject({ ok: false, issues: [{ path: 'settings.timing.ease' }] });
  });

  it('a version-3 document with holds and eases reads back as it was written; zeros are left out', () => {
    const doc = asJson(testDocument([testKey('k1', 0, { hold: 1.5, easeOut: 0.25 }), testKey('k2', 2, { hold: 0, easeIn: 0 }), testKey('k3', 5, { easeIn: 1 })]));
    doc.settings.timing = { mode: 'keyframes', maxSpeed: 0.75 };
    const result = parseDocument(doc);
    expect(result.ok && result.document.keyframes.map((k) => [k.hold, k.easeIn, k.easeOut])).toEqual([[1.5, undefined, 0.25], [undefined, undefined, undefined], [undefined, 1, undefined]]);
    expect(result.ok && 'hold' in result.document.keyframes[1]!).toBe(false);
    expect(result.ok && result.document.settings.timing).toEqual({ mode: 'keyframes', maxSpeed: 0.75 });
  });

  it('refuses holds, eases and limits out of range, naming the field', () => {
    const doc = asJson(testDocument([testKey('k1', 0, { hold: -1 }), testKey('k2', 2, { easeIn: 1.5 }), testKey('k3', 5, { easeOut: 'strong' as never })]));
    doc.settings.timing = { mode: 'keyframes', maxSpeed: 0 };
    const result = parseDocument(doc);
    expect(result.ok || result.issues.map((i) => i.path)).toEqual(['settings.timing.maxSpeed', 'keyframes[0].hold', 'keyframes[1].easeIn', 'keyframes[2].easeOut']);
  });
});

describe('bounded work before migration', () => {
  it('refuses a list of too many keyframes without migrating (or even reading) one', () => {
    const keys = new Proxy(new Array(LIMITS.maxKeyframes + 1), {
      get(target, p, receiver) {
        if (typeof p === 'string' && /^\d+$/.test(p)) throw new Error('a keyframe was read');
        return Reflect.get(target, p, receiver);
      },
    });
    expect(parseDocument(keys)).toEqual({ ok: false, issues: [{ path: 'keyframes', message: `Has ${LIMITS.maxKeyframes + 1} keyframes; at most ${LIMITS.maxKeyframes} are allowed.` }] });
    expect(parseDocument({ keyframes: keys })).toMatchObject({ ok: false, issues: [{ path: 'keyframes' }] });
  });
});
