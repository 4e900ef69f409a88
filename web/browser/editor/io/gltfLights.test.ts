/** Include scene's lights: aimed as on screen for glTF, the hemisphere's stand-ins, and everything put back. */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { hemisphereLightNames, prepareLightsForGltf } from './gltfLights';

const worldPosition = (o: THREE.Object3D) => new THREE.Vector3().setFromMatrixPosition(o.matrixWorld);
/** The world direction a light's −Z points along (what glTF's KHR_lights_punctual reads). */
const minusZ = (o: THREE.Object3D) => new THREE.Vector3(0, 0, -1).applyQuaternion(o.getWorldQuaternion(new THREE.Quaternion()));
/** The direction three.js lights along: from the light towards its target. */
const lightingDirection = (l: THREE.DirectionalLight | THREE.SpotLight) => worldPosition(l.target).sub(worldPosition(l)).normalize();

function scene() {
  const root = new THREE.Group();
  const rig = new THREE.Group();
  rig.position.set(3, 0, -2);
  rig.rotation.set(0.3, -1.1, 0.2);
  root.add(rig);
  const key = new THREE.DirectionalLight(0xffffff, 2);
  key.position.set(10, 12, 4);
  key.target.position.set(1, 0, -1);
  rig.add(key, key.target);
  const spot = new THREE.SpotLight(0xffeedd, 5, 0, 0.4);
  spot.position.set(-2, 3, 1);
  spot.target.position.set(0, 0, 0);
  root.add(spot, spot.target);
  const sky = new THREE.HemisphereLight(0x88aaff, 0x443322, 1.1);
  sky.name = 'sky';
  sky.rotation.set(0.4, 0, 0.7);
  rig.add(sky);
  root.updateMatrixWorld(true);
  return { root, key, spot, sky };
}

describe('prepareLightsForGltf', () => {
  it('turns directional and spot lights to look at their targets, with the target their child at (0, 0, −1), lighting unchanged', () => {
    const { root, key, spot } = scene();
    const before = [lightingDirection(key), lightingDirection(spot)];
    const restore = prepareLightsForGltf(root);
    for (const [i, light] of [key, spot].entries()) {
      expect(light.target.parent, 'the target is the light\'s child').toBe(light);
      expect(light.target.position.toArray()).toEqual([0, 0, -1]);
      expect(minusZ(light).distanceTo(before[i]!), 'glTF direction (−Z) vs three.js lighting direction').toBeLessThan(1e-12);
      expect(lightingDirection(light).distanceTo(before[i]!), 'three.js lighting direction during the export').toBeLessThan(1e-12);
    }
    restore();
  });

  it('gives a hemisphere light two directional stand-ins on a layer no camera renders: sky down, ground up', () => {
    const { root, sky } = scene();
    const restore = prepareLightsForGltf(root);
    const standIns = sky.children.filter((c): c is THREE.DirectionalLight => (c as THREE.DirectionalLight).isDirectionalLight === true);
    expect(standIns.map((l) => l.name)).toEqual(['sky (sky)', 'sky (ground)']);
    const [down, up] = standIns as [THREE.DirectionalLight, THREE.DirectionalLight];
    expect(minusZ(down).distanceTo(new THREE.Vector3(0, -1, 0)), 'the sky colour shines down').toBeLessThan(1e-12);
    expect(minusZ(up).distanceTo(new THREE.Vector3(0, 1, 0)), 'the ground colour shines up').toBeLessThan(1e-12);
    expect(down.color.getHex()).toBe(0x88aaff);
    expect(up.color.getHex()).toBe(0x443322);
    expect([down.intensity, up.intensity]).toEqual([1.1, 1.1]);
    const camera = new THREE.PerspectiveCamera();
    for (const l of standIns) expect(l.layers.test(camera.layers), 'a default camera sees the stand-in').toBe(false);
    restore();
    expect(sky.children).toHaveLength(0);
  });

  it('puts every light, target and rotation back as it was', () => {
    const { root, key, spot } = scene();
    const snapshot = () => [key, spot].map((l) => ({ q: l.quaternion.toArray(), parent: l.target.parent, p: l.target.position.toArray() }));
    const before = snapshot();
    prepareLightsForGltf(root)();
    expect(snapshot()).toEqual(before);
  });

  it('names the hemisphere lights an export writes as stand-ins (unnamed ones as "hemisphere")', () => {
    const { root } = scene();
    root.add(new THREE.HemisphereLight());
    expect(hemisphereLightNames(root)).toEqual(['sky', 'hemisphere']);
  });
});
