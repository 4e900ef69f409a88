/**
 * The shot's camera, read from the core's samples (web/headless/core/layout.ts): the
 * pose the exporters write for a frame (eye, three.js quaternion, vertical
 * FOV), applied to a three.js PerspectiveCamera. The camera-view inset and the
 * frame renderer both go through here, so the preview and the rendered video
 * use the same camera.
 */
import * as THREE from 'three';
import { sampleOffset } from '../../headless/core/layout';

/** A pose read from one sample (stride SAMPLE_STRIDE): eye, three.js quaternion, vertical FOV (rad), POI distance. */
export interface SampledPose {
  eye: THREE.Vector3;
  quaternion: THREE.Quaternion;
  vfovRad: number;
  poiDistance: number;
}

/** The pose of sample `index` of `samples`. */
export function poseFromSample(samples: Float64Array, index = 0): SampledPose {
  const eye = new THREE.Vector3().fromArray(samples, sampleOffset(index, 'eye'));
  const poi = new THREE.Vector3().fromArray(samples, sampleOffset(index, 'poi'));
  return {
    eye,
    quaternion: new THREE.Quaternion().fromArray(samples, sampleOffset(index, 'quaternion')).normalize(),
    vfovRad: samples[sampleOffset(index, 'vfov')]!,
    poiDistance: eye.distanceTo(poi),
  };
}

/** Points `camera` along `pose` with the picture's `aspect` (width / height); updates its matrices. */
export function applyPose(camera: THREE.PerspectiveCamera, pose: SampledPose, aspect: number): void {
  camera.position.copy(pose.eye);
  camera.quaternion.copy(pose.quaternion);
  camera.fov = THREE.MathUtils.radToDeg(pose.vfovRad);
  camera.aspect = aspect;
  camera.updateProjectionMatrix();
  camera.updateMatrixWorld();
}
