import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { SAMPLE_STRIDE } from '../../../headless/core/layout';
import { findEyeCollisions } from './collisions';

/** Samples along a straight eye path from `a` to `b` over 10 s (only time and eye are used). */
function straight(a: [number, number, number], b: [number, number, number], n = 101): Float64Array {
  const out = new Float64Array(n * SAMPLE_STRIDE);
  for (let i = 0; i < n; i++) {
    const u = i / (n - 1);
    out.set([10 * u, a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u, a[2] + (b[2] - a[2]) * u], i * SAMPLE_STRIDE);
  }
  return out;
}

function sceneWithBox(): THREE.Group {
  const root = new THREE.Group();
  const box = new THREE.Mesh(new THREE.BoxGeometry(2, 2, 2), new THREE.MeshBasicMaterial());
  box.position.set(5, 0, 0);
  root.add(box);
  return root;
}

describe('findEyeCollisions', () => {
  it('finds the interval where the eye passes through a box', () => {
    const hits = findEyeCollisions(straight([0, 0, 0], [10, 0, 0]), sceneWithBox());
    expect(hits).toHaveLength(1);
    // The box spans x ∈ [4, 6]: entered between 3.9 and 4.0 s, left between 6.0 and 6.1 s.
    expect(hits[0]!.start).toBeCloseTo(3.9, 9);
    expect(hits[0]!.end).toBeCloseTo(6.1, 9);
    expect(hits[0]!.point[0]).toBeCloseTo(4, 9);
  });

  it('reports nothing for a path that passes beside the box', () => {
    expect(findEyeCollisions(straight([0, 3, 0], [10, 3, 0]), sceneWithBox())).toEqual([]);
  });

  it('ignores hidden meshes', () => {
    const root = sceneWithBox();
    root.children[0]!.visible = false;
    expect(findEyeCollisions(straight([0, 0, 0], [10, 0, 0]), root)).toEqual([]);
  });

  it('ignores sprites and points (markers, not surfaces)', () => {
    const root = new THREE.Group();
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial());
    sprite.position.set(5, 0, 0);
    sprite.scale.setScalar(3);
    const points = new THREE.Points(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(5, 0, 0)]));
    root.add(sprite, points);
    expect(findEyeCollisions(straight([0, 0, 0], [10, 0, 0]), root)).toEqual([]);
  });

  it('works far from the origin and at tiny scales', () => {
    for (const scale of [1e-9, 1e12]) {
      const root = sceneWithBox();
      root.scale.setScalar(scale);
      const hits = findEyeCollisions(straight([0, 0, 0], [10 * scale, 0, 0]), root);
      expect(hits, `scale ${scale}`).toHaveLength(1);
      expect(hits[0]!.point[0] / scale).toBeCloseTo(4, 6);
    }
  });
});
