/**
 * A vite plugin that serves three.js's Draco decoder and Basis (KTX2) transcoder from
 * node_modules/three in development and copies them into the build, so glTF files that need them
 * open with no request leaving the site (no CDN) and no copies in the repository. The file list
 * is web/headless/gltf/decoderFiles.ts. It also writes KTX2Loader's transcoder worker as a script of the
 * site (see KTX2_WORKER_URL there for why), served with its own narrow Content-Security-Policy.
 *
 * DRACOLoader and KTX2Loader name default decoder files with `new URL('../libs/…',
 * import.meta.url)`, which the build would copy a second time (1.9 MB, unused: the editor sets
 * the paths); the plugin points those defaults at the served copies instead, and fails the
 * build if a decoder file is bundled anywhere else.
 */
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Plugin } from 'vite';
import { DECODER_FILES, DECODER_URL_PATH, KTX2_WORKER_POLICY, KTX2_WORKER_URL } from '../web/headless/gltf/decoderFiles';

const require = createRequire(import.meta.url);
const MIME: Record<string, string> = { '.js': 'text/javascript; charset=utf-8', '.wasm': 'application/wasm' };

// Resolved through three's package exports (`./examples/jsm/*`), wherever npm put the package.
const read = (packagePath: string) => readFileSync(require.resolve(`three/${packagePath}`));

/** The worker body KTX2Loader.init() builds (three 0.187): its constants, the transcoder, its BasisWorker function's body. */
async function ktx2WorkerSource(): Promise<string> {
  const { KTX2Loader } = await import('three/examples/jsm/loaders/KTX2Loader.js');
  const loader = KTX2Loader as unknown as Record<'EngineFormat' | 'EngineType' | 'TranscoderFormat' | 'BasisFormat', object> & { BasisWorker: () => void };
  const fn = loader.BasisWorker.toString();
  return [
    '/* constants */',
    `let _EngineFormat = ${JSON.stringify(loader.EngineFormat)}`,
    `let _EngineType = ${JSON.stringify(loader.EngineType)}`,
    `let _TranscoderFormat = ${JSON.stringify(loader.TranscoderFormat)}`,
    `let _BasisFormat = ${JSON.stringify(loader.BasisFormat)}`,
    '/* basis_transcoder.js */',
    read('examples/jsm/libs/basis/basis_transcoder.js').toString('utf8'),
    '/* worker */',
    fn.substring(fn.indexOf('{') + 1, fn.lastIndexOf('}')),
  ].join('\n');
}

const LOADER_FILE = /[\\/]three[\\/]examples[\\/]jsm[\\/]loaders[\\/](DRACOLoader|KTX2Loader)\.js$/;
const DEFAULT_URL = /new URL\(\s*'\.\.\/libs\/(draco|basis)\/(?:gltf\/)?([\w.]+)',\s*import\.meta\.url\s*\)\.toString\(\)/g;

export function threeDecoders(): Plugin {
  let base = '/';
  return {
    name: 'optflowcam-three-decoders',
    configResolved(config) {
      base = config.base;
    },
    transform(code, id) {
      if (!LOADER_FILE.test(id)) return null;
      // A default with no served counterpart (Draco's pure-JS fallback, which the page's policy would not need) becomes ''.
      return code.replace(DEFAULT_URL, (_m, dir: string, file: string) => {
        const served = DECODER_FILES.find((f) => f.url === `${dir}/${file}`);
        return JSON.stringify(served ? `${base}${DECODER_URL_PATH}${served.url}` : '');
      });
    },
    configureServer(server) {
      const prefix = `${base}${DECODER_URL_PATH}`;
      const byUrl = new Map(DECODER_FILES.map((f) => [`${prefix}${f.url}`, f.packagePath]));
      let worker: Promise<string> | null = null;
      server.middlewares.use((req, res, next) => {
        const path = req.url?.split('?')[0] ?? '';
        const packagePath = byUrl.get(path);
        const isWorker = path === `${prefix}${KTX2_WORKER_URL}`;
        if (!packagePath && !isWorker) return next();
        res.setHeader('Content-Type', MIME[path.slice(path.lastIndexOf('.'))] ?? 'application/octet-stream');
        res.setHeader('Cache-Control', 'no-cache');
        if (!isWorker) return res.end(read(packagePath!));
        res.setHeader('Content-Security-Policy', KTX2_WORKER_POLICY);
        (worker ??= ktx2WorkerSource()).then((source) => res.end(source), next);
      });
    },
    configurePreviewServer(server) {
      // `vite preview` serves the build: give the worker its policy there too.
      const workerPath = `${base}${DECODER_URL_PATH}${KTX2_WORKER_URL}`;
      server.middlewares.use((req, res, next) => {
        if (req.url?.split('?')[0] === workerPath) res.setHeader('Content-Security-Policy', KTX2_WORKER_POLICY);
        next();
      });
    },
    async generateBundle(_options, bundle) {
      const strays = Object.keys(bundle).filter((name) => !name.startsWith(DECODER_URL_PATH) && /(draco_|basis_transcoder)/.test(name));
      if (strays.length > 0) this.error(`three's decoders were bundled outside ${DECODER_URL_PATH}: ${strays.join(', ')} (did DRACOLoader/KTX2Loader change how they name their files?)`);
      for (const file of DECODER_FILES) this.emitFile({ type: 'asset', fileName: `${DECODER_URL_PATH}${file.url}`, source: read(file.packagePath) });
      this.emitFile({ type: 'asset', fileName: `${DECODER_URL_PATH}${KTX2_WORKER_URL}`, source: await ktx2WorkerSource() });
    },
  };
}
