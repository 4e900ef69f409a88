/**
 * Test-only helpers for the importers: the core's path samples in the recorded-camera layout
 * (fitRecording.ts's, re-exported), the scene surface along every recorded view ray, raycast
 * in Node against a sample scene as the editor does, and a GLB written by three.js'
 * GLTFExporter (a third-party writer, float32 accessors as every glTF).
 */
import * as THREE from 'three';
import { GLTFExporter } from 'three/examples/jsm/exporters/GLTFExporter.js';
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

/** GLTFExporter reads its output blobs with FileReader, which Node 20 lacks: the two calls it makes. */
class NodeFileReader {
  result: ArrayBuffer | string | null = null;
  onloadend: (() => void) | null = null;
  readAsArrayBuffer(blob: Blob): void {
    void blob.arrayBuffer().then((b) => ((this.result = b), this.onloadend?.()));
  }
  readAsDataURL(blob: Blob): void {
    void blob.arrayBuffer().then((b) => ((this.result = `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(b).toString('base64')}`), this.onloadend?.()));
  }
}

/** `scene` with `animations` as a binary glTF, written by three.js' GLTFExporter (in Node). */
export async function threeGlb(scene: THREE.Object3D, animations: THREE.AnimationClip[]): Promise<Uint8Array> {
  (globalThis as { FileReader?: unknown }).FileReader ??= NodeFileReader;
  return new Uint8Array((await new GLTFExporter().parseAsync(scene, { binary: true, animations })) as ArrayBuffer);
}
