/** Lights shared by the sample scenes. Intensities assume ACES tone mapping at exposure 1 (web/browser/render/renderer.ts). */
import * as THREE from 'three';

export interface StudioLightOptions {
  /** Where the key (sun-like) light sits relative to `target`, scene units. */
  keyOffset: THREE.Vector3;
  /** What the key light points at. */
  target: THREE.Vector3;
  /** Half-size of the square the key light's shadow covers, scene units; 0 = no shadows. */
  shadowExtent: number;
  sky?: THREE.ColorRepresentation;
  ground?: THREE.ColorRepresentation;
}

/** A warm key light (optionally shadow-casting), a cool fill and a sky/ground hemisphere. */
export function studioLights(options: StudioLightOptions): THREE.Group {
  const group = new THREE.Group();
  group.name = 'lights';
  group.add(new THREE.HemisphereLight(options.sky ?? 0xdfe8ff, options.ground ?? 0x4a4036, 1.1));

  const key = new THREE.DirectionalLight(0xfff1e0, 2.4);
  key.position.copy(options.target).add(options.keyOffset);
  key.target.position.copy(options.target);
  if (options.shadowExtent > 0) {
    key.castShadow = true;
    key.shadow.mapSize.set(2048, 2048);
    const e = options.shadowExtent;
    const camera = key.shadow.camera;
    camera.left = -e;
    camera.right = e;
    camera.top = e;
    camera.bottom = -e;
    camera.near = options.keyOffset.length() * 0.1;
    camera.far = options.keyOffset.length() * 3;
    key.shadow.bias = -0.0005;
    key.shadow.normalBias = 0.02 * e / 10;
  }
  group.add(key, key.target);

  const fill = new THREE.DirectionalLight(0xcfe0ff, 0.6);
  fill.position.copy(options.target).add(new THREE.Vector3(-options.keyOffset.x, options.keyOffset.y * 0.5, -options.keyOffset.z));
  fill.target.position.copy(options.target);
  group.add(fill, fill.target);
  return group;
}

/** Marks every mesh below `root` as casting and receiving shadows. */
export function enableShadows(root: THREE.Object3D): void {
  root.traverse((object) => {
    if (object instanceof THREE.Mesh) {
      object.castShadow = true;
      object.receiveShadow = true;
    }
  });
}
