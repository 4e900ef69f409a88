/**
 * Which of the files a user chose (file chooser, drop, dropped folder) is the scene, and which
 * chosen file a relative URI in it names. The rule (docs/formats.md, "Opening scenes"): the URI,
 * percent-decoded, is a path from the folder of the .gltf inside what was dropped; when no file
 * sits at that path, the one chosen file with that name is taken (a file chooser gives names
 * only, no folders).
 */
import { baseName, dirName, resolveRelative } from './uri';

export interface NamedFile {
  /** Path inside a dropped folder ('folder/scene.gltf'), or the bare name for chosen files. */
  path: string;
}

const SCENE_FILE = /\.(glb|gltf)$/i;

export function isSceneFileName(name: string): boolean {
  return SCENE_FILE.test(name);
}

/** The one .glb/.gltf among the files; throws an Error saying why there is not exactly one. */
export function pickSceneFile<F extends NamedFile>(files: readonly F[]): F {
  const scenes = files.filter((f) => isSceneFileName(f.path));
  if (scenes.length === 1) return scenes[0]!;
  if (scenes.length === 0) {
    const names = files.slice(0, 3).map((f) => `"${baseName(f.path)}"`).join(', ');
    throw new Error(files.length === 1 ? `${names} is not a glTF file; open a .glb or .gltf file.` : `None of the ${files.length} files you chose (${names}${files.length > 3 ? ', …' : ''}) is a .glb or .gltf file.`);
  }
  const names = scenes.slice(0, 4).map((f) => `"${f.path}"`).join(', ');
  throw new Error(`You chose ${scenes.length} scene files (${names}${scenes.length > 4 ? ', …' : ''}); choose one .glb or .gltf, with the files it needs.`);
}

/** Looks up the chosen file a relative URI of `scene` names (undefined when there is none). */
export function chosenFileResolver<F extends NamedFile>(files: readonly F[], scene: F): (uri: string) => F | undefined {
  const byPath = new Map(files.map((f) => [f.path, f]));
  const byName = new Map<string, F | null>();
  for (const f of files) byName.set(baseName(f.path), byName.has(baseName(f.path)) ? null : f);
  const folder = dirName(scene.path);
  return (uri) => {
    const path = resolveRelative(uri, folder);
    const exact = path === undefined ? undefined : byPath.get(path);
    if (exact) return exact;
    let name: string;
    try {
      name = baseName(decodeURIComponent(uri).replace(/\\/g, '/'));
    } catch {
      return undefined;
    }
    return byName.get(name) ?? undefined;
  };
}
