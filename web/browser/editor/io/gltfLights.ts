/**
 * Lights as glTF can hold them, for "Include scene" (sceneGlb.ts).
 *
 * glTF's KHR_lights_punctual aims a directional or spot light down its node's −Z; three.js aims
 * it at `light.target`, which the sample scenes place elsewhere in the scene. GLTFExporter only
 * keeps the direction when the target is the light's child at (0, 0, −1), and it drops
 * hemisphere lights (glTF has no sky/ground light). So, for the length of one export:
 *
 * - each directional and spot light is turned to look at its target, and the target becomes
 *   its child on the same ray (at (0, 0, −1)), so it lights the scene exactly as before;
 * - each hemisphere light gets two directional stand-ins, its nearest glTF equivalent: the sky
 *   colour shining straight down and the ground colour straight up, at its intensity. They sit
 *   on a layer no camera renders (three.js only gathers lights on the camera's layers), so the
 *   viewport looks the same while the export runs.
 *
 * `prepareLightsForGltf` returns the function that puts everything back.
 */
import * as THREE from 'three';

/** The layer of the hemisphere stand-ins: never enabled on a camera, so they never light the viewport. */
const STAND_IN_LAYER = 31;

type AimedLight = THREE.DirectionalLight | THREE.SpotLight;

function isAimed(object: THREE.Object3D): object is AimedLight {
  return (object as THREE.DirectionalLight).isDirectionalLight === true || (object as THREE.SpotLight).isSpotLight === true;
}

/** Turns `light` to look at its target and makes the target its child at (0, 0, −1); returns the undo. */
function aimAtTarget(light: AimedLight): () => void {
  const target = light.target;
  const saved = { quaternion: light.quaternion.clone(), parent: target.parent, position: target.position.clone() };
  light.updateWorldMatrix(true, false);
  target.updateWorldMatrix(true, false);
  const from = new THREE.Vector3().setFromMatrixPosition(light.matrixWorld);
  const to = new THREE.Vector3().setFromMatrixPosition(target.matrixWorld);
  // A target at the light itself gives no direction (three.js lights along a zero vector): leave it.
  if (from.distanceToSquared(to) === 0) return () => undefined;
  light.lookAt(to); // for lights, Object3D.lookAt points −Z at the point
  light.add(target);
  target.position.set(0, 0, -1);
  light.updateMatrixWorld(true);
  return () => {
    light.quaternion.copy(saved.quaternion);
    if (saved.parent) saved.parent.add(target);
    else light.remove(target);
    target.position.copy(saved.position);
    light.updateMatrixWorld(true);
  };
}

/** Adds the hemisphere light's two directional stand-ins (sky down, ground up) as its children; returns the undo. */
function standInsFor(hemisphere: THREE.HemisphereLight): () => void {
  const name = hemisphere.name || 'hemisphere';
  const lights = [
    { color: hemisphere.color, direction: new THREE.Vector3(0, -1, 0), part: 'sky' },
    { color: hemisphere.groundColor, direction: new THREE.Vector3(0, 1, 0), part: 'ground' },
  ].map(({ color, direction, part }) => {
    const light = new THREE.DirectionalLight(color.clone(), hemisphere.intensity);
    light.name = `${name} (${part})`;
    light.layers.set(STAND_IN_LAYER);
    // World direction regardless of the hemisphere's own rotation: undo its world rotation.
    hemisphere.updateWorldMatrix(true, false);
    const worldRotation = new THREE.Quaternion().setFromRotationMatrix(hemisphere.matrixWorld);
    const local = direction.applyQuaternion(worldRotation.invert());
    light.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, -1), local);
    light.add(light.target);
    light.target.position.set(0, 0, -1);
    hemisphere.add(light);
    return light;
  });
  hemisphere.updateMatrixWorld(true);
  return () => {
    for (const light of lights) {
      hemisphere.remove(light);
      light.dispose();
    }
  };
}

/** Names of the hemisphere lights below `root` that an export writes as stand-ins. */
export function hemisphereLightNames(root: THREE.Object3D): string[] {
  const names: string[] = [];
  root.traverseVisible((o) => {
    if ((o as THREE.HemisphereLight).isHemisphereLight) names.push(o.name || 'hemisphere');
  });
  return names;
}

/** Prepares every visible light below `root` for GLTFExporter (see the module comment); returns the undo. */
export function prepareLightsForGltf(root: THREE.Object3D): () => void {
  const lights: THREE.Object3D[] = [];
  root.traverseVisible((o) => {
    if ((o as THREE.Light).isLight) lights.push(o);
  });
  const undo = lights.map((light) =>
    isAimed(light) ? aimAtTarget(light) : (light as THREE.HemisphereLight).isHemisphereLight ? standInsFor(light as THREE.HemisphereLight) : () => undefined,
  );
  return () => {
    for (const u of undo.reverse()) u();
  };
}
