/**
 * The decoders inside the three package that the editor serves itself (never from a CDN): the
 * build plugin (scripts/vite-three-decoders.ts) serves them in development and copies them into
 * the build under `DECODER_URL_PATH`; web/browser/render/sceneLoading/gltfDecoders.ts points DRACOLoader and
 * KTX2Loader there. (The meshopt decoder is an ES module and is bundled like any other import.)
 */

/** Where the files appear, below the site's base URL. */
export const DECODER_URL_PATH = 'three-decoders/';

/** Each served file: its URL below DECODER_URL_PATH and its path inside the three package. */
export const DECODER_FILES: readonly { url: string; packagePath: string }[] = [
  // The glTF-only Draco build: smaller, and all that KHR_draco_mesh_compression needs.
  { url: 'draco/draco_wasm_wrapper.js', packagePath: 'examples/jsm/libs/draco/gltf/draco_wasm_wrapper.js' },
  { url: 'draco/draco_decoder.wasm', packagePath: 'examples/jsm/libs/draco/gltf/draco_decoder.wasm' },
  { url: 'basis/basis_transcoder.js', packagePath: 'examples/jsm/libs/basis/basis_transcoder.js' },
  { url: 'basis/basis_transcoder.wasm', packagePath: 'examples/jsm/libs/basis/basis_transcoder.wasm' },
];

/**
 * KTX2Loader's transcoder worker as a script of this site (built by the plugin from the same
 * parts KTX2Loader joins into a blob: worker). The Basis transcoder's embind glue generates
 * functions at run time (`new Function`), which the page's policy forbids and a blob: worker
 * inherits; a worker loaded from a URL of the site runs under the policy of its own response
 * instead, which the plugin sets to allow exactly that and no network (KTX2_WORKER_POLICY).
 */
export const KTX2_WORKER_URL = 'basis/ktx2_worker.js';

/** The Content-Security-Policy header for KTX2_WORKER_URL: run-time code and wasm, nothing loaded. */
export const KTX2_WORKER_POLICY = "default-src 'none'; script-src 'unsafe-eval' 'wasm-unsafe-eval'";
