/**
 * The exporter on the real file system: --out that names the project (directly, by another
 * spelling, or through a link) is refused without --force, and the output is written part
 * by part to a temporary file that replaces the target only when complete.
 */
import { mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { editorLikeDocument } from '../../web/headless/export/testing/documents';
import { parseBakedCsv } from '../../web/headless/export/baked';
import { EXIT_INVALID, EXIT_OK, runExport } from './exportCommand';
import { nodeIo, writeParts } from './main';

const dir = mkdtempSync(join(tmpdir(), 'optflowcam-cli-io-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function io() {
  const err: string[] = [];
  const out: string[] = [];
  return { io: { ...nodeIo(), err: (l: string) => err.push(l), out: (l: string) => out.push(l) }, err, out };
}

describe('export CLI on the file system', () => {
  const project = join(dir, 'shot.json');
  const text = `${JSON.stringify(editorLikeDocument(3), null, 2)}\n`;
  writeFileSync(project, text);
  symlinkSync(project, join(dir, 'link.json'));

  it.each([['the same path', project], ['another spelling of it', join(dir, '.', 'sub', '..', 'shot.json')], ['a link to it', join(dir, 'link.json')]])(
    'refuses --out naming the project file (%s) and leaves it untouched',
    (_what, out) => {
      const run = io();
      expect(runExport([project, '--format', 'json', '--out', out], run.io)).toBe(EXIT_INVALID);
      expect(run.err.join('\n')).toMatch(/is the project file itself.*--force/);
      expect(readFileSync(project, 'utf8')).toBe(text);
    },
  );

  it('overwrites the project only with --force', () => {
    const copy = join(dir, 'copy.json');
    writeFileSync(copy, text);
    const run = io();
    expect(runExport([copy, '--format', 'csv', '--out', copy, '--force'], run.io), run.err.join('\n')).toBe(EXIT_OK);
    expect(parseBakedCsv(readFileSync(copy, 'utf8')).ok).toBe(true);
  });

  it('writes the parts to a temporary file and renames it over the target', () => {
    const target = join(dir, 'out.csv');
    writeFileSync(target, 'old');
    expect(writeParts(target, ['a,', new Uint8Array([98, 10]), 'ü'])).toBe(6);
    expect(readFileSync(target, 'utf8')).toBe('a,b\nü');
    const failing = (function* () {
      yield 'half a file';
      throw new Error('the exporter stopped');
    })();
    expect(() => writeParts(target, failing)).toThrow('the exporter stopped');
    expect(readFileSync(target, 'utf8')).toBe('a,b\nü');
    expect(readdirSync(dir).filter((f) => f.includes('partial'))).toEqual([]);
  });

  it('refuses a project file over 4 MiB without reading it', () => {
    const big = join(dir, 'big.json');
    writeFileSync(big, ' '.repeat(4 * 1024 * 1024 + 1));
    const run = io();
    expect(runExport([big, '--format', 'csv'], run.io)).toBe(EXIT_INVALID);
    expect(run.err.join('\n')).toMatch(/4,194,305 bytes; project files are limited to 4,194,304 bytes/);
  });
});
