/**
 * The scene on screen as a `.glb`, for "Include scene" (web/headless/export/sceneMerge.ts merges our
 * camera into it): three.js' GLTFExporter over the scene content's root — the sample's
 * procedural meshes, materials, painted textures and lights, or the user's opened glTF as
 * three.js holds it. Overlays (paths, glyphs, gizmo) are not under that root. Lights are
 * aimed as on screen and a hemisphere light becomes its nearest glTF equivalent (gltfLights.ts,
 * said in the warnings); what else glTF cannot hold is left out by the exporter (custom
 * shaders become default materials) and listed in the export's warnings.
 */
import type * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
import { errorMessage } from '../../../headless/model/errors';
import { hemisphereLightNames, prepareLightsForGltf } from './gltfLights';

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
  const warnings = new Set<string>(
    hemisphereLightNames(root).map((name) => `The hemisphere light "${name}" is written as two directional lights (its sky colour from above, its ground colour from below), glTF's nearest equivalent.`),
  );
  const warn = console.warn;
  // GLTFExporter reports what it drops through console.warn; collect it for the user. The
  // hemisphere lights it refuses are already said above, with their stand-ins.
  console.warn = (...args: unknown[]) => {
    if (!args.some((a) => (a as THREE.HemisphereLight | null)?.isHemisphereLight === true)) warnings.add(exporterWarning(args));
  };
  const restoreLights = prepareLightsForGltf(root);
  try {
    const result = await new GLTFExporter().parseAsync(root, { binary: true, onlyVisible: true });
    if (!(result instanceof ArrayBuffer)) throw new Error('the exporter returned JSON instead of a .glb');
    return { bytes: new Uint8Array(result), warnings: [...warnings] };
  } catch (error) {
    throw new Error(`the scene could not be written as glTF (${errorMessage(error)})`);
  } finally {
    restoreLights();
    console.warn = warn;
  }
}
