/**
 * The scene on screen as a `.glb`, for "Include scene" (web/headless/export/sceneMerge.ts merges our
 * camera into it): three.js' GLTFExporter over the scene content's root — the sample's
 * procedural meshes, materials, painted textures and lights, or the user's opened glTF as
 * three.js holds it. Overlays (paths, glyphs, gizmo) are not under that root. What glTF
 * cannot hold is left out by the exporter (custom shaders become default materials,
 * hemisphere lights are dropped) and listed in the export's warnings.
 */
import type * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { errorMessage } from '../../../headless/model/errors';

export interface SceneGlb {
  bytes: Uint8Array;
  /** What the exporter could not write, in words (deduplicated). */
  warnings: string[];
}

/**
 * One GLTFExporter console warning in words: its text without the "THREE.GLTFExporter:"
 * prefix, and the objects it passes named by type and name (`HemisphereLight "sky"`), never
 * as "[object Object]".
 */
export function exporterWarning(args: readonly unknown[]): string {
  const words = args.map((arg) => {
    if (typeof arg === 'string') return arg;
    if (typeof arg === 'object' && arg !== null && typeof (arg as { type?: unknown }).type === 'string') {
      const { type, name } = arg as { type: string; name?: unknown };
      return typeof name === 'string' && name !== '' ? `(${type} "${name}")` : `(${type})`;
    }
    return typeof arg === 'object' || typeof arg === 'function' ? '' : String(arg);
  });
  return words.filter((w) => w !== '').join(' ').replace(/^THREE\.GLTFExporter:\s*/, '');
}

/** Exports `root` (with its descendants, visible ones only) as a binary glTF. */
export async function sceneToGlb(root: THREE.Object3D): Promise<SceneGlb> {
  const warnings = new Set<string>();
  const warn = console.warn;
  // GLTFExporter reports what it drops through console.warn; collect it for the user.
  console.warn = (...args: unknown[]) => void warnings.add(exporterWarning(args));
  try {
    const result = await new GLTFExporter().parseAsync(root, { binary: true, onlyVisible: true });
    if (!(result instanceof ArrayBuffer)) throw new Error('the exporter returned JSON instead of a .glb');
    return { bytes: new Uint8Array(result), warnings: [...warnings] };
  } catch (error) {
    throw new Error(`the scene could not be written as glTF (${errorMessage(error)})`);
  } finally {
    console.warn = warn;
  }
}
