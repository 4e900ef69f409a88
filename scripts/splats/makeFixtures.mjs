#!/usr/bin/env node
/**
 * Writes the splat test fixtures into e2e/fixtures/splats/ (committed; run again to reproduce):
 * a ball of Gaussians written by our 3DGS .ply writer (SH degree 0 and 3), converted by
 * @playcanvas/splat-transform (a library made for these formats) to .spz v4, .spz v3,
 * .compressed.ply and .sog; the .splat by our writer (no third-party writer exists on npm).
 * Usage: node scripts/splats/makeFixtures.mjs
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ballGaussians } from './garden.mjs';
import { writeGaussianPly } from './gaussians.mjs';
import { writeAntimatterSplat } from './antimatterSplat.mjs';
import { splatTransform } from './splatTransform.mjs';

const dir = join(import.meta.dirname, '../../e2e/fixtures/splats');
mkdirSync(dir, { recursive: true });
const ball = ballGaussians(3000, 0);
writeFileSync(join(dir, 'ball.ply'), writeGaussianPly(ball));
writeFileSync(join(dir, 'ball.splat'), writeAntimatterSplat(ball));
writeFileSync(join(dir, 'ball-sh3.ply'), writeGaussianPly(ballGaussians(1500, 3)));
splatTransform(join(dir, 'ball.ply'), join(dir, 'ball.spz'));
splatTransform(join(dir, 'ball.ply'), join(dir, 'ball-v3.spz'), ['--spz-version', '3']);
splatTransform(join(dir, 'ball-sh3.ply'), join(dir, 'ball-sh3.spz'));
splatTransform(join(dir, 'ball.ply'), join(dir, 'ball.compressed.ply'));
splatTransform(join(dir, 'ball.ply'), join(dir, 'ball.sog'));
console.log(`splat fixtures written to ${dir}`);
