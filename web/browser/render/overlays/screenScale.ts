/**
 * Screen-size helpers: world size of one CSS pixel at a given point, so glyphs
 * and markers keep a constant on-screen size at every zoom level.
 */
import * as THREE from 'three';

/** World units covered by one CSS pixel at `point`, for a perspective camera and a viewport `heightPx` tall. */
export function worldPerPixelAt(camera: THREE.PerspectiveCamera, point: THREE.Vector3, heightPx: number): number {
  const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
  const depth = Math.max(point.clone().sub(camera.position).dot(forward), camera.near);
  return (2 * depth * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2)) / Math.max(heightPx, 1);
}

/** Projects a world point to CSS pixels inside a viewport; null when behind the camera. */
export function projectToPixels(camera: THREE.PerspectiveCamera, point: THREE.Vector3, width: number, height: number): { x: number; y: number } | null {
  const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
  if (point.clone().sub(camera.position).dot(forward) <= 0) return null;
  const ndc = point.clone().project(camera);
  return { x: ((ndc.x + 1) / 2) * width, y: ((1 - ndc.y) / 2) * height };
}
