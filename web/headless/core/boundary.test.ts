/**
 * The one wasm boundary (issue 20): the shipped module exports handles, one Failure and one
 * layout check — no one-shot keyframe functions and no test-only export — and the fit
 * reports bad input as the same structured Failure as the path, naming the recorded camera.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { CoreError, LAYOUT, layoutMismatch, loadCoreSync, packRecorded, type Core, type RecordedCameraView } from './index';
import * as wasm from './pkg/optflowcam_core.js';

const ROOT = join(__dirname, '..', '..', '..');
const exportsOf = (pkg: string) => WebAssembly.Module.exports(new WebAssembly.Module(readFileSync(join(ROOT, 'web', 'headless', 'core', pkg, 'optflowcam_core_bg.wasm')))).map((e) => e.name);

let core: Core;
beforeAll(() => {
  core = loadCoreSync(readFileSync(join(ROOT, 'web', 'headless', 'core', 'pkg', 'optflowcam_core_bg.wasm')));
});

describe('the shipped module', () => {
  it('has no test-only export; the test build has them', () => {
    const shipped = exportsOf('pkg');
    expect(shipped).toContain('pathhandle_new');
    expect(shipped).toContain('fithandle_new');
    for (const name of ['spline_msr', 'geodesic_msr']) {
      expect(shipped).not.toContain(name);
      expect(exportsOf('pkg-test')).toContain(name);
    }
  });

  it('has one shape for calls: handles, the Failure, one layout, and no one-shot keyframe function', () => {
    const functions = exportsOf('pkg').filter((name) => !name.startsWith('__') && !/^(pathhandle|fithandle|failure)_/.test(name) && name !== 'memory');
    // orbit_keyframes (New shot… → Orbit/Spiral) takes an orbit spec, not keyframes: a pure generator like image_flow_speed.
    expect(functions.sort()).toEqual(['image_flow_speed', 'layout', 'orbit_keyframes', 'validation_limits']);
  });

  it('checks its layout in one comparison', () => {
    expect(Array.from(wasm.layout())).toEqual([...LAYOUT]);
    expect(layoutMismatch(Array.from(wasm.layout()))).toBeNull();
    expect(layoutMismatch([11, 13, 5, 13, 11])).toMatch(/layout 11,13,5,13,11 does not match this editor's 11,13,5,13,11,4; rebuild it/);
  });
});

describe('fit failures', () => {
  const view = (time: number, offset: [number, number, number] = [0, 1, 5]): RecordedCameraView => ({ time, poi: [0, 0, 0], offset, up: [0, 1, 0], vfov: 0.8 });
  const settings = { rho: Math.SQRT2, aspect: 16 / 9 };

  it('name the recorded camera as the path names a keyframe', () => {
    let error: unknown;
    try {
      core.fitKeyframes(packRecorded([view(0), view(1, [0, 0, 0]), view(2)]), settings, { tolerance: 1e-3, maxKeys: 10 });
    } catch (e) {
      error = e;
    }
    expect(error).toBeInstanceOf(CoreError);
    const failure = error as CoreError;
    expect(failure.message).toBe('Fitting keyframes: recorded camera 2: the eye is at the POI');
    expect(failure.keyframes).toEqual([1]);
    expect(failure.labelled((i) => `#${i}`)).toBe('Fitting keyframes: recorded camera #1: the eye is at the POI');
  });

  it('keep the messages of settings and limits, and the module stays usable', () => {
    const good = packRecorded([view(0), view(1, [0, 1, 6]), view(2, [0, 1, 7])]);
    expect(() => core.fitKeyframes(good, settings, { tolerance: 0, maxKeys: 10 })).toThrow(/Fitting keyframes: the tolerance must be a positive number, got 0/);
    expect(() => core.fitKeyframes(good, settings, { tolerance: 1e-3, maxKeys: 1 })).toThrow(/at least 2 keyframes are needed/);
    expect(() => core.cameraDeviations(good, good.subarray(11), settings)).toThrow(/the two camera lists differ in length \(33 and 22 numbers\)/);
    // A recording against itself: no deviation beyond rounding.
    for (const d of core.cameraDeviations(good, good, settings)) expect(d).toBeLessThan(1e-12);
    expect(core.fitKeyframes(good, settings, { tolerance: 1e-3, maxKeys: 10 }).keys[0]).toBe(0);
  });
});
