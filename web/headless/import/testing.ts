/**
 * Test-only helpers for the importers: the core's path samples in the recorded-camera layout
 * (so a fitted document can be compared with the path it came from), and the scene surface
 * along every recorded view ray, raycast in Node against a sample scene as the editor does.
 */
import * as THREE from 'three';
import { RECORDED_STRIDE, packRecorded } from '../core/fit';
import { sampleCount, sampleOffset, sampleQuaternion, sampleTime, samplePoi } from '../core/layout';
import { cameraForward, cameraUp } from '../export/pose';
import { buildSampleScene } from '../../browser/render/scenes/index';
import { surfaceDistance } from '../../browser/editor/viewport/picking';
import { surfaceProbes } from './poi';
import type { Recording } from './recording';
import { scale } from './vec';

export { RECORDED_STRIDE };

/** Core samples (stride SAMPLE_STRIDE) as recorded cameras: POI = m, eye offset = −f·s·forward (exact at any zoom). */
export function recordedFromSamples(samples: Float64Array, aspect: number): Float64Array {
  return packRecorded(
    Array.from({ length: sampleCount(samples) }, (_, i) => {
      const q = sampleQuaternion(samples, i);
      const vfov = samples[sampleOffset(i, 'vfov')]!;
      const f = 1 / (2 * aspect * Math.tan(vfov / 2));
      const s = samples[sampleOffset(i, 'scale')]!;
      return { time: sampleTime(samples, i), poi: samplePoi(samples, i), offset: scale(cameraForward(q), -f * s), up: cameraUp(q), vfov };
    }),
  );
}

/** Per probed frame of `rec` (surfaceProbes): the distance to the first surface of sample scene `sceneId` along the view ray. */
export function sampleSceneSurface(sceneId: string, rec: Recording): (number | null | undefined)[] {
  const content = buildSampleScene(sceneId);
  content.root.updateMatrixWorld(true);
  try {
    const out: (number | null | undefined)[] = rec.frames.map(() => undefined);
    for (const i of surfaceProbes(rec.frames.length, rec.fps)) {
      const f = rec.frames[i]!;
      out[i] = surfaceDistance(content.root, new THREE.Vector3(...f.eye), new THREE.Vector3(...f.forward));
    }
    return out;
  } finally {
    content.dispose();
  }
}
