/**
 * Surface picking: the nearest of the first mesh the ray hits (three.js raycast against the
 * scene content's meshes; overlays are never hit) and what the content's own `pick` finds for
 * the parts that are not meshes (Gaussian splats through Spark's raycast, point clouds through
 * their spatial index). So the POI under the screen centre, Pick POI, zoom-to-cursor and
 * navigation hit splats and points exactly as they hit meshes.
 */
import * as THREE from 'three';
import type { SceneContent } from '../../render/scenes/sceneContent';

/** The part of SceneContent picking reads. */
export type Pickable = Pick<SceneContent, 'root' | 'pick'>;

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

/** Distance along the ray `raycaster` holds to the nearest mesh or content-picked point, or null. */
function nearestHit(content: Pickable, pixelAngle: number): number | null {
  const mesh = firstMeshHit(content.root)?.distance ?? null;
  const other = content.pick?.(raycaster.ray, pixelAngle) ?? null;
  const otherDistance = other ? other.distanceTo(raycaster.ray.origin) : null;
  if (otherDistance !== null && otherDistance > 0 && (mesh === null || otherDistance < mesh)) return otherDistance;
  return mesh;
}

/** First surface point (mesh, splat or point) along the ray through `ndc`, or null when nothing is hit. */
export function pickSurface(content: Pickable | null, camera: THREE.PerspectiveCamera, ndc: THREE.Vector2, heightPx = 720): THREE.Vector3 | null {
  if (!content) return null;
  raycaster.setFromCamera(ndc, camera);
  const distance = nearestHit(content, THREE.MathUtils.degToRad(camera.fov) / Math.max(1, heightPx));
  return distance === null ? null : raycaster.ray.at(distance, new THREE.Vector3());
}

/** Distance from `origin` along the unit `direction` to the first surface, or null when the ray misses. */
export function surfaceDistance(content: Pickable, origin: THREE.Vector3, direction: THREE.Vector3, pixelAngle = 1e-3): number | null {
  raycaster.set(origin, direction);
  rayCamera.position.copy(origin);
  rayCamera.lookAt(origin.clone().add(direction));
  rayCamera.updateMatrixWorld(true);
  raycaster.camera = rayCamera;
  return nearestHit(content, pixelAngle);
}

/** What a click picks for a shot (New shot… → Fly to / Tour): the surface point and the bounds of the object hit. */
export interface PickedTarget {
  point: THREE.Vector3;
  /** The hit object's world bounding sphere. */
  bounds: THREE.Sphere;
}

/** The first mesh under `ndc` with its world bounding sphere, or null when nothing is hit. */
export function pickTarget(root: THREE.Object3D | null, camera: THREE.PerspectiveCamera, ndc: THREE.Vector2): PickedTarget | null {
  if (!root) return null;
  raycaster.setFromCamera(ndc, camera);
  const hit = firstMeshHit(root);
  if (!hit) return null;
  const bounds = new THREE.Box3().setFromObject(hit.object).getBoundingSphere(new THREE.Sphere());
  return { point: hit.point.clone(), bounds };
}
