import { defineConfig } from 'vite';
import { threeDecoders } from './scripts/vite-three-decoders';

// The repo root is the vite root: index.html is the editor, public/ (sample
// scenes) is served at /. The wasm core is built into web/headless/core/pkg/ by
// scripts/build-core.mjs before vite starts.
export default defineConfig({
  root: '.',
  publicDir: 'public',
  // three.js's Draco and Basis decoders, served from node_modules (never a CDN) and copied into the build.
  plugins: [threeDecoders()],
  // OPTFLOWCAM_E2E=1 (set by playwright.config.ts): no file watching and no
  // hot reload, so an edit elsewhere in the tree never reloads a page mid-test.
  server: process.env.OPTFLOWCAM_E2E
    ? { host: '127.0.0.1', port: 5173, strictPort: true, hmr: false, watch: null }
    : { host: '127.0.0.1', port: 5173, strictPort: true },
  preview: { host: '127.0.0.1', port: 5173, strictPort: true },
  build: { outDir: 'dist', target: 'es2022', sourcemap: true },
  // Pre-bundle every dependency up front, so the first page load never
  // triggers vite's "new dependencies found, reloading" (which would reset a
  // user's first seconds and make e2e tests flaky).
  optimizeDeps: {
    entries: ['index.html', 'web/browser/renderPage/index.html'],
    include: [
      'three',
      'three/examples/jsm/controls/TransformControls.js',
      'three/examples/jsm/geometries/TeapotGeometry.js',
      'three/examples/jsm/loaders/GLTFLoader.js',
      'three/examples/jsm/exporters/GLTFExporter.js',
      // Imported on demand when a glTF file needs them (web/browser/render/sceneLoading/gltfDecoders.ts).
      'three/examples/jsm/loaders/DRACOLoader.js',
      'three/examples/jsm/loaders/KTX2Loader.js',
      'three/examples/jsm/libs/meshopt_decoder.module.js',
      'fflate',
      'mediabunny',
    ],
  },
});
