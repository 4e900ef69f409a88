import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { Keyframe, Settings, Vec3 } from '../model/document';
import { DEFAULT_SETTINGS, keyframeFromView } from '../model/document';
import { keyframesFromVectors } from './vectorKeys';
import { CoreError, coreLoadFailure, loadCoreSync, MSR_STRIDE, SAMPLE, SAMPLE_STRIDE, type Core } from './index';
import { loadCases, loadReferenceExports, strictMisses, VECTORS, type ReferenceExports, type VCamera, type VCase } from './testing';

const ROOT = join(__dirname, '..', '..', '..');

function msr(cams: VCamera[]): Float64Array {
  return Float64Array.from(cams.flatMap((c) => [...c.m, c.s, ...c.R.flat()]));
}

let core: Core;
/** The reference-vector exports of the core's test build (the shipped module has none). */
let ref: ReferenceExports;
beforeAll(() => {
  core = loadCoreSync(readFileSync(join(ROOT, 'web', 'headless', 'core', 'pkg', 'optflowcam_core_bg.wasm')));
  ref = loadReferenceExports();
});

function wasmSamples(c: VCase): Float64Array {
  const ts = Float64Array.from((c.expected.samples ?? []).map((s) => s.t));
  if (c.kind === 'geodesic') return ref.geodesicMsr(msr([c.c0!]), msr([c.c1!]), ts, Math.SQRT2).cameras;
  return ref.splineMsr(Float64Array.from(c.knots!), msr(c.keys!), ts, Math.SQRT2);
}

describe('reference vectors through the wasm build (strict tier)', () => {
  const cases = loadCases();
  it('finds the vectors', () => expect(cases.length).toBeGreaterThan(0));
  for (const c of cases) {
    it(c.id, () => {
      const tol = c.tolerance.strict;
      const got = wasmSamples(c);
      const misses = (c.expected.samples ?? []).flatMap((e, i) => {
        if (c.expected.sensitive_samples?.includes(i)) return [];
        const o = i * MSR_STRIDE;
        return strictMisses(c, e, { m: Array.from(got.subarray(o, o + 3)), s: got[o + 3]!, R: Array.from(got.subarray(o + 4, o + 13)) });
      });
      expect(misses).toEqual([]);
      if (c.kind === 'geodesic' && c.expected.distance !== undefined) {
        const ts = new Float64Array(0);
        const d = ref.geodesicMsr(msr([c.c0!]), msr([c.c1!]), ts, Math.SQRT2).distance;
        expect(Math.abs(d - c.expected.distance)).toBeLessThanOrEqual(tol.dist_rel * c.expected.distance + tol.dist_abs);
      }
    });
  }
});

describe('wasm equals native', () => {
  // Built by `cargo test --workspace` before vitest runs in `npm test`; a cold build takes a while.
  it('matches the native build within 1e-12 on every vector case', { timeout: 300_000 }, () => {
    const out = execFileSync('cargo', ['run', '-q', '-p', 'optflowcam-core', '--example', 'native_samples', '--', VECTORS], {
      cwd: ROOT,
      encoding: 'utf8',
      maxBuffer: 64 << 20,
    });
    const native = JSON.parse(out) as Record<string, number[]>;
    const cases = loadCases();
    expect(Object.keys(native).length).toBe(cases.length);
    for (const c of cases) {
      const n = native[c.id]!;
      const w = c.kind === 'geodesic' ? [ref.geodesicMsr(msr([c.c0!]), msr([c.c1!]), new Float64Array(0), Math.SQRT2).distance, ...wasmSamples(c)] : Array.from(wasmSamples(c));
      expect(w.length, c.id).toBe(n.length);
      let worst = 0;
      w.forEach((v, i) => {
        worst = Math.max(worst, Math.abs(v - n[i]!) / Math.max(1, Math.abs(n[i]!)));
      });
      expect(worst, `${c.id}: worst relative difference`).toBeLessThanOrEqual(1e-12);
    }
  });
});

function key(id: string, time: number, eye: [number, number, number], poi: [number, number, number], fov = 40): Keyframe {
  return { id, time, ...keyframeFromView({ eye, poi, up: [0, 1, 0], fov }), origin: 'user' };
}

const settings: Settings = { ...DEFAULT_SETTINGS };

/** The CoreError `f` throws (fails the test when it throws nothing or something else). */
function thrownCoreError(f: () => unknown): CoreError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(CoreError);
    return e as CoreError;
  }
  throw new Error('expected a CoreError, but nothing was thrown');
}
const keys = [key('a', 0, [0, 2, 8], [0, 0, 0]), key('b', 2, [6, 1, 2], [5, 0, 0], 30), key('c', 5, [1, 30, 40], [0, 0, 0], 55)];

describe('facade', () => {
  it('samples every method in one call with the documented stride', () => {
    for (const method of ['optflowcam', 'linear', 'transformation', 'euclidean-catmull-rom'] as const) {
      const out = core.sampleUniform(keys, { ...settings, method }, 200);
      expect(out.length).toBe(200 * SAMPLE_STRIDE);
      expect(out[0]).toBe(0);
      expect(out[199 * SAMPLE_STRIDE]).toBe(5);
      // The first and last samples are the keyframes.
      expect(Array.from(out.subarray(SAMPLE.eye, SAMPLE.eye + 3))).toEqual([0, 2, 8].map((v) => expect.closeTo(v, 12)));
      const last = 199 * SAMPLE_STRIDE;
      expect(out[last + SAMPLE.vfov]).toBeCloseTo((55 * Math.PI) / 180, 12);
      expect(out.every(Number.isFinite)).toBe(true);
    }
  });

  it('reports bad input as CoreError and stays usable', () => {
    const bad = [keys[0]!, { ...keys[1]!, eyeOffset: [0, 0, 0] as Vec3 }];
    expect(() => core.sampleUniform(bad, settings, 10)).toThrow(CoreError);
    expect(() => core.sampleUniform(bad, settings, 10)).toThrow(/keyframe 2: the POI is at the eye/);
    expect(() => core.sampleUniform([keys[1]!, keys[0]!], settings, 10)).toThrow(/strictly increase/);
    expect(() => core.sampleUniform([{ ...keys[0]!, fov: Number.NaN }, keys[1]!], settings, 10)).toThrow(/FOV is not a finite number/);
    expect(() => core.sampleUniform([keys[0]!], settings, 10)).toThrow(/at least 2 keyframes/);
    expect(() => core.sampleUniform(keys, { ...settings, rho: -1 }, 10)).toThrow(/ρ/);
    expect(core.sampleUniform(keys, settings, 10).length).toBe(10 * SAMPLE_STRIDE);
  });

  it('refuses a path that leaves the range of numbers, naming the keyframes (issue 10)', () => {
    // Keyframes at 0 s, 1e-5 s and 1 s: the knot ratio 1e5 makes the spline overshoot beyond f64.
    const uneven = [keys[0]!, { ...keys[1]!, time: 1e-5 }, { ...keys[2]!, time: 1 }];
    const e = thrownCoreError(() => core.sampleUniform(uneven, settings, 1000));
    expect(e.keyframes).toEqual([0, 1]);
    expect(e.message).toMatch(/^Sampling the path: keyframes 1 and 2 are 1e-5 s apart but their neighbours 1 s: the spline overshoots/);
    expect(e.labelled((i) => 'ABC'[i]!)).toMatch(/^Sampling the path: keyframes A and B are 1e-5 s apart/);
    // Input errors name their keyframe the same way.
    const input = thrownCoreError(() => core.sampleUniform([keys[0]!, { ...keys[1]!, eyeOffset: [0, 0, 0] }], settings, 10));
    expect(input.keyframes).toEqual([1]);
    expect(input.labelled(() => 'B')).toBe('Sampling the path: keyframe B: the POI is at the eye; move it in front of the camera');
    // The other methods, and 1e-2 s spacing, are finite.
    expect(core.sampleUniform(uneven, { ...settings, method: 'linear' }, 1000).every(Number.isFinite)).toBe(true);
    expect(core.sampleUniform([keys[0]!, { ...keys[1]!, time: 1e-2 }, { ...keys[2]!, time: 1 }], settings, 1000).every(Number.isFinite)).toBe(true);
  });

  it('redistributes times keeping the ends', () => {
    const times = core.redistributeTimes(keys, settings, 'centripetal');
    expect(times[0]).toBe(0);
    expect(times[2]).toBe(5);
    expect(times[1]).toBeGreaterThan(0);
    expect(times[1]).toBeLessThan(5);
    expect(core.redistributeTimes(keys, settings, 'uniform')).toEqual([0, 2.5, 5]);
  });

  it('measures a constant image-flow speed along a two-key pure zoom', () => {
    const zoom = [key('a', 0, [0, 0, 1], [0, 0, 0]), key('b', 1, [0, 0, 1e6], [0, 0, 0])];
    const out = core.sampleUniform(zoom, { ...settings, method: 'transformation' }, 3);
    expect(core.imageFlowSpeed(out).length).toBe(3);
  });
});

describe('gaps through the facade', () => {
  // The vectors' sp4_generic keyframes as look-at keys with f = 1 (aspect 1, vfov = 2·atan(1/2)).
  const sp4 = loadCases().find((c) => c.id === 'sp4_generic')!;
  const gapKeys: Keyframe[] = keyframesFromVectors(sp4.keys!, sp4.knots!, 30);
  const s1: Settings = { ...settings, aspect: 1 };

  it('finds the two gaps of sp4_generic at their exact times', () => {
    const gaps = core.findGaps(gapKeys, s1);
    expect(gaps.map((g) => g.time * 30)).toEqual([expect.closeTo(36.26326842222929, 6), expect.closeTo(103.73673157777071, 6)]);
    expect(gaps[0]!.rotationJumpDeg).toBeCloseTo(3.92299, 3);
    expect(gaps[1]!.eyeJump).toBeCloseTo(0.83215, 4);
  });

  it('repairs them with inserted keyframes at their true times', () => {
    const fix = core.fixGaps(gapKeys, s1);
    expect(fix.remaining).toEqual([]);
    expect(fix.inserted.length).toBe(2);
    const repaired = [...gapKeys, ...fix.inserted.map((k, i) => ({ id: `n${i}`, time: k.time, ...keyframeFromView(k), origin: 'inserted' as const }))].sort((a, b) => a.time - b.time);
    expect(core.findGaps(repaired, s1)).toEqual([]);
    // The new path passes through the inserted keyframes.
    for (const k of fix.inserted) {
      const out = core.samplePath(repaired, s1, Float64Array.of(k.time));
      expect(Math.hypot(out[1]! - k.eye[0], out[2]! - k.eye[1], out[3]! - k.eye[2])).toBeLessThan(1e-9);
    }
    expect(fix.inserted[0]!.reason).toMatch(/gap at 1\.209 s/);
    expect(fix.inserted[0]!.reason, 'the reason in plain words').toMatch(/the view would jump, turning \d+\.\d° while the eye moves/);
    expect(fix.inserted[0]!.reason, 'no pyramid-level jargon').not.toMatch(/pyramid|level|B0|B1/);
  });

  it('returns inserted keyframes with the eye offset from the POI (full precision) and the absolute eye', () => {
    for (const k of core.fixGaps(gapKeys, s1).inserted) {
      expect(k.eyeOffset.every(Number.isFinite)).toBe(true);
      expect(Math.hypot(...k.eyeOffset)).toBeGreaterThan(0);
      k.eye.forEach((e, j) => expect(e).toBe(k.poi[j]! + k.eyeOffset[j]!));
    }
  });
});

describe('loading', () => {
  it('names missing WebAssembly SIMD, which the core is built with, instead of a compile error', () => {
    expect(coreLoadFailure(new Error('boom'))).toBe('The WebAssembly core could not be loaded: boom');
    const withoutSimd = coreLoadFailure(new WebAssembly.CompileError('invalid opcode 0xfd'), () => false);
    expect(withoutSimd).toContain('lacks WebAssembly SIMD');
    expect(withoutSimd).toContain('Safari 16.4+');
  });

  it('probes with a module that needs SIMD and nothing else', () => {
    let probe: Uint8Array<ArrayBuffer> | undefined;
    coreLoadFailure(undefined, (bytes) => ((probe = bytes), true));
    expect(WebAssembly.validate(probe!)).toBe(true);
    // The same module with its SIMD prefix byte (0xfd) replaced is invalid: the probe tests that instruction.
    const broken = probe!.slice();
    broken[broken.indexOf(0xfd)] = 0xff;
    expect(WebAssembly.validate(broken)).toBe(false);
  });
});
