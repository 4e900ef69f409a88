/**
 * The one way a scene file opens — Open scene…, a drop, Add to scene…, a published shot, the
 * player and the command-line renderer: a .glb/.gltf (with its files) through the glTF path
 * (gltfScene.ts), a splat file through splatScene.ts. Both give an `OpenedScene` whose content
 * is ordinary SceneContent, so nothing downstream needs to know which it was.
 */
import type * as THREE from 'three';
import { isSplatOrPointFileName } from '../../../headless/splat/sceneFormat';
import { openGltfFiles, SceneOpenError, type ChosenFile, type OpenedScene } from './gltfScene';
import { openSplatFile, type OpenProgress } from './splatScene';

export type { OpenProgress };

const quiet: OpenProgress = { reading: () => undefined, step: () => undefined };

/** True when the chosen files are one splat or point-cloud file (read whole, with progress). */
export function isSplatChoice(files: readonly ChosenFile[]): boolean {
  return files.length === 1 && isSplatOrPointFileName(files[0]!.file.name);
}

/** Opens the scene among `files`; throws a SceneOpenError (user-facing) or LoadCancelled. */
export async function openSceneFiles(files: readonly ChosenFile[], renderer: THREE.WebGLRenderer, progress: OpenProgress = quiet): Promise<OpenedScene> {
  if (isSplatChoice(files)) return openSplatFile(files[0]!.file, renderer, progress);
  const splats = files.filter((f) => isSplatOrPointFileName(f.file.name));
  if (splats.length > 0 && !files.some((f) => /\.(glb|gltf)$/i.test(f.file.name))) {
    throw new SceneOpenError(null, `Choose one splat or point-cloud file at a time (you chose ${splats.length} with ${files.length - splats.length} other files); Add to scene… adds more to the open scene.`);
  }
  progress.step('Reading the glTF…');
  return openGltfFiles(files, renderer);
}
