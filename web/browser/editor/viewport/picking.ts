/** Surface picking by raycast against the scene content's meshes (overlays are never hit). */
import * as THREE from 'three';

const raycaster = new THREE.Raycaster();
/** A camera on the ray of {@link surfaceDistance}: sprites need one to face while being hit. */
const rayCamera = new THREE.PerspectiveCamera();

/** The first visible mesh hit in front of the ray `raycaster` holds, if any. */
function firstMeshHit(root: THREE.Object3D): THREE.Intersection | null {
  raycaster.near = 0;
  raycaster.far = Infinity;
  for (const hit of raycaster.intersectObject(root, true)) {
    if ((hit.object as THREE.Mesh).isMesh && hit.object.visible && hit.distance > 0) return hit;
  }
  return null;
}

/** First mesh surface point along the ray through `ndc`, or null when nothing is hit. */
export function pickSurface(root: THREE.Object3D | null, camera: THREE.PerspectiveCamera, ndc: THREE.Vector2): THREE.Vector3 | null {
  if (!root) return null;
  raycaster.setFromCamera(ndc, camera);
  return firstMeshHit(root)?.point.clone() ?? null;
}

/** Distance from `origin` along the unit `direction` to the first mesh surface, or null when the ray misses. */
export function surfaceDistance(root: THREE.Object3D, origin: THREE.Vector3, direction: THREE.Vector3): number | null {
  raycaster.set(origin, direction);
  rayCamera.position.copy(origin);
  rayCamera.lookAt(origin.clone().add(direction));
  rayCamera.updateMatrixWorld(true);
  raycaster.camera = rayCamera;
  return firstMeshHit(root)?.distance ?? null;
}
