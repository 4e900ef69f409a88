/**
 * One set of keyframe rules (issue 10 item 8): the document model
 * (parseDocument) and the core (through the facade) accept and refuse the same
 * keyframes. Both run the table core-rs/tests/validation-cases.json, which the
 * Rust side (core-rs/tests/validation.rs) runs through parse_keys too, and the
 * core's exported limits are the model's constants.
 */
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { parseDocument } from '../model/document';
import { LIMITS, MIN_VECTOR_LENGTH, SAME_POINT_RELATIVE_TOLERANCE, UP_PARALLEL_SINE_TOLERANCE, type Keyframe, type Vec3 } from '../model/schema';
import { asJson, testDocument } from '../model/testing';
import { CoreError, loadCoreSync, type Core } from './index';

const ROOT = join(__dirname, '..', '..', '..');

interface TableKey { time: number; eye: number[]; poi: number[]; up: number[]; fov: number }
interface TableCase { name: string; key?: Partial<TableKey>; count?: number; valid: boolean; field?: string }
const table = JSON.parse(readFileSync(join(ROOT, 'core-rs', 'tests', 'validation-cases.json'), 'utf8')) as { base: TableKey; cases: TableCase[] };

let core: Core;
beforeAll(() => {
  core = loadCoreSync(readFileSync(join(ROOT, 'web', 'headless', 'core', 'pkg', 'optflowcam_core_bg.wasm')));
});

function keyframe(id: string, k: TableKey): Keyframe {
  const eyeOffset: Vec3 = [k.eye[0]! - k.poi[0]!, k.eye[1]! - k.poi[1]!, k.eye[2]! - k.poi[2]!];
  return { id, time: k.time, poi: k.poi as Vec3, eyeOffset, up: k.up as Vec3, fov: k.fov, origin: 'user' };
}

function keyframesOf(c: TableCase): Keyframe[] {
  if (c.count !== undefined) return Array.from({ length: c.count }, (_, i) => keyframe(`k${i}`, { ...table.base, time: i }));
  return [keyframe('k0', { ...table.base, time: 0 }), keyframe('k1', { ...table.base, ...c.key })];
}

describe('one set of keyframe rules: web/headless/model and the core', () => {
  it('the core applies the document limits', () => {
    expect(core.validationLimits()).toEqual({
      maxKeyframes: LIMITS.maxKeyframes,
      maxTime: LIMITS.maxTime,
      fovMin: LIMITS.fovMin,
      fovMax: LIMITS.fovMax,
      maxAbsCoordinate: LIMITS.maxAbsCoordinate,
      samePointRelative: SAME_POINT_RELATIVE_TOLERANCE,
      minVectorLength: MIN_VECTOR_LENGTH,
      upParallelSine: UP_PARALLEL_SINE_TOLERANCE,
    });
  });

  it.each(table.cases.map((c) => [c.name, c] as const))('%s', (_name, c) => {
    const keys = keyframesOf(c);
    const doc = asJson(testDocument(keys));
    const parsed = parseDocument(doc);
    let coreError: unknown;
    try {
      core.sampleUniform(keys, doc.settings, 2);
    } catch (e) {
      coreError = e;
    }
    if (c.valid) {
      expect(parsed, 'the model').toMatchObject({ ok: true });
      expect(coreError, 'the core').toBeUndefined();
      return;
    }
    expect(parsed.ok, 'the model refuses').toBe(false);
    expect(coreError, 'the core refuses').toBeInstanceOf(CoreError);
    const issues = parsed.ok ? [] : parsed.issues;
    if (c.field === 'keyframes') {
      expect(issues.map((i) => i.path)).toContain('keyframes');
      expect((coreError as CoreError).message).toMatch(/too many keyframes/);
    } else {
      expect(issues.some((i) => i.path === `keyframes[1].${c.field}` || i.path.startsWith(`keyframes[1].${c.field}[`)), JSON.stringify(issues)).toBe(true);
      expect((coreError as CoreError).keyframes).toEqual([1]);
    }
  });
});
