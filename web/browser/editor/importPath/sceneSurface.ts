/**
 * The scene surface along recorded view rays, for the importer's POI rule (web/headless/import/poi.ts):
 * raycast against the viewport's scene content at the probe frames, as picking does. The
 * empty stage (no scene, or a scene file not opened again) is no surface to aim at.
 */
import * as THREE from 'three';
import type { SceneContent } from '../../render/scenes/sceneContent';
import { surfaceProbes, type PoiContext } from '../../../headless/import/poi';
import type { Recording } from '../../../headless/import/recording';
import { realScene } from '../../render/sceneLoading/emptyStage';
import { surfaceDistance } from '../viewport/picking';

/** The POI context of `rec` in `content`: probed surface distances and the scene's bounds; {} without a scene. */
export function sceneContext(onScreen: SceneContent | null, rec: Recording): PoiContext {
  const content = realScene(onScreen);
  if (!content) return {};
  content.root.updateMatrixWorld(true);
  const surface: (number | null | undefined)[] = rec.frames.map(() => undefined);
  const origin = new THREE.Vector3();
  const direction = new THREE.Vector3();
  for (const i of surfaceProbes(rec.frames.length, rec.fps)) {
    const f = rec.frames[i]!;
    surface[i] = surfaceDistance(content, origin.set(...f.eye), direction.set(...f.forward));
  }
  return { surface, bounds: content.bounds };
}
