#!/usr/bin/env node
/**
 * Builds the splat sample scene public/scenes/garden.spz (committed, ≤ 5 MB; run again to
 * reproduce it): the procedural "Garden boulder" Gaussians (garden.mjs) written as a 3DGS .ply
 * by our writer, converted to SPZ v4 by @playcanvas/splat-transform (the format's maintained
 * converter). Usage: node scripts/splats/makeSample.mjs
 */
import { mkdtempSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { gardenGaussians } from './garden.mjs';
import { writeGaussianPly } from './gaussians.mjs';
import { splatTransform } from './splatTransform.mjs';

const MAX_SAMPLE_BYTES = 5 * 1024 * 1024;
const out = join(import.meta.dirname, '../../public/scenes/garden.spz');
const work = mkdtempSync(join(tmpdir(), 'garden-'));
try {
  const ply = join(work, 'garden.ply');
  const set = gardenGaussians();
  writeFileSync(ply, writeGaussianPly(set));
  splatTransform(ply, out);
  const size = statSync(out).size;
  if (size > MAX_SAMPLE_BYTES) throw new Error(`garden.spz is ${size} bytes, over the ${MAX_SAMPLE_BYTES}-byte budget`);
  console.log(`public/scenes/garden.spz: ${set.count} splats, ${size} bytes`);
} finally {
  rmSync(work, { recursive: true, force: true });
}
