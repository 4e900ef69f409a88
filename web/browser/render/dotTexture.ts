/** A round, anti-aliased dot for PointsMaterial.alphaMap (alpha in the green channel). Node-safe (DataTexture). */
import * as THREE from 'three';

export function dotAlphaTexture(size = 32): THREE.DataTexture {
  const data = new Uint8Array(size * size * 4);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) {
      const r = Math.hypot(x + 0.5 - size / 2, y + 0.5 - size / 2) / (size / 2);
      const a = Math.round(255 * Math.min(1, Math.max(0, (1 - r) * size * 0.25)));
      data.set([a, a, a, 255], 4 * (y * size + x));
    }
  }
  const texture = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  texture.magFilter = THREE.LinearFilter;
  texture.minFilter = THREE.LinearFilter;
  texture.needsUpdate = true;
  return texture;
}
