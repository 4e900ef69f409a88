/** A point cloud as the scene content the editor, the player and the renderer show (framing, clip planes, picking). */
import * as THREE from 'three';
import type { SceneContent } from '../scenes/sceneContent';
import type { PointCloud } from './pointCloud';

export function pointCloudContent(cloud: PointCloud): SceneContent {
  const sphere = cloud.bounds.getBoundingSphere(new THREE.Sphere());
  // A single point (or coincident ones) has a zero-radius box: give it the size of one point.
  const radius = Math.max(sphere.radius, cloud.spacing, 1e-9 * Math.max(1, sphere.center.length()));
  return {
    root: cloud.object,
    bounds: { center: sphere.center.toArray(), radius },
    minFeatureSize: Math.min(cloud.spacing, radius / 10),
    pick: (ray, pixelAngle) => cloud.pick(ray, pixelAngle),
    dispose: () => cloud.dispose(),
  };
}
