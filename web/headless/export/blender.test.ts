/**
 * Imports exported .glb files into Blender (e2e/export-clients/blender_check.py) and checks
 * the camera poses there. Needs `blender` on PATH: in CI (CI=true) a missing Blender fails
 * the test; locally it is skipped with a logged reason.
 */
import { describe, expect, test } from 'vitest';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { bakedPath } from './baked';
import { writeGlb } from './gltf';
import { lookAtSamples } from './testing/samples';

const SCRIPT = fileURLToPath(new URL('../../../e2e/export-clients/blender_check.py', import.meta.url));
const BLENDER_TIMEOUT_MS = 120_000;

const hasBlender = spawnSync('blender', ['--version'], { encoding: 'utf8', timeout: 60_000 }).status === 0;
const inCi = process.env.CI === 'true' || process.env.CI === '1';
if (!hasBlender && !inCi) console.warn('blender.test.ts skipped: `blender` is not on PATH (set CI=true to make this a failure)');

interface CheckResult {
  ok: boolean;
  blender?: string;
  error?: string;
  worst?: { position_relative: number; direction_deg: number; up_deg: number };
  yfov?: { animated_in_blender: boolean; first_yfov_deg: number; note: string };
  failures?: unknown[];
}

function runCheck(glb: Uint8Array, expected: object): { status: number | null; result: CheckResult; log: string } {
  const dir = mkdtempSync(join(tmpdir(), 'optflowcam-blender-'));
  try {
    writeFileSync(join(dir, 'camera.glb'), glb);
    writeFileSync(join(dir, 'expected.json'), JSON.stringify(expected));
    const run = spawnSync('blender', ['-b', '--factory-startup', '--python', SCRIPT, '--', join(dir, 'camera.glb'), join(dir, 'expected.json')], {
      encoding: 'utf8', timeout: BLENDER_TIMEOUT_MS,
    });
    const log = `${run.stdout}\n${run.stderr}`;
    const line = run.stdout.split('\n').find((l) => l.startsWith('BLENDER_CHECK_RESULT '));
    if (!line) throw new Error(`blender_check.py printed no result (status ${run.status}):\n${log.slice(-3000)}`);
    return { status: run.status, result: JSON.parse(line.slice('BLENDER_CHECK_RESULT '.length)), log };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

describe.runIf(hasBlender || inCi)('Blender client check', () => {
  test('Blender is available', () => {
    expect(hasBlender, 'CI=true but `blender` is not on PATH; install Blender (Debian: apt-get install blender)').toBe(true);
  });

  test.each([
    ['plain', false],
    ['origin-shifted', true],
  ] as const)('%s .glb: Blender camera matches the samples after Y-up → Z-up', (_name, originShift) => {
    const samples = lookAtSamples({ offset: [2, -1, 3] });
    const { status, result, log } = runCheck(writeGlb(samples, { aspect: 16 / 9, originShift }).bytes, bakedPath(samples, 30));
    console.log(`Blender ${result.blender} (${_name}): ${JSON.stringify(result.worst)}; yfov: ${result.yfov?.note}`);
    expect(result.ok, JSON.stringify(result, null, 1) + log.slice(-2000)).toBe(true);
    expect(status).toBe(0);
    expect(result.worst!.position_relative).toBeLessThan(1e-5);
  }, BLENDER_TIMEOUT_MS);

  test('the check fails when the expected poses differ', () => {
    const samples = lookAtSamples();
    const expected = bakedPath(samples, 30);
    expected.frames = expected.frames.map((f) => ({ ...f, eye: [f.eye[0], f.eye[1] + 0.01, f.eye[2]] }));
    const { status, result } = runCheck(writeGlb(samples, { aspect: 16 / 9 }).bytes, expected);
    expect(result.ok).toBe(false);
    expect(status).toBe(1);
  }, BLENDER_TIMEOUT_MS);
});
