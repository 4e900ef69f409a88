import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { CombinedScene, enclosingSphere } from './combinedScene';
import type { SceneContent } from './sceneContent';

/** A part with a bounding sphere, an optional pick at `hitAt` along the ray, and a dispose counter. */
function part(center: [number, number, number], radius: number, options: { hitAt?: number; minFeature?: number; nearest?: number; settle?: string[] } = {}) {
  const state = { disposed: 0 };
  const content: SceneContent = { root: new THREE.Group(), bounds: { center, radius }, minFeatureSize: options.minFeature ?? 1e-3, dispose: () => state.disposed++ };
  if (options.hitAt !== undefined) content.pick = (ray) => ray.at(options.hitAt!, new THREE.Vector3());
  if (options.nearest !== undefined) content.nearestDistance = () => options.nearest!;
  if (options.settle) content.settle = async () => void options.settle!.push(center.join());
  return { content, state };
}

describe('enclosingSphere', () => {
  it('is exact for two spheres, and keeps a sphere that already holds the other', () => {
    expect(enclosingSphere([{ center: [0, 0, 0], radius: 1 }, { center: [4, 0, 0], radius: 1 }])).toEqual({ center: [2, 0, 0], radius: 3 });
    expect(enclosingSphere([{ center: [0, 0, 0], radius: 5 }, { center: [1, 0, 0], radius: 1 }])).toEqual({ center: [0, 0, 0], radius: 5 });
    expect(enclosingSphere([{ center: [1, 0, 0], radius: 1 }, { center: [0, 0, 0], radius: 5 }])).toEqual({ center: [0, 0, 0], radius: 5 });
  });

  it('holds every sphere of a longer list', () => {
    const spheres = [{ center: [0, 0, 0] as [number, number, number], radius: 1 }, { center: [10, 0, 0] as [number, number, number], radius: 2 }, { center: [0, 1e7, 0] as [number, number, number], radius: 0.5 }, { center: [-3, -3, 8] as [number, number, number], radius: 4 }];
    const all = enclosingSphere(spheres);
    for (const s of spheres) {
      const d = Math.hypot(s.center[0] - all.center[0], s.center[1] - all.center[1], s.center[2] - all.center[2]);
      expect(d + s.radius, `sphere at ${s.center.join(', ')}`).toBeLessThanOrEqual(all.radius * (1 + 1e-12));
    }
  });
});

describe('CombinedScene', () => {
  it('bounds, focus and the smallest feature cover every part; removing a part disposes it and shrinks them', () => {
    const base = part([0, 0, 0], 1, { minFeature: 1e-5 });
    const added = part([4, 0, 0], 1, { minFeature: 1e-2 });
    const scene = new CombinedScene(base.content);
    scene.add('b', added.content);
    expect(scene.bounds).toEqual({ center: [2, 0, 0], radius: 3 });
    expect(scene.focus).toEqual({ center: [2, 0, 0], radius: 3 });
    expect(scene.minFeatureSize).toBe(1e-5);
    expect(scene.addedKeys).toEqual(['b']);
    expect(scene.root.children).toEqual([base.content.root, added.content.root]);
    expect(scene.remove('b')).toBe(true);
    expect(added.state.disposed).toBe(1);
    expect(scene.remove('')).toBe(false);
    expect(scene.bounds).toEqual({ center: [0, 0, 0], radius: 1 });
    scene.dispose();
    expect(base.state.disposed).toBe(1);
  });

  it('picks the nearest hit among the parts', () => {
    const scene = new CombinedScene(part([0, 0, 0], 1, { hitAt: 5 }).content);
    const ray = new THREE.Ray(new THREE.Vector3(0, 0, 10), new THREE.Vector3(0, 0, -1));
    expect(scene.pick(ray, 1e-3)?.z).toBe(5);
    scene.add('near', part([0, 0, 6], 1, { hitAt: 3 }).content);
    scene.add('miss', part([9, 9, 9], 1).content);
    expect(scene.pick(ray, 1e-3)?.z).toBe(7);
  });

  it('settles every part that can, in order, and has a nearest distance only when a part has one', async () => {
    const order: string[] = [];
    const scene = new CombinedScene(part([0, 0, 0], 1, { settle: order }).content);
    scene.add('points', part([5, 0, 0], 1).content);
    expect(scene.nearestDistance).toBeUndefined();
    scene.add('splat', part([0, 9, 0], 1, { settle: order, nearest: 0.25 }).content);
    await scene.settle(null as unknown as THREE.WebGLRenderer, new THREE.Scene(), new THREE.PerspectiveCamera());
    expect(order).toEqual(['0,0,0', '0,9,0']);
    // From (5, 3, 0): the points part's sphere is 2 away, the splat part says 0.25.
    expect(scene.nearestDistance!(new THREE.Vector3(5, 3, 0))).toBe(0.25);
    // When the part that has a nearest distance says more, the other part's sphere distance counts.
    const far = new CombinedScene(part([0, 0, 0], 1, { nearest: 100 }).content);
    far.add('points', part([5, 0, 0], 1).content);
    expect(far.nearestDistance!(new THREE.Vector3(5, 3, 0))).toBe(2);
  });
});
