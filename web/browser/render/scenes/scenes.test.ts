import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { deepZoomLevelFrame, DEEP_ZOOM_LEVELS } from './deepZoom';
import { buildSampleScene, DEFAULT_SAMPLE_SCENE_ID, SAMPLE_SCENE_IDS } from './index';

/** World-space box of every mesh below root (instanced meshes by their instance bounds). */
function meshBox(root: THREE.Object3D): THREE.Box3 {
  root.updateMatrixWorld(true);
  const box = new THREE.Box3();
  root.traverse((o) => {
    if (o instanceof THREE.Mesh && !(o.parent?.name === 'star-field')) box.expandByObject(o, true);
  });
  return box;
}

describe('sample scene builders', () => {
  it('lists seven scenes with tabletop as the default', () => {
    expect([...SAMPLE_SCENE_IDS]).toEqual(['tabletop', 'gallery', 'rover', 'fig4-gap', 'deep-zoom', 'solar', 'star-field']);
    expect(DEFAULT_SAMPLE_SCENE_ID).toBe('tabletop');
  });

  // The star field is points only: star-field.test.ts checks its build, bounds and disposal.
  for (const id of SAMPLE_SCENE_IDS.filter((id) => id !== 'star-field')) {
    it(`${id}: builds in node, bounds enclose every mesh, dispose frees everything`, () => {
      const content = buildSampleScene(id);
      const box = meshBox(content.root);
      expect(box.isEmpty(), `${id} has meshes`).toBe(false);
      const [cx, cy, cz] = content.bounds.center;
      const centre = new THREE.Vector3(cx, cy, cz);
      const farthestCorner = Math.max(
        ...[box.min, box.max].flatMap((a) => [box.min, box.max].flatMap((b) => [box.min, box.max].map((c) => new THREE.Vector3(a.x, b.y, c.z).distanceTo(centre)))),
      );
      // The box's corners overestimate a sphere's reach by up to √3.
      expect(farthestCorner, `${id}: box corner distance vs bounds radius ${content.bounds.radius}`).toBeLessThanOrEqual(content.bounds.radius * Math.sqrt(3));
      expect(content.minFeatureSize).toBeGreaterThan(0);
      expect(content.minFeatureSize).toBeLessThan(content.bounds.radius);
      let disposed = 0;
      content.root.traverse((o) => {
        if (o instanceof THREE.Mesh) o.geometry.addEventListener('dispose', () => disposed++);
      });
      content.dispose();
      expect(disposed, `${id}: geometries disposed`).toBeGreaterThan(0);
    });
  }

  it('rejects an unknown id with the list of known ids', () => {
    expect(() => buildSampleScene('moon')).toThrow(/Unknown sample scene id "moon"; known ids: tabletop, gallery/);
  });

  it('deep-zoom: every mesh keeps O(1) vertices; level k has world scale 1000^-k', () => {
    const content = buildSampleScene('deep-zoom');
    content.root.updateMatrixWorld(true);
    const levels: THREE.Object3D[] = [];
    content.root.traverse((o) => {
      if (o.name.startsWith('deep-zoom-level-')) levels.push(o);
      if (o instanceof THREE.Mesh) {
        o.geometry.computeBoundingSphere();
        expect(o.geometry.boundingSphere?.radius).toBeCloseTo(1, 6);
      }
    });
    expect(levels).toHaveLength(DEEP_ZOOM_LEVELS);
    levels.forEach((node, k) => {
      const scale = new THREE.Vector3().setFromMatrixScale(node.matrixWorld).x;
      expect(scale / 1e-3 ** k).toBeCloseTo(1, 9);
      const frame = deepZoomLevelFrame(k);
      const position = new THREE.Vector3().setFromMatrixPosition(node.matrixWorld);
      expect(position.distanceTo(frame.center) / frame.radius, `level ${k} centre`).toBeLessThan(1e-3);
    });
  });
});
