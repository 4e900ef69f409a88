/**
 * Sample scenes: `buildSampleScene(id)` builds one procedurally (no
 * downloads). Manifests with default keyframes live in public/scenes/<id>.json.
 */
import { buildDeepZoom } from './deepZoom';
import { buildFig4Gap } from './fig4Gap';
import { buildGallery } from './gallery';
import { buildRover } from './rover';
import { buildSolar } from './solar';
import { buildStarField } from './starField';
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
  'star-field': buildStarField,
} as const satisfies Record<string, () => SceneContent>;

export type SampleSceneId = keyof typeof BUILDERS;

/** Every sample scene id, in menu order; the first is the default scene. */
export const SAMPLE_SCENE_IDS = Object.keys(BUILDERS) as readonly SampleSceneId[];

/** The scene a new document opens with. */
export const DEFAULT_SAMPLE_SCENE_ID: SampleSceneId = 'tabletop';

/**
 * Sample scenes shipped as a captured file in public/scenes/ (made by a script in scripts/, not
 * built here): the browser opens them like a user's file (web/app/sceneLoading/sampleScene.ts).
 */
export const FILE_SAMPLE_SCENES = { garden: 'garden.spz' } as const;

export type FileSampleSceneId = keyof typeof FILE_SAMPLE_SCENES;

/** The file-backed sample ids, in menu order after the built ones. */
export const FILE_SAMPLE_SCENE_IDS = Object.keys(FILE_SAMPLE_SCENES) as readonly FileSampleSceneId[];

export function isFileSampleSceneId(id: string): id is FileSampleSceneId {
  return Object.hasOwn(FILE_SAMPLE_SCENES, id);
}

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
