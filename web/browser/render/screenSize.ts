/** Keeping glyphs (keyframe markers, handles) a constant size on screen at any distance. */
import * as THREE from 'three';

/**
 * World length (scene units) that covers `pixels` CSS pixels at `distance`
 * from a perspective camera with vertical FOV `vfovDeg` (degrees) in a
 * viewport `viewportHeightPx` CSS pixels tall.
 */
export function worldSizeForPixels(distance: number, vfovDeg: number, viewportHeightPx: number, pixels: number): number {
  const viewHeight = 2 * distance * Math.tan((vfovDeg * Math.PI) / 360);
  return (pixels * viewHeight) / Math.max(1, viewportHeightPx);
}

/**
 * Scales `object` uniformly so that one unit of its geometry spans `pixels`
 * CSS pixels on screen. Assumes its parent has no scale (e.g. the scene root);
 * distance is taken from the camera's world position, in f64.
 */
export function keepScreenSize(object: THREE.Object3D, camera: THREE.PerspectiveCamera, viewportHeightPx: number, pixels: number): void {
  const eye = camera.getWorldPosition(new THREE.Vector3());
  const at = object.getWorldPosition(new THREE.Vector3());
  const distance = Math.max(eye.distanceTo(at), camera.near);
  object.scale.setScalar(worldSizeForPixels(distance, camera.fov, viewportHeightPx, pixels) / camera.zoom);
}
