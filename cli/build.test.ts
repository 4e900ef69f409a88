/**
 * The command-line bundle is rebuilt exactly when a source it bundles changes: staleness
 * comes from the bundler's own list of inputs (cli/build.mjs), so a module the exporter
 * imports from anywhere in web/ (here web/headless/analysis, which the time warp brought in) counts.
 */
import { mkdtempSync, readFileSync, rmSync, statSync, utimesSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
// @ts-expect-error -- plain ESM build script
import { bundlePaths, buildCli, ROOT, staleReason } from './build.mjs';

const outDir = mkdtempSync(join(tmpdir(), 'optflowcam-cli-'));
afterAll(() => rmSync(outDir, { recursive: true, force: true }));

describe('command-line bundle staleness', () => {
  it('lists what it bundled and is rebuilt when one of those sources changes', async () => {
    expect(staleReason('export', outDir)).toBe('not built yet');
    await buildCli('export', outDir);
    const { files } = JSON.parse(readFileSync(bundlePaths('export', outDir).inputs, 'utf8')) as { files: string[] };
    for (const source of ['cli/export/main.ts', 'web/headless/export/exportDocument.ts', 'web/headless/analysis/timing.ts', 'web/headless/model/validate.ts']) {
      expect(files).toContain(source);
    }
    expect(files.every((f) => !f.includes('node_modules')), 'packages stay external').toBe(true);
    expect(staleReason('export', outDir)).toBeNull();

    // An edit to the time warp (its mtime moves past the bundle's) makes the bundle stale.
    const source = resolve(ROOT, 'web/headless/analysis/timing.ts');
    const { atime, mtime } = statSync(source);
    const later = new Date(statSync(bundlePaths('export', outDir).bundle).mtimeMs + 5000);
    try {
      utimesSync(source, later, later);
      expect(staleReason('export', outDir)).toBe('web/headless/analysis/timing.ts changed');
    } finally {
      utimesSync(source, atime, mtime);
    }
    expect(staleReason('export', outDir)).toBeNull();
  });
});
