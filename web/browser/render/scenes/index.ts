/**
 * Sample scenes: `buildSampleScene(id)` builds one procedurally (no
 * downloads). Manifests with default keyframes live in public/scenes/<id>.json.
 */
import { buildDeepZoom } from './deepZoom';
import { buildFig4Gap } from './fig4Gap';
import { buildGallery } from './gallery';
import { buildRover } from './rover';
import { buildSolar } from './solar';
import { buildTabletop } from './tabletop';
import type { SceneContent } from './sceneContent';

export type { SceneContent, SceneBounds } from './sceneContent';

const BUILDERS = {
  tabletop: buildTabletop,
  gallery: buildGallery,
  rover: buildRover,
  'fig4-gap': buildFig4Gap,
  'deep-zoom': buildDeepZoom,
  solar: buildSolar,
} as const satisfies Record<string, () => SceneContent>;

export type SampleSceneId = keyof typeof BUILDERS;

/** Every sample scene id, in menu order; the first is the default scene. */
export const SAMPLE_SCENE_IDS = Object.keys(BUILDERS) as readonly SampleSceneId[];

/** The scene a new document opens with. */
export const DEFAULT_SAMPLE_SCENE_ID: SampleSceneId = 'tabletop';

export function isSampleSceneId(id: string): id is SampleSceneId {
  return Object.hasOwn(BUILDERS, id);
}

/** Builds sample scene `id`. Throws an Error naming the id and the known ids if `id` is unknown. */
export function buildSampleScene(id: string): SceneContent {
  if (!isSampleSceneId(id)) {
    throw new Error(`Unknown sample scene id "${id}"; known ids: ${SAMPLE_SCENE_IDS.join(', ')}`);
  }
  return BUILDERS[id]();
}
