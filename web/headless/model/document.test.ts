import { describe, it, expect } from 'vitest';
import {
  DEFAULT_SETTINGS,
  DOCUMENT_FORMAT,
  DOCUMENT_VERSION,
  NEWEST_DOCUMENT_VERSION,
  LIMITS,
  alphabeticLabel,
  createDocument,
  keyframeLabels,
  newKeyframeId,
  parseDocument,
  sortedByTime,
  validateKeyframe,
  type Issue,
  type ParseResult,
} from './document';
import { asJson, testDocument, testKey } from './testing';

function issuesOf(result: ParseResult): Issue[] {
  if (result.ok) throw new Error(`expected the document to be refused, but it parsed: ${JSON.stringify(result.document)}`);
  return result.issues;
}

function pathsOf(input: unknown): string[] {
  return issuesOf(parseDocument(input)).map((i) => i.path);
}

/** A saved document with one field replaced (`mutate` edits the JSON copy). */
function withChange(mutate: (doc: Record<string, any>) => void): Record<string, any> {
  const doc = asJson(testDocument());
  mutate(doc);
  return doc;
}

describe('createDocument', () => {
  it('has defaults, no keyframes, and parses', () => {
    const doc = createDocument();
    expect(doc).toEqual({ format: DOCUMENT_FORMAT, version: DOCUMENT_VERSION, scene: { kind: 'none' }, settings: DEFAULT_SETTINGS, keyframes: [] });
    expect(DEFAULT_SETTINGS.rho).toBe(Math.SQRT2);
    expect(parseDocument(doc)).toEqual({ ok: true, document: doc });
  });
});

describe('parseDocument: valid input', () => {
  it('round-trips through JSON deep-equal', () => {
    const doc = testDocument();
    const result = parseDocument(JSON.parse(JSON.stringify(doc)));
    expect(result).toEqual({ ok: true, document: doc });
  });

  it('accepts 0 and 1 keyframes', () => {
    expect(parseDocument(asJson(testDocument([]))).ok).toBe(true);
    expect(parseDocument(asJson(testDocument([testKey('only', 3)]))).ok).toBe(true);
  });

  it('returns keyframes sorted by time and drops unknown fields', () => {
    const input = asJson(testDocument([testKey('late', 9), testKey('early', 1)]));
    input.extra = 'ignored';
    input.keyframes[0].note = 'ignored too';
    const result = parseDocument(input);
    expect(result.ok && result.document.keyframes.map((k) => k.id)).toEqual(['early', 'late']);
    expect(result.ok && 'extra' in result.document).toBe(false);
    expect(result.ok && 'note' in result.document.keyframes[1]!).toBe(false);
  });

  it('does not alias the input arrays', () => {
    const input = asJson(testDocument());
    const result = parseDocument(input);
    input.keyframes[0].eyeOffset[0] = 99;
    expect(result.ok && result.document.keyframes[0]!.eyeOffset[0]).toBe(0);
  });

  it('accepts file scenes and extreme but valid values', () => {
    const input = withChange((d) => {
      d.scene = { kind: 'file', name: 'solar system.glb', sha256: 'a'.repeat(64) };
      d.keyframes[0].poi = [1e30, -1e30, 0];
      d.keyframes[0].eyeOffset = [-2e30, 0, 1]; // offsets reach twice the coordinate limit (eye and POI at opposite limits)
      d.keyframes[0].up = [0, 1e-200, 0];
      d.keyframes[1].poi = [1.2, 0, 0];
      d.keyframes[1].eyeOffset = [1.4e-12, 1e-15, 0]; // 1.2e-12 of the POI's distance from the origin: just above the tolerance
      d.keyframes[2].fov = LIMITS.fovMax;
    });
    expect(parseDocument(input)).toMatchObject({ ok: true });
  });
});

describe('parseDocument: never throws and names the path', () => {
  const cases: [string, unknown, string][] = [
    ['a number', 42, ''],
    ['null', null, ''],
    ['a string', 'optflowcam-document', ''],
    ['an object without format, version or keyframes', { hello: 1 }, ''],
    ['wrong format', withChange((d) => (d.format = 'other')), 'format'],
    ['version as text', withChange((d) => (d.version = '1')), 'version'],
    ['negative version', withChange((d) => (d.version = -1)), 'version'],
    ['missing scene', withChange((d) => delete d.scene), 'scene'],
    ['unknown scene kind', withChange((d) => (d.scene = { kind: 'url' })), 'scene.kind'],
    ['sample scene id with spaces', withChange((d) => (d.scene = { kind: 'sample', id: 'a b' })), 'scene.id'],
    ['file scene with a bad hash', withChange((d) => (d.scene = { kind: 'file', name: 'x.glb', sha256: 'XYZ' })), 'scene.sha256'],
    ['file scene with an empty name', withChange((d) => (d.scene = { kind: 'file', name: '', sha256: 'f'.repeat(64) })), 'scene.name'],
    ['missing settings', withChange((d) => delete d.settings), 'settings'],
    ['unknown method', withChange((d) => (d.settings.method = 'bezier')), 'settings.method'],
    ['unknown parametrization', withChange((d) => (d.settings.parametrization = 'arc')), 'settings.parametrization'],
    ['rho too small', withChange((d) => (d.settings.rho = 0.05)), 'settings.rho'],
    ['rho too large', withChange((d) => (d.settings.rho = 11)), 'settings.rho'],
    ['fps zero', withChange((d) => (d.settings.fps = 0)), 'settings.fps'],
    ['fps too large', withChange((d) => (d.settings.fps = 241)), 'settings.fps'],
    ['aspect too small', withChange((d) => (d.settings.aspect = 0.01)), 'settings.aspect'],
    ['aspect as text', withChange((d) => (d.settings.aspect = '16/9')), 'settings.aspect'],
    ['timing as text', withChange((d) => (d.settings.timing = 'constant-speed')), 'settings.timing'],
    ['timing as null', withChange((d) => (d.settings.timing = null)), 'settings.timing'],
    ['unknown timing mode', withChange((d) => (d.settings.timing = { mode: 'arc-length' })), 'settings.timing.mode'],
    ['missing timing mode', withChange((d) => (d.settings.timing = { maxSpeed: 1 })), 'settings.timing.mode'],
    ['timing ease as a boolean (a version-2 field)', withChange((d) => (d.settings.timing = { mode: 'keyframes', ease: true })), 'settings.timing.ease'],
    ['max speed as text', withChange((d) => (d.settings.timing = { mode: 'keyframes', maxSpeed: 'fast' })), 'settings.timing.maxSpeed'],
    ['negative hold', withChange((d) => (d.keyframes[1].hold = -0.5)), 'keyframes[1].hold'],
    ['ease strength above 1', withChange((d) => (d.keyframes[0].easeOut = 2)), 'keyframes[0].easeOut'],
    ['keyframes not a list', withChange((d) => (d.keyframes = {})), 'keyframes'],
    ['a keyframe that is not an object', withChange((d) => (d.keyframes[1] = 7)), 'keyframes[1]'],
    ['NaN time', withChange((d) => (d.keyframes[1].time = NaN)), 'keyframes[1].time'],
    ['negative time', withChange((d) => (d.keyframes[1].time = -1)), 'keyframes[1].time'],
    ['Infinity coordinate', withChange((d) => (d.keyframes[2].eyeOffset[1] = Infinity)), 'keyframes[2].eyeOffset[1]'],
    ['string coordinate', withChange((d) => (d.keyframes[0].poi[2] = '0')), 'keyframes[0].poi[2]'],
    ['coordinate beyond the limit', withChange((d) => (d.keyframes[0].poi[0] = 2e30)), 'keyframes[0].poi[0]'],
    ['offset beyond the limit', withChange((d) => (d.keyframes[0].eyeOffset[0] = 3e30)), 'keyframes[0].eyeOffset[0]'],
    ['eye offset with two components', withChange((d) => (d.keyframes[0].eyeOffset = [1, 2])), 'keyframes[0].eyeOffset'],
    ['an absolute eye instead of the offset', withChange((d) => {
      d.keyframes[0].eye = d.keyframes[0].eyeOffset;
      delete d.keyframes[0].eyeOffset;
    }), 'keyframes[0].eye'],
    ['missing up', withChange((d) => delete d.keyframes[0].up), 'keyframes[0].up'],
    ['fov at 0', withChange((d) => (d.keyframes[2].fov = 0)), 'keyframes[2].fov'],
    ['fov below 0.01', withChange((d) => (d.keyframes[2].fov = 0.005)), 'keyframes[2].fov'],
    ['fov of 180', withChange((d) => (d.keyframes[2].fov = 180)), 'keyframes[2].fov'],
    ['eye at the poi (zero offset)', withChange((d) => (d.keyframes[1].eyeOffset = [0, 0, 0])), 'keyframes[1].eyeOffset'],
    ['zero offset at a huge scale', withChange((d) => {
      d.keyframes[1].poi = [1e25, 0, 0];
      d.keyframes[1].eyeOffset = [-0, 0, 0];
    }), 'keyframes[1].eyeOffset'],
    ['an offset too small to tell the eye from the POI', withChange((d) => {
      d.keyframes[1].poi = [1.2, 0, 0];
      d.keyframes[1].eyeOffset = [1e-12, 0, 0];
    }), 'keyframes[1].eyeOffset'],
    ['an eye beyond the coordinate limit', withChange((d) => {
      d.keyframes[1].poi = [1e30, 0, 0];
      d.keyframes[1].eyeOffset = [1e28, 0, 1];
    }), 'keyframes[1].eyeOffset'],
    ['up parallel to the view', withChange((d) => (d.keyframes[0].up = [0, -2, -10])), 'keyframes[0].up'],
    ['up nearly parallel to the view', withChange((d) => (d.keyframes[0].up = [1e-9, -1, -5])), 'keyframes[0].up'],
    ['up zero', withChange((d) => (d.keyframes[0].up = [0, 0, 0])), 'keyframes[0].up'],
    ['unknown origin', withChange((d) => (d.keyframes[0].origin = 'auto')), 'keyframes[0].origin'],
    ['id too long', withChange((d) => (d.keyframes[0].id = 'x'.repeat(65))), 'keyframes[0].id'],
    ['id with markup', withChange((d) => (d.keyframes[0].id = '<b>')), 'keyframes[0].id'],
    ['id as a number', withChange((d) => (d.keyframes[0].id = 1)), 'keyframes[0].id'],
  ];
  it.each(cases)('%s', (_name, input, path) => {
    expect(pathsOf(input)).toEqual([path]);
  });

  it('reports a document from a newer version, naming both versions', () => {
    const issues = issuesOf(parseDocument(withChange((d) => (d.version = 7))));
    expect(issues).toHaveLength(1);
    expect(issues[0]!.path).toBe('version');
    expect(issues[0]!.message).toMatch(/newer version 7/);
    expect(issues[0]!.message).toMatch(new RegExp(`reads versions up to ${NEWEST_DOCUMENT_VERSION}`));
  });

  it('reports both keyframes of a duplicate time, by their input index', () => {
    const input = asJson(testDocument([testKey('a', 4), testKey('b', 1), testKey('c', 4)]));
    const issues = issuesOf(parseDocument(input));
    expect(issues.map((i) => i.path)).toEqual(['keyframes[0].time', 'keyframes[2].time']);
    expect(issues[0]!.message).toContain('keyframes[2]');
    expect(issues[1]!.message).toContain('keyframes[0]');
  });

  it('reports both keyframes of a duplicate id', () => {
    const input = asJson(testDocument([testKey('same', 0), testKey('same', 1)]));
    expect(pathsOf(input)).toEqual(['keyframes[0].id', 'keyframes[1].id']);
  });

  it('refuses too many keyframes', () => {
    const keys = Array.from({ length: LIMITS.maxKeyframes + 1 }, (_, i) => testKey(`k${i}`, i));
    expect(pathsOf(asJson(testDocument(keys)))).toEqual(['keyframes']);
    expect(parseDocument(asJson(testDocument(keys.slice(1)))).ok).toBe(true);
  });

  it('collects several problems at once and says what is allowed', () => {
    const input = withChange((d) => {
      d.settings.fps = 'fast';
      d.keyframes[0].fov = 200;
    });
    const issues = issuesOf(parseDocument(input));
    expect(issues.map((i) => i.path)).toEqual(['settings.fps', 'keyframes[0].fov']);
    expect(issues[1]!.message).toBe('The vertical field of view must be a number from 0.01 to 179 degrees; got 200.');
    expect(issues[0]!.message).toContain('the text "fast"');
  });

  it('returns every problem (the editor and the CLI show the first few and count the rest)', () => {
    const keys = Array.from({ length: 80 }, (_, i) => ({ ...testKey(`k${i}`, i), fov: -1 }));
    const issues = issuesOf(parseDocument(asJson(testDocument(keys))));
    expect(issues.map((i) => i.path)).toEqual(keys.map((_, i) => `keyframes[${i}].fov`));
  });

  it('keeps each message short when many keyframes share one time', () => {
    const keys = Array.from({ length: LIMITS.maxKeyframes }, (_, i) => testKey(`k${i}`, 0));
    const issues = issuesOf(parseDocument(asJson(testDocument(keys))));
    expect(issues).toHaveLength(LIMITS.maxKeyframes);
    expect(issues[0]!.message).toBe('Time 0 s is also used by keyframes[1], keyframes[2], keyframes[3] and 996 others; keyframe times must all differ.');
    expect(Math.max(...issues.map((i) => i.message.length))).toBeLessThan(120);
  });

  it('survives hostile objects', () => {
    const hostile = new Proxy({}, { get: () => { throw new Error('boom'); }, has: () => true });
    expect(pathsOf(hostile)).toEqual(['']);
    const cyclic: Record<string, unknown> = asJson(testDocument());
    cyclic.self = cyclic;
    expect(parseDocument(cyclic).ok).toBe(true);
    expect(() => parseDocument(undefined)).not.toThrow();
    expect(pathsOf(Symbol('x'))).toEqual(['']);
  });
});

describe('parseDocument: settings.timing', () => {
  it('defaults to keyframe timing without easing when absent, and the document keeps its version', () => {
    const input = withChange((d) => delete d.settings.timing);
    const result = parseDocument(input);
    expect(result).toEqual({ ok: true, document: testDocument() });
    expect(result.ok && result.document.settings.timing).toEqual({ mode: 'keyframes' });
    expect(result.ok && result.document.version).toBe(DOCUMENT_VERSION);
    expect('migratedFrom' in result).toBe(false);
  });

  it('keeps every valid combination and drops unknown timing fields', () => {
    for (const mode of ['keyframes', 'constant-speed'] as const) {
      for (const maxSpeed of [undefined, 1e-6, 0.5, 1e6]) {
        const timing = maxSpeed === undefined ? { mode } : { mode, maxSpeed };
        const result = parseDocument(withChange((d) => (d.settings.timing = { ...timing, extra: 1 })));
        expect(result.ok && result.document.settings.timing).toEqual(timing);
      }
    }
  });

  it('does not alias the input timing object', () => {
    const input = withChange((d) => (d.settings.timing = { mode: 'constant-speed', maxSpeed: 2 }));
    const result = parseDocument(input);
    input.settings.timing.mode = 'keyframes';
    expect(result.ok && result.document.settings.timing.mode).toBe('constant-speed');
  });

  it('names the allowed values', () => {
    const issues = issuesOf(parseDocument(withChange((d) => (d.settings.timing = { mode: 'arc', maxSpeed: -1 }))));
    expect(issues).toEqual([
      { path: 'settings.timing.mode', message: 'Must be "keyframes" or "constant-speed"; got the text "arc".' },
      { path: 'settings.timing.maxSpeed', message: 'The max perceived speed must be a number from 0.000001 to 1000000 metric units per second; got -1.' },
    ]);
  });

  it('is in the defaults and in new documents (as a copy)', () => {
    expect(DEFAULT_SETTINGS.timing).toEqual({ mode: 'keyframes' });
    const doc = createDocument();
    expect(doc.settings.timing).not.toBe(DEFAULT_SETTINGS.timing);
    doc.settings.timing.mode = 'constant-speed';
    expect(DEFAULT_SETTINGS.timing.mode).toBe('keyframes');
  });
});

describe('validateKeyframe', () => {
  const doc = testDocument();
  it('is empty for a valid keyframe', () => {
    expect(validateKeyframe(doc, doc.keyframes[1]!)).toEqual([]);
  });
  it('names the field by the keyframe index in the document', () => {
    expect(validateKeyframe(doc, { ...doc.keyframes[1]!, fov: 0 }).map((i) => i.path)).toEqual(['keyframes[1].fov']);
    expect(validateKeyframe(doc, { ...doc.keyframes[1]!, time: NaN }).map((i) => i.path)).toEqual(['keyframes[1].time']);
  });
  it('reports a time another keyframe has', () => {
    const issues = validateKeyframe(doc, { ...doc.keyframes[1]!, time: 5 });
    expect(issues).toEqual([{ path: 'keyframes[1].time', message: expect.stringContaining('keyframes[2]') }]);
  });
  it('uses "keyframe" as the path of a keyframe not in the document', () => {
    expect(validateKeyframe(doc, testKey('new', 2)).map((i) => i.path)).toEqual(['keyframe.time']);
    expect(validateKeyframe(doc, testKey('new', 3, { up: [0, 0, 1], eyeOffset: [0, 0, 1] })).map((i) => i.path)).toEqual(['keyframe.up']);
  });
});

describe('labels, ids, sorting', () => {
  it('labels user keys A, B, … and inserted keys a, b, … in time order', () => {
    const keys = [testKey('x', 3), testKey('i1', 1, { origin: 'inserted' }), testKey('y', 0), testKey('i2', 4, { origin: 'inserted' }), testKey('z', 2)];
    expect(Object.fromEntries(keyframeLabels(keys))).toEqual({ y: 'A', i1: 'a', z: 'B', x: 'C', i2: 'b' });
  });
  it('continues past Z as AA, AB, …', () => {
    expect([0, 25, 26, 27, 51, 52, 701, 702].map(alphabeticLabel)).toEqual(['A', 'Z', 'AA', 'AB', 'AZ', 'BA', 'ZZ', 'AAA']);
    const many = Array.from({ length: 28 }, (_, i) => testKey(`k${i}`, i, { origin: 'inserted' }));
    expect(keyframeLabels(many).get('k27')).toBe('ab');
  });
  it('makes ids one above the highest kN and unique', () => {
    expect(newKeyframeId(createDocument())).toBe('k1');
    expect(newKeyframeId(testDocument([testKey('k7', 0), testKey('cam', 1), testKey('k2', 2)]))).toBe('k8');
    expect(newKeyframeId(testDocument([testKey('k0001', 0)]))).toBe('k2');
    const huge = testDocument([testKey('k99999999999', 0)]);
    expect(newKeyframeId(huge)).toBe('k1');
  });
  it('sorts a copy by time', () => {
    const keys = [testKey('b', 2), testKey('a', 1)];
    expect(sortedByTime(keys).map((k) => k.id)).toEqual(['a', 'b']);
    expect(keys.map((k) => k.id)).toEqual(['b', 'a']);
  });
});
