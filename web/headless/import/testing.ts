/**
 * Test-only helpers for the importers: the core's path samples in the recorded-camera layout
 * (fitRecording.ts's, re-exported), and the scene surface
 * along every recorded view ray, raycast in Node against a sample scene as the editor does.
 */
import * as THREE from 'three';
import { RECORDED_STRIDE } from '../core/fit';
import { buildSampleScene } from '../../browser/render/scenes/index';
import { surfaceDistance } from '../../browser/editor/viewport/picking';
import { surfaceProbes } from './poi';
import type { Recording } from './recording';

export { RECORDED_STRIDE };
export { recordedFromSamples } from './fitRecording';

/** Per probed frame of `rec` (surfaceProbes): the distance to the first surface of sample scene `sceneId` along the view ray. */
export function sampleSceneSurface(sceneId: string, rec: Recording): (number | null | undefined)[] {
  const content = buildSampleScene(sceneId);
  content.root.updateMatrixWorld(true);
  try {
    const out: (number | null | undefined)[] = rec.frames.map(() => undefined);
    for (const i of surfaceProbes(rec.frames.length, rec.fps)) {
      const f = rec.frames[i]!;
      out[i] = surfaceDistance(content, new THREE.Vector3(...f.eye), new THREE.Vector3(...f.forward));
    }
    return out;
  } finally {
    content.dispose();
  }
}
