/**
 * A sample scene's content: built procedurally (web/render/scenes), or — for the samples shipped
 * as captured files (FILE_SAMPLE_SCENES: the splat sample) — downloaded from public/scenes/ once
 * and opened exactly like a user's file (openScene.ts).
 */
import type * as THREE from 'three';
import { buildSampleScene, FILE_SAMPLE_SCENES, isFileSampleSceneId, isSampleSceneId } from '../scenes/index';
import type { SceneContent } from '../scenes/sceneContent';
import { openSceneFiles, type OpenProgress } from './openScene';

const BASE = `${import.meta.env.BASE_URL ?? '/'}scenes/`;

/** True for every sample id, built or file-backed. */
export const isKnownSampleId = (id: string): boolean => isSampleSceneId(id) || isFileSampleSceneId(id);

/** The content of sample `id`; throws an Error naming the id (unknown, or its file could not be read). */
export async function loadSampleScene(id: string, renderer: THREE.WebGLRenderer, progress?: OpenProgress): Promise<SceneContent> {
  if (!isFileSampleSceneId(id)) return buildSampleScene(id);
  const name = FILE_SAMPLE_SCENES[id];
  let response: Response;
  try {
    response = await fetch(`${BASE}${name}`);
  } catch {
    throw new Error(`Could not download the sample scene file ${name}; check the connection to the server.`);
  }
  if (!response.ok) throw new Error(`Could not download the sample scene file ${name}: HTTP ${response.status}.`);
  const file = new File([await response.blob()], name);
  return (await openSceneFiles([{ path: name, file }], renderer, progress)).content;
}
