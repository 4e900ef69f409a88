/**
 * fast-check generators of camera documents for the property tests: keyframes over
 * thirty orders of magnitude (POIs from 1e-3 to 1e29, eye offsets from 1e-11 to 1e4
 * times the POI's distance from the origin, sometimes right at the same-point limit),
 * up vectors that are sometimes nearly parallel to the view, very uneven keyframe times
 * (gaps of 1e-7 s next to gaps of seconds), every method, timing, ρ, fps and aspect —
 * and mutations of such documents that break one field.
 */
import fc from 'fast-check';
import { DOCUMENT_FORMAT, DOCUMENT_VERSION, LIMITS, METHODS, PARAMETRIZATIONS, TIMING_MODES, type Vec3 } from '../../model/document';

/** ±m·10^e with m in [1, 10) and e in [lo, hi]. */
export function magnitude(lo: number, hi: number): fc.Arbitrary<number> {
  return fc
    .tuple(fc.double({ min: 1, max: 9.999, noNaN: true }), fc.integer({ min: lo, max: hi }), fc.boolean())
    .map(([m, e, negative]) => (negative ? -1 : 1) * m * 10 ** e);
}

function vector(component: fc.Arbitrary<number>): fc.Arbitrary<Vec3> {
  return fc.tuple(component, component, component);
}

const poi = vector(fc.oneof({ weight: 1, arbitrary: fc.constant(0) }, { weight: 4, arbitrary: magnitude(-3, 6) }, { weight: 1, arbitrary: magnitude(25, 29) }));
// Uniform in value (fast-check's doubles are uniform over the float encodings, so almost all tiny,
// which would make most up vectors parallel to the view).
const unit = fc.noBias(fc.integer({ min: -1_000_000, max: 1_000_000 })).map((n) => n / 1_000_000);
const direction = vector(unit).filter((v) => Math.hypot(...v) > 1e-3);
/** An eye offset scaled to the POI's magnitude: 1e-11 to 1e4 of its distance from the origin (1e-12: right at the limit). */
const eyeOffset = (p: Vec3) =>
  fc
    .tuple(direction, fc.oneof({ weight: 12, arbitrary: fc.integer({ min: -11, max: 4 }) }, { weight: 1, arbitrary: fc.constant(-12) }))
    .map(([d, e]) => d.map((c) => c * Math.max(Math.hypot(...p), 1) * 10 ** e) as Vec3);
/** Up: usually a random vector, sometimes the world up, sometimes a near-parallel to the view (validation or the core must cope). */
const up = (offset: Vec3): fc.Arbitrary<Vec3> =>
  fc.oneof(
    { weight: 18, arbitrary: direction },
    { weight: 10, arbitrary: fc.constant<Vec3>([0, 1, 0]) },
    { weight: 1, arbitrary: fc.double({ min: -1e-7, max: 1e-7, noNaN: true }).map((t) => [offset[0] * (1 + t), offset[1], offset[2] * (1 - t)] as Vec3) },
  );
const fov = fc.oneof(fc.double({ min: LIMITS.fovMin, max: LIMITS.fovMax, noNaN: true }), fc.constantFrom(LIMITS.fovMin, LIMITS.fovMax, 50));
/** Gaps between keyframe times: mostly ordinary, sometimes tiny next to large (knot ratios up to 1e7). */
const gap = fc.oneof({ weight: 5, arbitrary: fc.double({ min: 0.05, max: 3, noNaN: true }) }, { weight: 1, arbitrary: fc.constantFrom(1e-3, 1e-5, 1e-7) });

/** A keyframe's playback timing: mostly none, sometimes a hold and eases (strengths from 0 to 1). */
const keyTiming = fc.oneof(
  { weight: 4, arbitrary: fc.constant({}) },
  { weight: 1, arbitrary: fc.record({ hold: fc.double({ min: 0, max: 2, noNaN: true }), easeIn: fc.double({ min: 0, max: 1, noNaN: true }), easeOut: fc.double({ min: 0, max: 1, noNaN: true }) }, { requiredKeys: [] }) },
);

const keyframe = (id: string, time: number, origin: 'user' | 'inserted') =>
  poi.chain((p) => fc.tuple(fc.constant(p), eyeOffset(p))).chain(([p, offset]) =>
    fc.record({ up: up(offset), fov, timing: keyTiming }).map(({ up: u, fov: f, timing }) => ({ id, time, poi: p, eyeOffset: offset, up: u, fov: f, origin, ...timing })),
  );

const keyframes = fc
  .tuple(fc.double({ min: 0, max: 10, noNaN: true }), fc.array(gap, { minLength: 1, maxLength: 5 }), fc.array(fc.boolean(), { minLength: 6, maxLength: 6 }))
  .chain(([start, gaps, inserted]) => {
    const times = gaps.reduce((ts, g) => [...ts, ts[ts.length - 1]! + g], [start]);
    return fc.tuple(...times.map((t, i) => keyframe(`k${i + 1}`, t, inserted[i] ? 'inserted' : 'user')));
  });

const settings = fc.record({
  method: fc.constantFrom(...METHODS),
  parametrization: fc.constantFrom(...PARAMETRIZATIONS),
  rho: fc.oneof(fc.double({ min: LIMITS.rhoMin, max: LIMITS.rhoMax, noNaN: true }), fc.constant(Math.SQRT2)),
  fps: fc.oneof({ weight: 4, arbitrary: fc.integer({ min: LIMITS.fpsMin, max: 30 }) }, { weight: 1, arbitrary: fc.constant(LIMITS.fpsMax) }),
  aspect: fc.double({ min: LIMITS.aspectMin, max: LIMITS.aspectMax, noNaN: true }),
  // Constant speed measures the path for every export (several core calls): rarer, to keep the test short.
  timing: fc.record({ mode: fc.oneof({ weight: 3, arbitrary: fc.constant(TIMING_MODES[0]!) }, { weight: 1, arbitrary: fc.constantFrom(...TIMING_MODES) }) }),
});

/** A current-version document as plain JSON-able data (it may still be invalid, e.g. up parallel to the view). */
export const documentData = fc.record({
  format: fc.constant(DOCUMENT_FORMAT),
  version: fc.constant(DOCUMENT_VERSION),
  scene: fc.constantFrom({ kind: 'sample', id: 'tabletop' }, { kind: 'none' }, { kind: 'file', name: 'city.glb', sha256: 'a'.repeat(64) }),
  settings,
  keyframes,
});

/** Values that do not belong anywhere in a document. */
const junk = fc.oneof(
  fc.constantFrom(null, true, '', '1e400', 'NaN', [], {}, [1, 2], -1, 0, 1e309, Number.MAX_VALUE, -Number.MIN_VALUE),
  fc.string({ maxLength: 8 }),
  fc.double(),
  fc.integer(),
);

/** Where in a document a mutation lands: a top-level field, a setting, or a keyframe field. */
const field = fc.oneof(
  fc.constantFrom(['format'], ['version'], ['scene'], ['scene', 'kind'], ['settings'], ['keyframes']),
  fc.constantFrom('method', 'parametrization', 'rho', 'fps', 'aspect', 'timing').map((k) => ['settings', k]),
  fc.tuple(fc.nat(8), fc.constantFrom('id', 'time', 'poi', 'eyeOffset', 'up', 'fov', 'origin', '0')).map(([i, k]) => ['keyframes', String(i), k]),
);

export type Mutation = { path: readonly string[]; value: unknown } | { path: readonly string[]; remove: true };

export const mutation: fc.Arbitrary<Mutation> = fc.oneof(
  fc.record({ path: field, value: junk }),
  field.map((path) => ({ path, remove: true as const })),
);

/** `data` (a JSON copy) with `m` applied; a path that does not exist is left alone. */
export function mutate(data: unknown, m: Mutation): unknown {
  const copy = JSON.parse(JSON.stringify(data)) as Record<string, unknown>;
  let target: unknown = copy;
  for (const key of m.path.slice(0, -1)) {
    if (typeof target !== 'object' || target === null) return copy;
    target = (target as Record<string, unknown>)[key];
  }
  if (typeof target !== 'object' || target === null) return copy;
  const last = m.path[m.path.length - 1]!;
  if ('remove' in m) delete (target as Record<string, unknown>)[last];
  else (target as Record<string, unknown>)[last] = m.value;
  return copy;
}
