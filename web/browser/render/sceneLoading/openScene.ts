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
import { sanitizeSceneFileName } from '../../../headless/model/sceneFileName';
import { formatBytes } from '../../../headless/gltf/limits';
import { baseName } from '../../../headless/gltf/uri';
import { containsPointCloud } from '../points/pointCloudObject';

/** Splat files above this get the hint to convert them to .spz/.sog (smaller to publish, faster to open). */
const SUGGEST_COMPACT_BYTES = 100 * 1024 * 1024;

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

/**
 * What an opened file is, for the status: `"city.glb" with city.bin (radius 12.3 units).`, or
 * with the splat or point count; a big splat file gets the hint to convert it.
 */
export function describeOpenedScene(opened: OpenedScene, files: readonly ChosenFile[]): string {
  const name = sanitizeSceneFileName(opened.name);
  const r = opened.content.bounds.radius;
  const withFiles = opened.resources.length > 0 ? ` with ${listNames(opened.resources)}` : '';
  const points = containsPointCloud(opened.content.root);
  const splats = 'count' in opened.content ? `${(opened.content.count as number).toLocaleString('en-US')} ${points ? 'points' : 'splats'}, ` : '';
  const big = isSplatChoice(files) && !points && opened.file.size > SUGGEST_COMPACT_BYTES && !/\.(spz|sog)$/i.test(name) ? ` It is ${formatBytes(opened.file.size)}: converted to .spz or .sog (e.g. splat-transform in.ply out.spz) it opens and publishes several times faster.` : '';
  return `"${name}"${withFiles} (${splats}radius ${r.toPrecision(3)} units).${big}`;
}

/** "scene.bin", "scene.bin and wood.png", "scene.bin, wood.png and 3 more files". */
function listNames(paths: readonly string[]): string {
  const names = paths.map(baseName);
  if (names.length <= 2) return names.join(' and ');
  return names.length === 3 ? `${names[0]}, ${names[1]} and ${names[2]}` : `${names[0]}, ${names[1]} and ${names.length - 2} more files`;
}
