/**
 * The stage shown when the document's scene is not available (no scene, or a
 * file that has to be re-opened): a ground grid with axis lines, 20 units wide.
 */

import * as THREE from 'three';
import { sceneContent, type SceneContent } from '../scenes/sceneContent';

/** The name of the empty stage's root: a stand-in, not a scene to aim at or export. */
const EMPTY_STAGE_NAME = 'empty-stage';

/** `content` when it is a real scene (a sample or an opened file), null for the empty stage or none. */
export function realScene(content: SceneContent | null): SceneContent | null {
  return content && content.root.name !== EMPTY_STAGE_NAME ? content : null;
}

export function buildEmptyStage(): SceneContent {
  const root = new THREE.Group();
  root.name = EMPTY_STAGE_NAME;
  const grid = new THREE.GridHelper(20, 20, 0x5a606b, 0x3a3f47);
  root.add(grid);
  const axes = new THREE.AxesHelper(1.5);
  root.add(axes);
  // An invisible ground plane so depth-picking and zoom-to-cursor find a surface.
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(20, 20).rotateX(-Math.PI / 2), new THREE.MeshBasicMaterial({ visible: false }));
  root.add(ground);
  root.add(new THREE.HemisphereLight(0xdfe8ff, 0x3a3530, 1.2));
  return sceneContent(root, { center: [0, 0, 0], radius: 10 }, 1e-3);
}
