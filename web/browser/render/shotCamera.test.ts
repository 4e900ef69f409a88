import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { applyPose, poseFromSample } from './shotCamera';

describe('poseFromSample', () => {
  it('reads eye, quaternion, vertical FOV and POI distance at the documented offsets', () => {
    // [time, eye xyz, poi xyz, quat xyzw, s, vfov]
    const sample = Float64Array.of(1.5, 1, 2, 3, 1, 2, -1, 0, 0, 0, 1, 0.7, 0.5);
    const pose = poseFromSample(sample);
    expect(pose.eye.toArray()).toEqual([1, 2, 3]);
    expect(pose.quaternion.toArray()).toEqual([0, 0, 0, 1]);
    expect(pose.vfovRad).toBe(0.5);
    expect(pose.poiDistance).toBe(4);
  });
});

describe('applyPose', () => {
  it('sets position, orientation, FOV (degrees) and aspect, and refreshes the projection', () => {
    const sample = Float64Array.of(0, 4, 5, 6, 4, 5, 0, 0, Math.SQRT1_2, 0, Math.SQRT1_2, 1, Math.PI / 3);
    const camera = new THREE.PerspectiveCamera(50, 1, 0.1, 100);
    applyPose(camera, poseFromSample(sample), 2);
    expect(camera.position.toArray()).toEqual([4, 5, 6]);
    expect(camera.fov).toBeCloseTo(60, 12);
    expect(camera.aspect).toBe(2);
    const expected = new THREE.PerspectiveCamera(60, 2, 0.1, 100).projectionMatrix.elements;
    camera.projectionMatrix.elements.forEach((v, i) => expect(v).toBeCloseTo(expected[i]!, 12));
    // Looking down −Z rotated 90° about Y: the view direction is −X.
    const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
    expect(forward.x).toBeCloseTo(-1, 12);
    expect(camera.matrixWorld.elements[12]).toBe(4);
  });
});
