/** Picking through the k-d tree against a brute-force loop over every point, on random clouds. */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { buildPointCloud, PICK_RADIUS_PX } from './pointCloudObject';
import { buildPointTree, LEAF_POINTS, pickInCone } from './pointIndex';

function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** The point nearest along the ray within the cone, by looking at every point. */
function bruteForce(positions: Float64Array, ray: THREE.Ray, halfAngle: number): number {
  let best = -1;
  let bestT = Infinity;
  const tan2 = Math.tan(halfAngle) ** 2;
  for (let i = 0; i < positions.length / 3; i++) {
    const v = new THREE.Vector3(positions[3 * i]!, positions[3 * i + 1]!, positions[3 * i + 2]!).sub(ray.origin);
    const t = v.dot(ray.direction);
    if (t <= 0) continue;
    if (v.lengthSq() - t * t <= tan2 * t * t && t < bestT) {
      best = i;
      bestT = t;
    }
  }
  return best;
}

/** Clouds of three shapes: a uniform box, a thin noisy plane (a scan), clusters with duplicates; offset far from the origin. */
function cloud(kind: number, n: number, rand: () => number, offset: number): Float64Array {
  const p = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    let x = rand() * 2 - 1;
    let y = rand() * 2 - 1;
    let z = rand() * 2 - 1;
    if (kind === 1) y *= 0.001;
    if (kind === 2) {
      const c = Math.floor(rand() * 5);
      x = c * 0.3 + (i % 7 === 0 ? 0 : x * 0.01);
      y = c * -0.2 + (i % 7 === 0 ? 0 : y * 0.01);
      z = i % 7 === 0 ? 0 : z * 0.01;
    }
    p.set([x + offset, y + offset, z], 3 * i);
  }
  return p;
}

describe('pickInCone', () => {
  it('finds the same point as brute force on random clouds and rays (hits and misses)', () => {
    const rand = random(7);
    let hits = 0;
    let misses = 0;
    for (let trial = 0; trial < 60; trial++) {
      const n = [50, 1000, 20000][trial % 3]!;
      const offset = trial % 2 === 0 ? 0 : 1e7;
      const positions = cloud(trial % 3, n, rand, offset);
      const copy = positions.slice();
      const tree = buildPointTree(copy, n);
      for (let r = 0; r < 20; r++) {
        const origin = new THREE.Vector3(offset + (rand() - 0.5) * 6, offset + (rand() - 0.5) * 6, (rand() - 0.5) * 6);
        // Aim at a random point (so rays often hit) or anywhere.
        const k = Math.floor(rand() * n);
        const target = r % 2 === 0 ? new THREE.Vector3(copy[3 * k], copy[3 * k + 1], copy[3 * k + 2]) : new THREE.Vector3(offset, offset, 0);
        const ray = new THREE.Ray(origin, target.sub(origin).normalize());
        const angle = [1e-4, 3e-3, 0.05][r % 3]!;
        const got = pickInCone(tree, { ox: origin.x, oy: origin.y, oz: origin.z, dx: ray.direction.x, dy: ray.direction.y, dz: ray.direction.z }, angle, (i, out) => out.set(copy.subarray(3 * i, 3 * i + 3)));
        const want = bruteForce(copy, ray, angle);
        if (want < 0) {
          expect(got, `trial ${trial} ray ${r}: brute force found nothing`).toBe(-1);
          misses++;
        } else {
          // Equal t means equal distance along the ray (ties among duplicates may pick either).
          const tOf = (i: number) => new THREE.Vector3(copy[3 * i], copy[3 * i + 1], copy[3 * i + 2]).sub(origin).dot(ray.direction);
          expect(got, `trial ${trial} ray ${r}: brute force found point ${want}`).toBeGreaterThanOrEqual(0);
          expect(tOf(got)).toBe(tOf(want));
          hits++;
        }
      }
    }
    expect(hits).toBeGreaterThan(300);
    expect(misses).toBeGreaterThan(50);
  });

  it('keeps every point exactly once, each leaf within its box and at most LEAF_POINTS unless all coincide', () => {
    const rand = random(3);
    const n = 10000;
    const positions = cloud(2, n, rand, 0);
    const sorted = (a: Float64Array) => Array.from({ length: n }, (_, i) => a.subarray(3 * i, 3 * i + 3).join(',')).sort();
    const before = sorted(positions);
    const tree = buildPointTree(positions, n);
    expect(sorted(positions)).toEqual(before);
    for (let id = 0; id < tree.nodeCount; id++) {
      const [start, end] = [tree.ranges[2 * id]!, tree.ranges[2 * id + 1]!];
      let outside = 0;
      for (let i = start; i < end; i++) {
        for (let c = 0; c < 3; c++) {
          const v = positions[3 * i + c]!;
          if (v < tree.boxes[6 * id + c]! || v > tree.boxes[6 * id + 3 + c]!) outside++;
        }
      }
      expect(outside, `node ${id}: coordinates outside its box`).toBe(0);
      const leaf = tree.left[id]! < 0;
      const flat = [0, 1, 2].every((c) => tree.boxes[6 * id + c] === tree.boxes[6 * id + 3 + c]);
      if (leaf && !flat) expect(end - start).toBeLessThanOrEqual(LEAF_POINTS);
    }
  });
});

describe('PointCloud.pick', () => {
  it('hits a point within PICK_RADIUS_PX pixels of the ray and misses one just beyond, 1e7 from the origin', () => {
    const positions = new Float64Array([1e7, 0, 0, 1e7 + 1, 0, 0, 1e7, 50, 0]);
    const cloud = buildPointCloud({ positions: positions.slice(), colors: null, count: 3 }, 'three points');
    const eye = new THREE.Vector3(1e7, 0, 100);
    const pixel = 1e-3; // radians per pixel
    const towards = (x: number, y: number) => new THREE.Ray(eye, new THREE.Vector3(x, y, 0).sub(eye).normalize());
    // The ray passes (PICK_RADIUS_PX − 0.5) pixels beside the first point.
    const inside = 100 * Math.tan((PICK_RADIUS_PX - 0.5) * pixel);
    expect(cloud.pick(towards(1e7, inside), pixel)?.toArray()).toEqual([1e7, 0, 0]);
    const outside = 100 * Math.tan((PICK_RADIUS_PX + 0.5) * pixel);
    expect(cloud.pick(towards(1e7, outside), pixel)).toBeNull();
    expect(cloud.pick(towards(1e7 + 1, 0), pixel)?.toArray()).toEqual([1e7 + 1, 0, 0]);
    cloud.dispose();
  });

  it('prefers the nearer of two points on the ray', () => {
    const positions = new Float64Array([0, 0, -10, 0, 0, -5, 0, 0, 3]);
    const cloud = buildPointCloud({ positions, colors: null, count: 3 }, 'line');
    expect(cloud.pick(new THREE.Ray(new THREE.Vector3(0, 0, 0), new THREE.Vector3(0, 0, -1)), 1e-3)?.toArray()).toEqual([0, 0, -5]);
    cloud.dispose();
  });
});
