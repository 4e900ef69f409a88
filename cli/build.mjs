// Bundles a command's entry (cli/<command>/main.ts and the TypeScript it imports from web/ and
// server/) into cli/dist/<command>.mjs with vite's SSR build: node_modules dependencies (fflate, …) stay
// external imports. Next to the bundle, <name>.inputs.json lists every source file the
// bundler read (rollup's own module list), so staleness is decided from what the bundle
// really contains, never from a hand-kept folder list.
import { build } from 'vite';
import { existsSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { dirname, isAbsolute, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '..');
export const OUT_DIR = resolve(ROOT, 'cli/dist');

/** The commands (`node cli/run.mjs <command>`, one npm script each) and what each one is. */
export const COMMANDS = Object.freeze({ export: 'exporter', import: 'importer', render: "renderer's command line", serve: 'share server' });

/** The entry module of `command`'s bundle. */
export const entryOf = (command) => `cli/${command}/main.ts`;

/** Paths of bundle `name` in `outDir`: the bundle and its list of inputs. */
export function bundlePaths(name, outDir = OUT_DIR) {
  return { bundle: resolve(outDir, `${name}.mjs`), inputs: resolve(outDir, `${name}.inputs.json`) };
}

/** Builds the bundle of command `name` (a key of COMMANDS) into `outDir` and records its inputs. */
export async function buildCli(name, outDir = OUT_DIR) {
  if (!Object.hasOwn(COMMANDS, name)) throw new Error(`unknown command "${name}"`);
  const entry = entryOf(name);
  const inputs = new Set();
  await build({
    configFile: false,
    root: ROOT,
    logLevel: 'warn',
    publicDir: false,
    plugins: [
      {
        name: 'record-inputs',
        generateBundle(_options, output) {
          for (const chunk of Object.values(output)) {
            if (chunk.type === 'chunk') for (const id of chunk.moduleIds) inputs.add(id);
          }
        },
      },
    ],
    build: {
      ssr: resolve(ROOT, entry),
      outDir,
      emptyOutDir: false,
      target: 'node20',
      minify: false,
      rollupOptions: { output: { format: 'es', entryFileNames: `${name}.mjs` } },
    },
  });
  // Real files only (rollup also lists virtual helper modules, whose ids start with \0).
  const files = [...inputs].filter((id) => isAbsolute(id) && existsSync(id)).map((id) => relative(ROOT, id)).sort();
  writeFileSync(bundlePaths(name, outDir).inputs, `${JSON.stringify({ entry, files }, null, 2)}\n`);
}

/**
 * Why bundle `name` in `outDir` must be rebuilt, or null when it is current: it is
 * missing, its list of inputs is missing or unreadable, or an input is newer than the
 * bundle or gone.
 */
export function staleReason(name, outDir = OUT_DIR) {
  const { bundle, inputs } = bundlePaths(name, outDir);
  if (!existsSync(bundle)) return 'not built yet';
  let files;
  try {
    files = JSON.parse(readFileSync(inputs, 'utf8')).files;
  } catch {
    return 'its list of inputs is missing';
  }
  if (!Array.isArray(files) || files.length === 0) return 'its list of inputs is empty';
  const built = statSync(bundle).mtimeMs;
  for (const file of files) {
    const path = resolve(ROOT, file);
    if (!existsSync(path)) return `${file} is gone`;
    if (statSync(path).mtimeMs > built) return `${file} changed`;
  }
  return null;
}

/** Rebuilds bundle `name` when stale; returns the bundle's path. */
export async function ensureCli(name, outDir = OUT_DIR) {
  if (staleReason(name, outDir) !== null) await buildCli(name, outDir);
  return bundlePaths(name, outDir).bundle;
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  for (const name of Object.keys(COMMANDS)) await buildCli(name);
}
