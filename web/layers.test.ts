/**
 * The line between headless and browser code (ARCHITECTURE.md, "Layers"):
 * web/headless/ (core, model, analysis, export, gltf, import, renderOptions) and server/ run in Node with no DOM —
 * the CLI, a server and a renderer page reuse them — so they import only each
 * other and a short list of platform-neutral packages, never three.js
 * or web/browser. (tsconfig.headless.json separately type-checks them without
 * the DOM library.) Tests and test fixtures (`*.test.ts`, `testing.ts`,
 * `testing/`) are exempt.
 */
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
/** The headless layers and the packages each may import. */
const HEADLESS: Record<string, readonly string[]> = {
  'web/headless/core': [],
  'web/headless/model': [],
  'web/headless/analysis': [],
  'web/headless/export': ['fflate'],
  'web/headless/gltf': [],
  'web/headless/import': [],
  'web/headless/renderOptions': [],
  // The share server runs on Node: its platform modules and the embedded database, never the DOM.
  'server': ['better-sqlite3', 'node:crypto', 'node:fs', 'node:fs/promises', 'node:http', 'node:net', 'node:os', 'node:path'],
};

function sources(dir: string): string[] {
  const out: string[] = [];
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) {
      if (name !== 'pkg' && name !== 'testing') out.push(...sources(path));
    } else if (name.endsWith('.ts') && !name.endsWith('.test.ts') && !name.endsWith('.d.ts') && name !== 'testing.ts') {
      out.push(path);
    }
  }
  return out;
}

/** Every module specifier of `from '…'`, `import '…'` and `import('…')`. */
function specifiers(source: string): string[] {
  const found: string[] = [];
  const pattern = /(?:\bfrom\s*|\bimport\s*\(?\s*)['"]([^'"]+)['"]/g;
  for (const match of source.matchAll(pattern)) found.push(match[1]!);
  return found;
}

function layerOf(file: string): string | undefined {
  const rel = relative(root, file).split('\\').join('/');
  return Object.keys(HEADLESS).find((layer) => rel === layer || rel.startsWith(`${layer}/`));
}

const files = Object.keys(HEADLESS).flatMap((layer) => sources(join(root, layer)));

describe('headless layers', () => {
  it('finds the modules it checks', () => {
    expect(files.length).toBeGreaterThan(30);
    expect(specifiers("import a from './a';\nexport { b } from \"../b\";\nconst c = await import('c');\nimport 'd';")).toEqual(['./a', '../b', 'c', 'd']);
  });

  it.each(files.map((f) => [relative(root, f), f]))('%s imports only headless modules', (_name, file) => {
    const layer = layerOf(file)!;
    const bad: string[] = [];
    for (const spec of specifiers(readFileSync(file, 'utf8'))) {
      if (spec.startsWith('.')) {
        const target = resolve(dirname(file), spec);
        if (!layerOf(target)) bad.push(`${spec} (outside the headless layers)`);
      } else if (!HEADLESS[layer]!.includes(spec)) {
        bad.push(`${spec} (package not allowed in ${layer})`);
      }
    }
    expect(bad, `${relative(root, file)} imports`).toEqual([]);
  });

  it('every headless module loads in Node, where there is no DOM', async () => {
    expect(typeof (globalThis as { document?: unknown }).document).toBe('undefined');
    expect(typeof (globalThis as { window?: unknown }).window).toBe('undefined');
    for (const file of files) {
      await expect(import(pathToFileURL(file).href), relative(root, file)).resolves.toBeTypeOf('object');
    }
  });
});
