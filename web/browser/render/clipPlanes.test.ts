import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { clipPlanesFor, FAR_MULTIPLE, NEAR_FRACTION, updateClipPlanes } from './clipPlanes';
import { LOG_DEPTH_MAX_RANGE } from './logDepth';

const SCALES = [1e-12, 1e-9, 1e-6, 1e-3, 1, 1e3, 1e6, 1e9, 1e12, 1e15, 1e17];

describe('clipPlanesFor', () => {
  it('keeps the nearest surface and the POI in front of near at every scale, outside the bounds', () => {
    const scene = { bounds: { center: [0, 0, 0] as [number, number, number], radius: 1 }, minFeatureSize: 1e-15 };
    for (const d of SCALES) {
      const eye = new THREE.Vector3(0, 0, 1 + d);
      const { near, far } = clipPlanesFor(eye, scene, d);
      const surfaceDistance = eye.length() - 1;
      expect(near, `near at distance ${d}`).toBeLessThan(surfaceDistance);
      expect(near, `near at distance ${d}`).toBeGreaterThan(surfaceDistance * NEAR_FRACTION * 0.5);
      expect(far, `far at distance ${d}`).toBeGreaterThanOrEqual(Math.min((eye.length() + 1) * FAR_MULTIPLE, near * LOG_DEPTH_MAX_RANGE));
      expect(far / near, `far/near at distance ${d}`).toBeLessThanOrEqual(LOG_DEPTH_MAX_RANGE * (1 + 1e-12));
    }
  });

  it('scales with the scene: a sphere of radius r seen from r·k gives planes ∝ r', () => {
    for (const r of SCALES) {
      const scene = { bounds: { center: [r, -r, 2 * r] as [number, number, number], radius: r }, minFeatureSize: r * 1e-3 };
      const eye = new THREE.Vector3(r, -r, 2 * r + 3 * r);
      const { near, far } = clipPlanesFor(eye, scene, 3 * r);
      expect(near / r).toBeCloseTo(2 * NEAR_FRACTION, 9);
      expect(far / r).toBeCloseTo(4 * FAR_MULTIPLE, 6);
    }
  });

  it('uses the POI distance inside the bounds and the scene hint when nearer', () => {
    const scene = { bounds: { center: [0, 0, 0] as [number, number, number], radius: 1e17 }, minFeatureSize: 1e4 };
    const eye = new THREE.Vector3(5e16, 0, 0);
    expect(clipPlanesFor(eye, scene, 1.2e17).near).toBeCloseTo(1.2e17 * NEAR_FRACTION, -10);
    const hinted = { ...scene, nearestDistance: () => 3e10 };
    expect(clipPlanesFor(eye, hinted, 1.2e17).near).toBe(3e10 * NEAR_FRACTION);
  });

  it('falls back to the scene feature size for a non-finite or zero POI distance', () => {
    const scene = { bounds: { center: [0, 0, 0] as [number, number, number], radius: 10 }, minFeatureSize: 0.02 };
    for (const bad of [Number.NaN, 0, -1, Infinity]) {
      const { near, far } = clipPlanesFor(new THREE.Vector3(0, 1, 0), scene, bad);
      expect(Number.isFinite(near) && near > 0, `near for poiDistance ${bad}`).toBe(true);
      expect(Number.isFinite(far) && far > near, `far for poiDistance ${bad}`).toBe(true);
    }
  });
});

describe('updateClipPlanes', () => {
  it('writes near/far into the camera and its projection matrix', () => {
    const camera = new THREE.PerspectiveCamera(50, 1.5, 0.1, 100);
    camera.position.set(0, 0, 1 + 1e-12);
    camera.updateMatrixWorld();
    const planes = updateClipPlanes(camera, { bounds: { center: [0, 0, 0], radius: 1 }, minFeatureSize: 1e-15 }, 1e-12);
    expect(camera.near).toBe(planes.near);
    expect(camera.far).toBe(planes.far);
    const e = camera.projectionMatrix.elements;
    expect(e[14] / (e[10] - 1)).toBeCloseTo(planes.near, 25);
  });
});
