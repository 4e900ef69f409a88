import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { CameraRelativePath, REANCHOR_FRACTION } from './cameraRelativePath';

function cameraAt(x: number, y: number, z: number): THREE.PerspectiveCamera {
  const camera = new THREE.PerspectiveCamera(50, 1, 1, 1e20);
  camera.position.set(x, y, z);
  camera.updateMatrixWorld();
  return camera;
}

/** Largest |float32 vertex − exact (p − anchor)| over the path, and each point's distance to `eye`. */
function worstRelativeError(path: CameraRelativePath, points: Float64Array, eye: THREE.Vector3): number {
  const rel = path.relativeVertices();
  const anchor = path.anchor;
  let worst = 0;
  for (let i = 0; i < points.length; i += 3) {
    const [px, py, pz] = [points[i]!, points[i + 1]!, points[i + 2]!];
    const exact = [px - anchor.x, py - anchor.y, pz - anchor.z] as const;
    const distance = Math.hypot(px - eye.x, py - eye.y, pz - eye.z);
    const error = Math.hypot(rel[i]! - exact[0], rel[i + 1]! - exact[1], rel[i + 2]! - exact[2]);
    worst = Math.max(worst, error / distance);
  }
  return worst;
}

describe('CameraRelativePath', () => {
  it('renders points at 1e17 m with 1e3 m spacing exact to float32 relative to the camera distance', () => {
    const points = new Float64Array(300);
    for (let i = 0; i < 100; i++) points.set([1e17 + i * 1e3, 2e3 * Math.sin(i * 0.1), -5e2 * i], 3 * i);
    const path = new CameraRelativePath();
    path.setPositions(points);
    const camera = cameraAt(1e17 + 5e4, 1e4, 0);
    path.update(camera);
    const eye = camera.position.clone();
    expect(worstRelativeError(path, points, eye)).toBeLessThan(2 ** -24 * (1 + REANCHOR_FRACTION) * 1.01);
    // Without the anchor, float32 would round 1e17 to multiples of 2^33 m ≈ 8.6e9 m: the whole path would collapse.
    expect(Math.fround(1e17 + 1e3)).toBe(Math.fround(1e17));
  });

  it('is exact to float32 at 1e-12 from a surface point at O(1) coordinates', () => {
    const points = new Float64Array(30);
    const base = [0.4508316944795218, 0.552125984750307, 0.7023535362464683] as const;
    for (let i = 0; i < 10; i++) points.set([base[0] + i * 1e-13, base[1], base[2] + i * 2e-13], 3 * i);
    const path = new CameraRelativePath();
    path.setPositions(points);
    const camera = cameraAt(base[0], base[1] + 1.4e-12, base[2]);
    path.update(camera);
    expect(worstRelativeError(path, points, camera.position)).toBeLessThan(2 ** -24 * (1 + REANCHOR_FRACTION) * 1.01);
  });

  it('re-anchors only when the eye has moved a fraction of its distance to the path', () => {
    const path = new CameraRelativePath();
    path.setPositions(new Float64Array([0, 0, 0, 10, 0, 0]));
    path.update(cameraAt(0, 0, 100));
    expect(path.anchor.toArray()).toEqual([0, 0, 100]);
    path.update(cameraAt(0, 0, 100 + 100 * REANCHOR_FRACTION * 0.5));
    expect(path.anchor.toArray()).toEqual([0, 0, 100]);
    path.update(cameraAt(0, 0, 100 + 100 * REANCHOR_FRACTION * 2));
    expect(path.anchor.toArray()).toEqual([0, 0, 100 + 100 * REANCHOR_FRACTION * 2]);
    expect(path.object.position.toArray()).toEqual(path.anchor.toArray());
  });

  it('reads xyz triples out of the core sample layout (stride 13, eye at offset 1, POI at 4)', () => {
    const samples = new Float64Array(26);
    samples.set([0, 1, 2, 3, 4, 5, 6], 0);
    samples.set([1, 7, 8, 9, 10, 11, 12], 13);
    const eyes = new CameraRelativePath();
    eyes.setPositions(samples, 13, 1);
    eyes.reanchor(new THREE.Vector3(0, 0, 0));
    expect(Array.from(eyes.relativeVertices())).toEqual([1, 2, 3, 7, 8, 9]);
    const pois = new CameraRelativePath();
    pois.setPositions(samples, 13, 4);
    pois.reanchor(new THREE.Vector3(1, 1, 1));
    expect(Array.from(pois.relativeVertices())).toEqual([3, 4, 5, 9, 10, 11]);
  });

  it('rejects a stride/offset that cannot hold xyz, naming both', () => {
    const path = new CameraRelativePath();
    expect(() => path.setPositions(new Float64Array(13), 13, 11)).toThrow(/stride 13 \/ offset 11/);
    expect(() => path.setPositions(new Float64Array(6), 2, 0)).toThrow(/stride 2/);
  });

  it('sets the colour of line and dots', () => {
    const path = new CameraRelativePath({ color: 0x0000ff });
    path.setColor(0xff0000);
    path.object.traverse((o) => {
      const material = (o as THREE.Line).material as THREE.LineBasicMaterial | undefined;
      if (material) expect(material.color.getHex()).toBe(0xff0000);
    });
  });

  it('updates part of the points in place, uploading only that range', () => {
    const samples = new Float64Array(13 * 50);
    for (let i = 0; i < 50; i++) samples.set([i, 1e12 + i, 2 * i, -i], 13 * i);
    const path = new CameraRelativePath();
    path.setPositions(samples, 13, 1);
    path.update(cameraAt(1e12, 0, 100));
    const attribute = path.object.children[0] as THREE.Line;
    const position = attribute.geometry.getAttribute('position') as THREE.BufferAttribute;
    const version = position.version;
    for (let i = 20; i <= 24; i++) samples.set([1e12 + i + 0.5, 2 * i + 7, -i], 13 * i + 1);
    path.updatePositions(samples, 13, 1, 20, 24);
    expect(position.version).toBe(version + 1);
    expect(position.updateRanges).toEqual([{ start: 60, count: 15 }]);
    // The vertices are exact relative to the anchor, the untouched ones unchanged.
    const rel = path.relativeVertices();
    const anchor = path.anchor;
    for (let i = 0; i < 50; i++) {
      expect(rel[3 * i]).toBe(Math.fround(samples[13 * i + 1]! - anchor.x));
      expect(rel[3 * i + 1]).toBe(Math.fround(samples[13 * i + 2]! - anchor.y));
    }
    // The bounding sphere holds the moved points.
    const sphere = attribute.geometry.boundingSphere!;
    expect(sphere.containsPoint(new THREE.Vector3(rel[66]!, rel[67]!, rel[68]!))).toBe(true);
    // A full re-anchor uploads everything, not only the earlier range.
    path.reanchor(new THREE.Vector3(1e12 + 10, 0, 0));
    expect(position.updateRanges).toEqual([]);
    expect(() => path.updatePositions(samples, 13, 1, 45, 50)).toThrow(/not within/);
  });
});
