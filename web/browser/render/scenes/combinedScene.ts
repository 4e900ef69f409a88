/**
 * A scene made of several contents in one world: the scene itself (a sample or an opened
 * file) and the files added to it with Add to scene… (glTF, splats, point clouds). It is one
 * SceneContent, so picking, framing, clip planes, the frame renderer and Spark's renderers see
 * every part without knowing there are several:
 * - `root` holds each part's root (Spark finds every splat part below this one scene child);
 * - `bounds` is the smallest sphere around the parts' spheres, `focus` the one around their
 *   focus spheres (what Frame scene aims at), `minFeatureSize` the smallest part's;
 * - `pick` is the nearest of the parts' own picks (meshes are raycast below `root` by the caller);
 * - `settle` waits for every part that has one, one after the other (splat parts share the
 *   SparkRenderer of a (renderer, camera) pair, so each waits for the same sort at most once more);
 * - `nearestDistance` exists when a part has one: the least over the parts, each part without
 *   one counting the distance to its bounding sphere.
 * Parts are keyed (the editor uses the file's SHA-256); `remove` disposes the part.
 */
import * as THREE from 'three';
import type { SceneBounds, SceneContent } from './sceneContent';

/** The name of a combined scene's root. */
const COMBINED_ROOT_NAME = 'combined-scene';

export class CombinedScene implements SceneContent {
  readonly root = new THREE.Group();
  private readonly parts = new Map<string, SceneContent>();
  private redraw: ((renderer: THREE.WebGLRenderer) => void) | null = null;

  /** `base` is the scene itself (key ''); it becomes the first part. */
  constructor(readonly base: SceneContent) {
    this.root.name = COMBINED_ROOT_NAME;
    this.put('', base);
  }

  /** The keys of the added parts, in the order added (not the base). */
  get addedKeys(): string[] {
    return [...this.parts.keys()].filter((k) => k !== '');
  }

  has(key: string): boolean {
    return this.parts.has(key);
  }

  /** Adds `content` under `key` (a key already present is replaced and its content disposed). */
  add(key: string, content: SceneContent): void {
    if (key === '') throw new Error('The key "" is the base scene.');
    this.remove(key);
    this.put(key, content);
  }

  /** Removes and disposes the part `key`; false when there is none. */
  remove(key: string): boolean {
    const part = key === '' ? undefined : this.parts.get(key);
    if (!part) return false;
    this.root.remove(part.root);
    this.parts.delete(key);
    part.dispose();
    return true;
  }

  private put(key: string, content: SceneContent): void {
    this.parts.set(key, content);
    this.root.add(content.root);
    if (this.redraw) content.setRedraw?.(this.redraw);
  }

  get bounds(): SceneBounds {
    return enclosingSphere([...this.parts.values()].map((p) => p.bounds));
  }

  get focus(): SceneBounds {
    return enclosingSphere([...this.parts.values()].map((p) => p.focus ?? p.bounds));
  }

  get minFeatureSize(): number {
    return Math.min(...[...this.parts.values()].map((p) => p.minFeatureSize));
  }

  get nearestDistance(): ((eye: THREE.Vector3) => number) | undefined {
    const parts = [...this.parts.values()];
    if (!parts.some((p) => p.nearestDistance)) return undefined;
    return (eye) => Math.min(...parts.map((p) => (p.nearestDistance ? p.nearestDistance(eye) : distanceToSphere(eye, p.bounds))));
  }

  pick(ray: THREE.Ray, pixelAngle: number): THREE.Vector3 | null {
    let best: THREE.Vector3 | null = null;
    let bestDistance = Infinity;
    for (const part of this.parts.values()) {
      const hit = part.pick?.(ray, pixelAngle) ?? null;
      const d = hit ? hit.distanceTo(ray.origin) : Infinity;
      if (hit && d < bestDistance) {
        best = hit;
        bestDistance = d;
      }
    }
    return best;
  }

  async settle(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera): Promise<void> {
    for (const part of [...this.parts.values()]) await part.settle?.(renderer, scene, camera);
  }

  setRedraw(redraw: (renderer: THREE.WebGLRenderer) => void): void {
    this.redraw = redraw;
    for (const part of this.parts.values()) part.setRedraw?.(redraw);
  }

  dispose(): void {
    for (const part of this.parts.values()) {
      this.root.remove(part.root);
      part.dispose();
    }
    this.parts.clear();
  }
}

/** Distance from `eye` to the sphere's surface, or +∞ from inside (the clip planes then use the POI distance). */
function distanceToSphere(eye: THREE.Vector3, sphere: SceneBounds): number {
  const d = eye.distanceTo(new THREE.Vector3(...sphere.center)) - sphere.radius;
  return d > 0 ? d : Infinity;
}

/**
 * The smallest sphere around `spheres` when there are one or two, and a sphere around all of
 * them otherwise (grown one at a time: exact for two, within a factor of the optimum for more).
 */
export function enclosingSphere(spheres: readonly SceneBounds[]): SceneBounds {
  let [cx, cy, cz] = spheres[0]!.center;
  let r = spheres[0]!.radius;
  for (const s of spheres.slice(1)) {
    const [x, y, z] = s.center;
    const d = Math.hypot(x - cx, y - cy, z - cz);
    if (d + s.radius <= r) continue;
    if (d + r <= s.radius) {
      [cx, cy, cz, r] = [x, y, z, s.radius];
      continue;
    }
    const grown = (d + r + s.radius) / 2;
    const t = (grown - r) / d;
    [cx, cy, cz, r] = [cx + (x - cx) * t, cy + (y - cy) * t, cz + (z - cz) * t, grown];
  }
  return { center: [cx, cy, cz], radius: r };
}
