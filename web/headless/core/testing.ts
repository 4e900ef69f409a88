/**
 * The reference vectors (core-rs/tests/vectors/*.json, or the folder in OPTFLOWCAM_VECTORS)
 * for tests of the core through the facade, and the strict-tier comparison of the vectors'
 * README: `|s − s_exp| ≤ s_rel·s_exp`, `|m − m_exp|` and `|eye − eye_exp| ≤ pos_rel·P`,
 * `max |R − R_exp| ≤ R_abs`, with `P = max(|m_i| of the inputs, |m_exp|, |eye_exp|, s_exp)`.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as reference from './pkg-test/optflowcam_core.js';

const ROOT = join(__dirname, '..', '..', '..');
export const VECTORS = process.env.OPTFLOWCAM_VECTORS ?? join(ROOT, 'core-rs', 'tests', 'vectors');

/**
 * The reference-vector exports on paper cameras (m xyz, s, R row-major per camera): only in
 * the test build of the core (the `test-exports` feature, web/headless/core/pkg-test/, made by
 * scripts/build-core.mjs next to the shipped pkg/), never in the shipped module.
 */
export interface ReferenceExports {
  splineMsr(knots: Float64Array, cameras: Float64Array, times: Float64Array, rho: number): Float64Array;
  geodesicMsr(c0: Float64Array, c1: Float64Array, ts: Float64Array, rho: number): { distance: number; cameras: Float64Array };
}

export function loadReferenceExports(): ReferenceExports {
  reference.initSync({ module: readFileSync(join(ROOT, 'web', 'headless', 'core', 'pkg-test', 'optflowcam_core_bg.wasm')) });
  return {
    splineMsr: (knots, cameras, times, rho) => reference.spline_msr(knots, cameras, times, rho),
    geodesicMsr: (c0, c1, ts, rho) => {
      const a = reference.geodesic_msr(c0, c1, ts, rho);
      return { distance: a[0]!, cameras: a.subarray(1) };
    },
  };
}

export interface VCamera { m: number[]; s: number; R: number[][]; eye?: number[] }
export interface VSample extends VCamera { t: number }
export interface Tolerance { s_rel: number; pos_rel: number; R_abs: number; dist_rel: number; dist_abs: number }
export interface VCase {
  id: string; kind?: string; f?: number;
  c0?: VCamera; c1?: VCamera; keys?: VCamera[]; knots?: number[];
  expected: { distance?: number; samples?: VSample[]; sensitive_samples?: number[] };
  tolerance: { strict: Tolerance };
}

/** Every case of every vector file, each with its file's `kind` unless it has its own. */
export function loadCases(): VCase[] {
  return readdirSync(VECTORS)
    .filter((f) => f.endsWith('.json'))
    .flatMap((f) => {
      const doc = JSON.parse(readFileSync(join(VECTORS, f), 'utf8')) as { kind: string; cases: VCase[] };
      return doc.cases.map((c) => ({ ...c, kind: c.kind ?? doc.kind }));
    });
}

/** A computed camera to compare: `R` row-major with columns r, u, a; `eye` optional. */
export interface GotCamera { m: number[]; s: number; R: number[]; eye?: number[] }

/** The strict-tier failures of `got` against sample `e` of case `c` (empty when it passes), each naming the field, both values and the bound. */
export function strictMisses(c: VCase, e: VSample, got: GotCamera): string[] {
  const tol = c.tolerance.strict;
  const inputs = c.kind === 'geodesic' ? [c.c0!, c.c1!] : c.keys!;
  const p = Math.max(...inputs.map((k) => Math.hypot(...k.m)), Math.hypot(...e.m), e.eye ? Math.hypot(...e.eye) : 0, e.s);
  const gap = (a: number[], b: number[]) => Math.hypot(...a.map((v, i) => v - b[i]!));
  const misses: string[] = [];
  const at = `${c.id} t=${e.t}`;
  if (!(Math.abs(got.s - e.s) <= tol.s_rel * e.s)) misses.push(`${at} s ${got.s} vs ${e.s} (bound ${tol.s_rel * e.s})`);
  const dm = gap(got.m, e.m);
  if (!(dm <= tol.pos_rel * p)) misses.push(`${at} m off by ${dm} (bound ${tol.pos_rel * p})`);
  if (got.eye && e.eye) {
    const de = gap(got.eye, e.eye);
    if (!(de <= tol.pos_rel * p)) misses.push(`${at} eye off by ${de} (bound ${tol.pos_rel * p})`);
  }
  const dR = Math.max(...e.R.flat().map((v, j) => Math.abs(v - got.R[j]!)));
  if (!(dR <= tol.R_abs)) misses.push(`${at} R off by ${dR} (bound ${tol.R_abs})`);
  return misses;
}
