/**
 * A point-cloud file as SceneContent (what Open scene… and Add to scene… show): the cloud's
 * object under a named group, its bounding sphere for the clip planes and framing, and its
 * k-d tree pick as the content's `pick` — so picking, framing, rendering and publishing treat
 * it as they treat a glTF.
 */
import * as THREE from 'three';
import { sceneContent, type SceneContent } from '../scenes/sceneContent';
import { pointCloudFromFile } from './pointCloud';

/** Smallest detail worth zooming to, as a fraction of the cloud's radius. */
const MIN_FEATURE_FRACTION = 1e-6;

/** Reads the point cloud in `bytes` (a .ply without Gaussian properties, or a .pcd); throws an Error with a user-facing message. */
export function pointCloudContent(bytes: Uint8Array, fileName: string): SceneContent & { count: number } {
  const buffer = bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? (bytes.buffer as ArrayBuffer) : (bytes.slice().buffer as ArrayBuffer);
  const cloud = pointCloudFromFile(buffer, fileName);
  if (cloud.count === 0) {
    cloud.dispose();
    throw new Error('It holds no points with a finite position.');
  }
  const sphere = cloud.bounds.getBoundingSphere(new THREE.Sphere());
  const root = new THREE.Group();
  root.name = `file:${fileName}`;
  root.add(cloud.object);
  const base = sceneContent(root, { center: [sphere.center.x, sphere.center.y, sphere.center.z], radius: Math.max(sphere.radius, Number.MIN_VALUE) }, Math.max(sphere.radius, Number.MIN_VALUE) * MIN_FEATURE_FRACTION);
  return { ...base, count: cloud.count, pick: (ray, pixelAngle) => cloud.pick(ray, pixelAngle), dispose: () => cloud.dispose() };
}
