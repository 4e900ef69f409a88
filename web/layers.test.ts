/**
 * The rooms of the house and who may import whom (ARCHITECTURE.md, "Layers"), as a rule on
 * path prefixes:
 *
 * - `web/headless/` imports only `web/headless/` (and fflate; fzstd for the splat checks): no DOM, canvas, WebGL, three.js
 *   or Node API — the editor, the player, the render page, the CLI and the server reuse it.
 *   (tsconfig.headless.json separately type-checks it without the DOM library, and every
 *   module is loaded in Node below.)
 * - `web/browser/` may import `web/headless/`; its shared rooms (`render/`, `share/`, `ui/`)
 *   never import a program; the programs (`editor/`, `player/`, `renderPage/`) never import
 *   each other; only `main.ts`, the page entry, starts the editor or the player.
 * - `server/` and `cli/` import `web/headless/` (the CLI also starts the server), never
 *   `web/browser/`. Nothing in `web/` imports `server/` or `cli/`.
 *
 * Tests and test fixtures (`*.test.ts`, `testing.ts`, `testing/`) may use what they test
 * with (three.js in a headless test, say), but even they never import `server/` from `web/`.
 */
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, relative, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { afterAll, describe, expect, it } from 'vitest';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');

const NODE = (spec: string) => spec.startsWith('node:');
const THREE = (spec: string) => spec === 'three' || spec.startsWith('three/examples/jsm/');
const BROWSER_PACKAGES = (spec: string) => THREE(spec) || spec === 'fflate' || spec === 'mediabunny' || spec === '@sparkjsdev/spark';

interface Room {
  /** Path prefix of the room's files, from the repository root. */
  prefix: string;
  /** Path prefixes this room may import from (its own prefix is always allowed). */
  imports: readonly string[];
  /** The packages it may import. */
  packages: (spec: string, rel: string) => boolean;
}

const HEADLESS = 'web/headless/';
/** The share server runs on Node: its platform modules, the embedded database and the clients of the shared backends (PostgreSQL, S3), never the DOM. */
const SERVER_PACKAGES = ['@aws-sdk/client-s3', 'better-sqlite3', 'node:crypto', 'node:fs', 'node:fs/promises', 'node:http', 'node:net', 'node:os', 'node:path', 'pg'];
const SHARED = ['web/browser/render/', 'web/browser/share/', 'web/browser/ui/'];

/** The rooms, most specific prefix first. */
const ROOMS: readonly Room[] = [
  // fflate for the exporters' files and share links; fflate and fzstd (SPZ v4's Zstandard streams) for the splat file checks.
  { prefix: HEADLESS, imports: [], packages: (spec, rel) => (spec === 'fflate' && rel.startsWith('web/headless/export/')) || ((spec === 'fflate' || spec === 'fzstd') && rel.startsWith('web/headless/splat/')) },
  { prefix: 'web/browser/ui/', imports: [HEADLESS], packages: BROWSER_PACKAGES },
  { prefix: 'web/browser/render/', imports: [HEADLESS, 'web/browser/ui/'], packages: BROWSER_PACKAGES },
  { prefix: 'web/browser/share/', imports: [HEADLESS, 'web/browser/render/', 'web/browser/ui/'], packages: BROWSER_PACKAGES },
  { prefix: 'web/browser/editor/', imports: [HEADLESS, ...SHARED], packages: BROWSER_PACKAGES },
  { prefix: 'web/browser/player/', imports: [HEADLESS, ...SHARED], packages: BROWSER_PACKAGES },
  { prefix: 'web/browser/renderPage/', imports: [HEADLESS, ...SHARED], packages: BROWSER_PACKAGES },
  // The page entry (web/browser/main.ts) starts a program.
  { prefix: 'web/browser/', imports: [HEADLESS, 'web/browser/'], packages: BROWSER_PACKAGES },
  { prefix: 'server/', imports: [HEADLESS], packages: (spec) => SERVER_PACKAGES.includes(spec) },
  // cli/render/renderBrowser.ts serves the render page with vite and drives it with Playwright
  // (finding Chromium as the e2e tests do, scripts/chromium.mjs).
  { prefix: 'cli/', imports: [HEADLESS, 'server/', 'scripts/chromium.mjs'], packages: (spec) => NODE(spec) || spec === 'vite' || spec === '@playwright/test' },
];

/** Folders walked for sources (e2e/ and scripts/ are not rooms: they may use anything). */
const WALKED = ['web', 'server', 'cli'];

const isTestFile = (rel: string) => /\.test\.ts$/.test(rel) || /(^|\/)testing\.ts$/.test(rel) || /(^|\/)testing\//.test(rel);

/** Every `.ts` source under `dir` (not generated bindings, not declaration files). */
function sources(dir: string): string[] {
  const out: string[] = [];
  let names: string[];
  try {
    names = readdirSync(dir);
  } catch {
    return out;
  }
  for (const name of names) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) {
      if (name !== 'pkg' && name !== 'dist' && name !== 'node_modules') out.push(...sources(path));
    } else if (name.endsWith('.ts') && !name.endsWith('.d.ts')) {
      out.push(path);
    }
  }
  return out;
}

/**
 * Every module specifier of `import … from '…'` / `export … from '…'` (statements that begin a
 * line), `import '…'` and `import('…')` — not the word "import" in a message.
 */
function specifiers(source: string): string[] {
  const found: string[] = [];
  const pattern = /(?:^\s*(?:import|export)\b[^;'"]*?\bfrom\s*|^\s*import\s*|\bimport\s*\(\s*)['"]([^'"]+)['"]/gm;
  for (const match of source.matchAll(pattern)) found.push(match[1]!);
  return found;
}

const roomOf = (rel: string) => ROOMS.find((room) => rel.startsWith(room.prefix));

/** The import rules `rel` (a path from `root`) breaks, one line each. */
function fileViolations(root: string, rel: string): string[] {
  const file = join(root, rel);
  const test = isTestFile(rel);
  const room = roomOf(rel);
  if (!room) return rel === 'web/layers.test.ts' || test ? [] : [`${rel} is in no room (ARCHITECTURE.md, the map)`];
  const bad: string[] = [];
  for (const spec of specifiers(readFileSync(file, 'utf8'))) {
    const local = spec.startsWith('.') || spec.startsWith('/');
    if (!local) {
      if (!test && !room.packages(spec, rel)) bad.push(`${rel} imports the package ${spec}, not allowed in ${room.prefix}`);
      continue;
    }
    const target = relative(root, spec.startsWith('/') ? join(root, spec) : resolve(dirname(file), spec)).split('\\').join('/');
    if (rel.startsWith('web/') && (target.startsWith('server/') || target.startsWith('cli/'))) {
      bad.push(`${rel} imports ${target}: nothing in web/ imports the server or the CLI`);
    } else if (!test && !target.startsWith(room.prefix) && !room.imports.some((prefix) => target.startsWith(prefix))) {
      bad.push(`${rel} imports ${target}, outside what ${room.prefix} may import (${[room.prefix, ...room.imports].join(', ')})`);
    }
  }
  return bad;
}

/** Every broken import rule under `root`'s walked folders. */
function violations(root: string): string[] {
  const rels = WALKED.flatMap((dir) => sources(join(root, dir))).map((f) => relative(root, f).split('\\').join('/'));
  return rels.flatMap((rel) => fileViolations(root, rel));
}

describe('the rooms and their imports', () => {
  it('finds the modules it checks and reads every import form', () => {
    const rels = WALKED.flatMap((dir) => sources(join(ROOT, dir))).map((f) => relative(ROOT, f));
    for (const prefix of ['web/headless/', 'web/browser/render/', 'web/browser/editor/', 'web/browser/player/', 'web/browser/renderPage/', 'server/', 'cli/']) {
      expect(rels.filter((rel) => rel.startsWith(prefix)).length, prefix).toBeGreaterThan(0);
    }
    expect(specifiers("import a from './a';\nexport { b } from \"../b\";\nconst c = await import('c');\nimport 'd';\nimport type { E } from './e';\nimport {\n  f,\n  type G,\n} from './f';\nsay(`Cannot import \"${name}\" from \"${where}\"`);")).toEqual(['./a', '../b', 'c', 'd', './e', './f']);
  });

  it('every import in web/, server/ and cli/ follows the rules', () => {
    expect(violations(ROOT)).toEqual([]);
  });

  describe('catches a bad import (a throwaway tree on disk)', () => {
    const tmp = mkdtempSync(join(tmpdir(), 'optflowcam-layers-'));
    afterAll(() => rmSync(tmp, { recursive: true, force: true }));
    const put = (rel: string, text: string) => {
      mkdirSync(dirname(join(tmp, rel)), { recursive: true });
      writeFileSync(join(tmp, rel), text);
    };
    put('web/headless/model/good.ts', "import { x } from './other';\n");
    put('web/headless/export/zip.ts', "import { zip } from 'fflate';\n");
    put('web/headless/model/zip.ts', "import { zip } from 'fflate';\n");
    put('web/headless/model/other.ts', 'export const x = 1;\n');
    put('web/headless/export/bad.ts', "import { createRenderer } from '../../browser/render/renderer';\n");
    put('web/headless/export/three.ts', "import * as THREE from 'three';\n");
    put('web/headless/export/node.ts', "import { readFileSync } from 'node:fs';\n");
    put('web/browser/render/renderer.ts', "import * as THREE from 'three';\nimport { x } from '../../headless/model/other';\n");
    put('web/browser/player/usesEditor.ts', "import { Editor } from '../editor/editor';\n");
    put('web/browser/editor/editor.ts', "import type { ShareApi } from '../../../server/api';\n");
    put('web/browser/editor/editor.test.ts', "import { startShareServer } from '../../../server/server';\n");
    put('web/headless/export/renders.test.ts', "import * as THREE from 'three';\nimport { createRenderer } from '../../browser/render/renderer';\n");
    put('server/api.ts', "import { x } from '../web/headless/model/other';\nimport { el } from '../web/browser/ui/dom';\n");
    put('cli/main.ts', "import type { PageRenderInput } from '../web/browser/renderPage/renderPage';\nimport { startShareServer } from '../server/server';\n");
    put('web/stray.ts', 'export {};\n');

    it('names each bad import and nothing else', () => {
      expect(violations(tmp).sort()).toEqual(
        [
          'cli/main.ts imports web/browser/renderPage/renderPage, outside what cli/ may import (cli/, web/headless/, server/, scripts/chromium.mjs)',
          'server/api.ts imports web/browser/ui/dom, outside what server/ may import (server/, web/headless/)',
          'web/browser/editor/editor.test.ts imports server/server: nothing in web/ imports the server or the CLI',
          'web/browser/editor/editor.ts imports server/api: nothing in web/ imports the server or the CLI',
          'web/browser/player/usesEditor.ts imports web/browser/editor/editor, outside what web/browser/player/ may import (web/browser/player/, web/headless/, web/browser/render/, web/browser/share/, web/browser/ui/)',
          'web/headless/export/bad.ts imports web/browser/render/renderer, outside what web/headless/ may import (web/headless/)',
          'web/headless/export/node.ts imports the package node:fs, not allowed in web/headless/',
          'web/headless/export/three.ts imports the package three, not allowed in web/headless/',
          'web/headless/model/zip.ts imports the package fflate, not allowed in web/headless/',
          'web/stray.ts is in no room (ARCHITECTURE.md, the map)',
        ].sort(),
      );
    });
  });

  it('every headless and server module loads in Node, where there is no DOM', async () => {
    expect(typeof (globalThis as { document?: unknown }).document).toBe('undefined');
    expect(typeof (globalThis as { window?: unknown }).window).toBe('undefined');
    const files = [...sources(join(ROOT, 'web/headless')), ...sources(join(ROOT, 'server'))].filter((f) => !isTestFile(relative(ROOT, f)));
    expect(files.length).toBeGreaterThan(30);
    for (const file of files) {
      await expect(import(pathToFileURL(file).href), relative(ROOT, file)).resolves.toBeTypeOf('object');
    }
  });
});
