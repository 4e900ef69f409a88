/**
 * Per-frame near/far planes so nothing clips at any zoom (1e−12 … 1e17 units).
 *
 * near = NEAR_FRACTION × the nearest relevant distance: the distance to the
 * scene's bounding sphere when the eye is outside it, else the POI distance,
 * or the scene's own `nearestDistance(eye)` when it has one (sparse scenes
 * such as the solar system). far = FAR_MULTIPLE × the farthest point of the
 * bounds (or the POI, if farther). far/near is capped at LOG_DEPTH_MAX_RANGE;
 * the scale-invariant log depth (logDepth.ts) gives every distance in that
 * range the same relative depth resolution.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../headless/model/document';
import { LOG_DEPTH_MAX_RANGE } from './logDepth';

/** near as a fraction of the nearest relevant distance. */
export const NEAR_FRACTION = 0.01;
/** far as a multiple of the farthest point of the scene bounds. */
export const FAR_MULTIPLE = 4;
/** Smallest near plane handed to three.js (float32 stays normal well below). */
const MIN_NEAR = 1e-30;

export interface ClipPlanes { near: number; far: number }

/** A sphere enclosing all of a scene's geometry, scene units. */
export interface SceneBounds {
  center: Vec3;
  radius: number;
}

/** Scene facts clip planes depend on (a sample scene's SceneContent is one). */
export interface ClipScene {
  bounds: SceneBounds;
  /** Size of the smallest detail worth zooming to, scene units. */
  minFeatureSize: number;
  /** Distance from `eye` to the nearest geometry, for sparse scenes whose bounding sphere says little. */
  nearestDistance?: (eye: THREE.Vector3) => number;
}

/** Near/far (scene units) for an eye at `eye`, `poiDistance` from its POI. Pure; f64. */
export function clipPlanesFor(eye: THREE.Vector3, scene: ClipScene, poiDistance: number): ClipPlanes {
  const [cx, cy, cz] = scene.bounds.center;
  const centreDistance = Math.hypot(eye.x - cx, eye.y - cy, eye.z - cz);
  const toSurface = centreDistance - scene.bounds.radius;
  const poi = Number.isFinite(poiDistance) && poiDistance > 0 ? poiDistance : Math.max(scene.minFeatureSize, MIN_NEAR);
  let nearest = toSurface > 0 ? Math.min(toSurface, poi) : poi;
  if (scene.nearestDistance) {
    const hint = scene.nearestDistance(eye);
    if (Number.isFinite(hint) && hint > 0) nearest = Math.min(nearest, hint);
  }
  const near = Math.max(MIN_NEAR, nearest * NEAR_FRACTION);
  const farthest = Math.max(centreDistance + scene.bounds.radius, poi);
  const far = Math.min(Math.max(farthest * FAR_MULTIPLE, near * 10), near * LOG_DEPTH_MAX_RANGE);
  return { near, far };
}

/** Sets `camera.near`/`far` from clipPlanesFor at the camera's world position; updates the projection if they changed. */
export function updateClipPlanes(camera: THREE.PerspectiveCamera, content: ClipScene, poiDistance: number): ClipPlanes {
  const eye = camera.getWorldPosition(new THREE.Vector3());
  const planes = clipPlanesFor(eye, content, poiDistance);
  if (camera.near !== planes.near || camera.far !== planes.far) {
    camera.near = planes.near;
    camera.far = planes.far;
    camera.updateProjectionMatrix();
  }
  return planes;
}
