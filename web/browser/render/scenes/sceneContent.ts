/**
 * What a sample-scene builder hands to the editor.
 *
 * Conventions (ARCHITECTURE.md): right-handed, Y up, positions in the scene's
 * own units (see each scene's manifest `units`). Every mesh keeps its own
 * vertices O(1); object matrices carry the scale, so that three.js's f64
 * `modelViewMatrix` (computed on the CPU) keeps precision at any zoom.
 */
import * as THREE from 'three';
import type { ClipScene, SceneBounds } from '../clipPlanes';

export type { SceneBounds };

/**
 * A built scene. Its `bounds`, `minFeatureSize` and optional `nearestDistance`
 * (for sparse scenes whose bounding sphere says little, e.g. the solar system)
 * are what web/browser/render/clipPlanes.ts needs for the near and far planes.
 */
export interface SceneContent extends ClipScene {
  /** Add this to the editor's THREE.Scene; it holds geometry and the scene's own lights. */
  root: THREE.Object3D;
  /** Frees every geometry, material and texture below `root`. Call once, after removing `root`. */
  dispose(): void;
  /** What framing aims at (a capture's dense core, without its sky and floaters); `bounds` when absent. */
  focus?: SceneBounds;
  /**
   * The nearest point where the world-space `ray` meets the parts that are not meshes (Gaussian
   * splats, point clouds), or null; `pixelAngle` is the angular size of one pixel (radians), for
   * thresholds that scale with distance. Meshes are raycast by the caller as before.
   */
  pick?(ray: THREE.Ray, pixelAngle: number): THREE.Vector3 | null;
  /**
   * Resolves when `renderer` drawing `scene` through `camera` shows the final picture for the
   * camera's current pose (a splat sort done for exactly that pose). A frame that is read back
   * (video, Render frame) awaits it; the interactive viewport does not.
   */
  settle?(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera): Promise<void>;
  /**
   * Drawing on demand? `redraw` is called with the WebGLRenderer whose picture changed by itself
   * (a sort for one of its cameras finished): a canvas redraws only for its own renderer, so an
   * offscreen video render's sorts do not make the viewport draw.
   */
  setRedraw?(redraw: (renderer: THREE.WebGLRenderer) => void): void;
}

/** Disposes geometries, materials and the textures the materials reference, below `root`. */
export function disposeObjectTree(root: THREE.Object3D): void {
  const materials = new Set<THREE.Material>();
  const geometries = new Set<THREE.BufferGeometry>();
  root.traverse((object) => {
    const drawable = object as Partial<THREE.Mesh>;
    if (drawable.geometry instanceof THREE.BufferGeometry) geometries.add(drawable.geometry);
    const material = drawable.material;
    if (Array.isArray(material)) material.forEach((m) => materials.add(m));
    else if (material instanceof THREE.Material) materials.add(material);
  });
  for (const geometry of geometries) geometry.dispose();
  for (const material of materials) {
    for (const value of Object.values(material)) {
      if (value instanceof THREE.Texture) value.dispose();
    }
    material.dispose();
  }
}

/** Bundles a built root with its bounds; `dispose` frees everything below `root`. */
export function sceneContent(
  root: THREE.Object3D,
  bounds: SceneBounds,
  minFeatureSize: number,
  nearestDistance?: (eye: THREE.Vector3) => number,
): SceneContent {
  const content: SceneContent = { root, bounds, minFeatureSize, dispose: () => disposeObjectTree(root) };
  if (nearestDistance) content.nearestDistance = nearestDistance;
  return content;
}
