import { describe, expect, it } from 'vitest';
import { eyeOf, METHODS, type Keyframe, type Method } from '../model/document';
import { compareMethods, formatSummary, RATIO_END_TRIM, summarizeSpeeds, type MethodCurve } from './compare';
import { FIG10, fig10Keys, loadTestCore, sceneDocument, testSettings } from './testing';

const core = loadTestCore();

function table(name: string, curves: MethodCurve[]): string {
  const rows = curves.map((c) => `| ${c.method} | ${c.summary.length.toPrecision(4)} | ${c.summary.ratio.toPrecision(4)} | ${c.summary.maxSpeed.toPrecision(4)} | ${c.summary.minSpeed.toPrecision(4)} |`);
  return [`${name}:`, '| method | length | max/min | max speed | min speed |', ...rows].join('\n');
}

const cases: [string, Keyframe[]][] = [
  ['Fig. 10', fig10Keys()],
  ['Deep zoom', sceneDocument('deep-zoom').keyframes],
  ['Solar neighbourhood', sceneDocument('solar').keyframes],
];

describe('compareMethods: the paper\'s claim', () => {
  it('the Fig. 10 keyframes have the paper\'s distances', () => {
    const [k0, k1] = fig10Keys() as [Keyframe, Keyframe];
    const d = (a: readonly number[], b: readonly number[]) => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!);
    expect(d(k0.poi, eyeOf(k0))).toBeCloseTo(FIG10.startDistance, 12);
    expect(d(k1.poi, eyeOf(k1))).toBeCloseTo(FIG10.endDistance, 12);
    expect(d(k0.poi, k1.poi)).toBeCloseTo(FIG10.poiDistance, 12);
  });

  it.each(cases)('%s: OptFlowCam\'s max/min speed ratio is far smaller than every other method\'s', (name, keys) => {
    const curves = compareMethods(core, keys, testSettings());
    console.log(table(name, curves));
    expect(curves.map((c) => c.method)).toEqual(METHODS);
    const ratio = (m: Method) => curves.find((c) => c.method === m)!.summary.ratio;
    for (const other of METHODS.filter((m) => m !== 'optflowcam')) {
      expect(ratio(other), `${other} ratio ${ratio(other)} vs OptFlowCam ${ratio('optflowcam')}`).toBeGreaterThan(3 * ratio('optflowcam'));
    }
    for (const c of curves) {
      expect(c.speeds.every((v) => Number.isFinite(v) && v >= 0), `${c.method} speeds finite`).toBe(true);
      expect(c.summary.length).toBeGreaterThan(0);
    }
  });

  it('two keyframes with OptFlowCam: the same speed profile at every scale (a fixed time warp of the geodesic)', () => {
    // The spline's end conditions (c₋₁ = c₀, Eqs. 38/39) keep every pyramid point on the
    // geodesic c₀ → c₁, so only its timing differs from the geodesic's, the same for every pair.
    const [fig10] = compareMethods(core, fig10Keys(), testSettings(), 2048, ['optflowcam']);
    const [deep] = compareMethods(core, sceneDocument('deep-zoom').keyframes, testSettings(), 2048, ['optflowcam']);
    expect(deep!.summary.ratio).toBeCloseTo(fig10!.summary.ratio, 3);
    expect(fig10!.summary.ratio).toBeLessThan(3);
  });
});

describe('summarizeSpeeds', () => {
  const times = Float64Array.from({ length: 101 }, (_, i) => i / 10); // 0..10 s
  it('integrates by the trapezoid rule and ignores the ends for the ratio', () => {
    const speeds = times.map((t) => (t === 0 || t === 10 ? 0 : 2 + t / 10)); // zeros only at the very ends
    const s = summarizeSpeeds(times, speeds);
    // RATIO_END_TRIM · 10 s = 0.1 s: the samples from 0.1 s to 9.9 s count.
    expect(RATIO_END_TRIM).toBe(0.01);
    expect(s.maxSpeed).toBeCloseTo(2.99, 12);
    expect(s.minSpeed).toBeCloseTo(2.01, 12);
    expect(s.ratio).toBeCloseTo(2.99 / 2.01, 12);
    let expected = 0;
    for (let i = 1; i < 101; i++) expected += 0.5 * (speeds[i - 1]! + speeds[i]!) * 0.1;
    expect(s.length).toBeCloseTo(expected, 12);
  });
  it('is Infinity for a stop inside, 1 for no motion', () => {
    expect(summarizeSpeeds(times, times.map((t) => Math.abs(t - 5))).ratio).toBe(Infinity);
    expect(summarizeSpeeds(times, new Float64Array(101)).ratio).toBe(1);
    expect(formatSummary(summarizeSpeeds(times, times.map((t) => Math.abs(t - 5))))).toBe('length 25.0 · speed max/min ∞ (stops)');
  });
});
