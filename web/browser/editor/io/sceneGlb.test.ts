/** Include scene's warnings read as words: GLTFExporter's console arguments, objects named by type. */
import { describe, expect, it } from 'vitest';
import * as THREE from 'three';
import { exporterWarning } from './sceneGlb';

describe('exporterWarning', () => {
  it('names a dropped light by its type and name instead of "[object Object]"', () => {
    const sky = new THREE.HemisphereLight(0xffffff, 0x444444, 1);
    sky.name = 'sky';
    const text = exporterWarning(['THREE.GLTFExporter: Only directional, point, and spot lights are supported.', sky]);
    expect(text).toBe('Only directional, point, and spot lights are supported. (HemisphereLight "sky")');
  });

  it('keeps a plain message and names an unnamed object by its type alone', () => {
    expect(exporterWarning(['THREE.GLTFExporter: Light direction may be lost.'])).toBe('Light direction may be lost.');
    expect(exporterWarning(['Dropped', new THREE.Mesh(), 3])).toBe('Dropped (Mesh) 3');
    expect(exporterWarning(['Skipped', { foo: 1 }])).toBe('Skipped');
  });
});
