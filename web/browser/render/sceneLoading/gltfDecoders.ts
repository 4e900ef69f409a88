/**
 * The decoders compressed glTF needs — Draco (KHR_draco_mesh_compression), meshopt
 * (EXT/KHR_meshopt_compression) and Basis Universal for KTX2 textures (KHR_texture_basisu) —
 * imported only when a file uses them (the pre-flight plan says which) and fetched from this
 * site only (web/headless/gltf/decoderFiles.ts; served by scripts/vite-three-decoders.ts). Draco and
 * Basis run WebAssembly in workers made from blob: URLs; meshopt runs its wasm on the page.
 */
import type * as THREE from 'three';
import type { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { errorMessage } from '../../../headless/model/errors';
import { DECODER_FILES, DECODER_URL_PATH, KTX2_WORKER_URL } from '../../../headless/gltf/decoderFiles';
import type { GltfDecoder } from '../../../headless/gltf/extensions';

const DECODER_BASE = `${import.meta.env.BASE_URL ?? '/'}${DECODER_URL_PATH}`;
const decoderUrl = (file: string) => `${DECODER_BASE}${file}`;
const DECODER_URLS = new Set(DECODER_FILES.map((f) => decoderUrl(f.url)));

/** Decoder workers per file: the machine's cores, at most 4 (DRACOLoader's default). */
const WORKER_LIMIT = Math.max(1, Math.min(4, globalThis.navigator?.hardwareConcurrency ?? 2));

/** True for the decoder files this site serves (the only URLs besides data:/blob: a scene load may fetch). */
export function isDecoderUrl(url: string): boolean {
  return DECODER_URLS.has(url);
}

export interface AttachedDecoders {
  /** Ends the decoder workers (after parsing; the decoded scene keeps its data). */
  dispose(): void;
}

const NAMES: Record<GltfDecoder, string> = { draco: 'Draco mesh decoder', meshopt: 'meshopt decoder', ktx2: 'KTX2 (Basis Universal) texture transcoder' };

async function loading<T>(decoder: GltfDecoder, load: () => Promise<T>): Promise<T> {
  try {
    return await load();
  } catch (error) {
    throw new Error(`The ${NAMES[decoder]} could not be loaded (${errorMessage(error)}).`);
  }
}

/**
 * Gives `loader` the decoders in `needed`, each loading its files through `manager` (the
 * resource gate of this open). Resolves once every decoder is ready, so a missing decoder is
 * reported as such rather than as a broken file.
 */
export async function attachDecoders(loader: GLTFLoader, needed: ReadonlySet<GltfDecoder>, manager: THREE.LoadingManager, renderer: THREE.WebGLRenderer): Promise<AttachedDecoders> {
  const disposers: (() => void)[] = [];
  const dispose = () => disposers.forEach((d) => d());
  try {
    if (needed.has('draco')) {
      const draco = await loading('draco', async () => {
        const { DRACOLoader } = await import('three/examples/jsm/loaders/DRACOLoader.js');
        const instance = new DRACOLoader(manager).setDecoderPath(decoderUrl('draco/')).setWorkerLimit(WORKER_LIMIT);
        disposers.push(() => instance.dispose());
        // Load the decoder now, so a failure is reported as the decoder's (DRACOLoader's
        // public preload() returns no promise; its _initDecoder() does, where it exists).
        const init = (instance as unknown as { _initDecoder?: () => Promise<void> })._initDecoder;
        await (init ? init.call(instance) : instance.preload());
        return instance;
      });
      loader.setDRACOLoader(draco);
    }
    if (needed.has('meshopt')) {
      const decoder = await loading('meshopt', async () => {
        const { MeshoptDecoder } = await import('three/examples/jsm/libs/meshopt_decoder.module.js');
        await MeshoptDecoder.ready;
        return MeshoptDecoder;
      });
      loader.setMeshoptDecoder(decoder);
    }
    if (needed.has('ktx2')) {
      const ktx2 = await loading('ktx2', async () => {
        const { KTX2Loader } = await import('three/examples/jsm/loaders/KTX2Loader.js');
        const instance = new KTX2Loader(manager).setTranscoderPath(decoderUrl('basis/')).setWorkerLimit(WORKER_LIMIT).detectSupport(renderer);
        disposers.push(() => instance.dispose());
        await instance.init();
        // Run the transcoder from this site's copy of the worker, not the blob: worker init()
        // built (web/headless/gltf/decoderFiles.ts, KTX2_WORKER_URL, says why); workers start on first use.
        const internals = instance as unknown as { workerSourceURL: string };
        URL.revokeObjectURL(internals.workerSourceURL);
        internals.workerSourceURL = new URL(decoderUrl(KTX2_WORKER_URL), location.href).href;
        return instance;
      });
      loader.setKTX2Loader(ktx2);
    }
  } catch (error) {
    dispose();
    throw error;
  }
  return { dispose };
}
