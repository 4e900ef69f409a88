/**
 * The scene a shot plays in: its sample scene, built in the page; the scene file it was made
 * for (a File, or a URL fetched once) opened as "Open scene…" opens it, and checked against
 * the SHA-256 the document names; otherwise the empty stage, with a note saying why. The
 * files added to the scene (`scene.parts`) are opened the same way and shown with it in one
 * CombinedScene; a part the player was not given (a link cannot carry files) is named in the note.
 */
import type * as THREE from 'three';
import type { CameraDocument } from '../../headless/model/document';
import { errorMessage } from '../../headless/model/errors';
import type { SceneContent } from '../render/scenes/sceneContent';
import { buildEmptyStage, realScene } from '../render/sceneLoading/emptyStage';
import { openSceneFiles } from '../render/sceneLoading/openScene';
import { isKnownSampleId, loadSampleScene } from '../render/sceneLoading/sampleScene';
import { CombinedScene } from '../render/scenes/combinedScene';
import { scenePartsOf } from '../../headless/model/document';

export interface PlayerScene {
  content: SceneContent;
  /** Why the shot plays without its scene, or null. */
  note: string | null;
}

async function fileFrom(scene: File | string, name: string): Promise<File> {
  if (typeof scene !== 'string') return scene;
  const response = await fetch(scene);
  if (!response.ok) throw new Error(`the scene could not be downloaded (HTTP ${response.status})`);
  return new File([await response.blob()], name);
}

/** The content for `doc`'s scene; `scene` is the file a file scene needs, `parts` the files added to it. Never throws. */
export async function playerScene(doc: CameraDocument, scene: File | string | null, renderer: THREE.WebGLRenderer, parts: readonly (File | string)[] = []): Promise<PlayerScene> {
  const base = await baseScene(doc, scene, renderer);
  const wanted = scenePartsOf(doc.scene);
  if (wanted.length === 0 || !realScene(base.content)) return base;
  const combined = new CombinedScene(base.content);
  const problems: string[] = [];
  const given = await Promise.all(
    parts.map(async (p, i) => {
      try {
        const file = await fileFrom(p, wanted[i]?.name ?? `part ${i + 1}`);
        return await openSceneFiles([{ path: file.name, file }], renderer);
      } catch (error) {
        problems.push(`an added file could not be opened: ${errorMessage(error)}`);
        return null;
      }
    }),
  );
  for (const opened of given) {
    if (!opened) continue;
    if (wanted.some((w) => w.sha256 === opened.sha256) && !combined.has(opened.sha256)) combined.add(opened.sha256, opened.content);
    else opened.content.dispose();
  }
  const missing = wanted.filter((w) => !combined.has(w.sha256)).map((w) => `"${w.name}"`);
  if (missing.length > 0) problems.push(`the shot's added file${missing.length === 1 ? '' : 's'} ${missing.join(', ')} ${missing.length === 1 ? 'is' : 'are'} not shown (a link cannot carry files; open the shot in the editor and add ${missing.length === 1 ? 'it' : 'them'} with Add to scene…)`);
  const note = [base.note, problems.length > 0 ? `${problems.join('; ')}.` : null].filter((n) => n !== null).join(' ');
  return { content: combined, note: note === '' ? null : note.charAt(0).toUpperCase() + note.slice(1) };
}

async function baseScene(doc: CameraDocument, scene: File | string | null, renderer: THREE.WebGLRenderer): Promise<PlayerScene> {
  const ref = doc.scene;
  if (ref.kind === 'sample') {
    if (isKnownSampleId(ref.id)) {
      try {
        return { content: await loadSampleScene(ref.id, renderer), note: null };
      } catch (error) {
        return { content: buildEmptyStage(), note: `The sample scene "${ref.id}" could not be loaded: ${errorMessage(error)}` };
      }
    }
    return { content: buildEmptyStage(), note: `The shot was made for the sample scene "${ref.id}", which this player does not have.` };
  }
  if (ref.kind === 'none') return { content: buildEmptyStage(), note: null };
  if (!scene) return { content: buildEmptyStage(), note: `The shot was made for the scene file "${ref.name}", which a link cannot carry; open the shot in the editor and open that file with Open scene….` };
  try {
    const file = await fileFrom(scene, ref.name);
    const opened = await openSceneFiles([{ path: file.name, file }], renderer);
    if (opened.sha256 !== ref.sha256) {
      opened.content.dispose();
      return { content: buildEmptyStage(), note: `The scene file "${file.name}" is not the one the shot was made for (its checksum differs).` };
    }
    return { content: opened.content, note: null };
  } catch (error) {
    return { content: buildEmptyStage(), note: `The scene "${ref.name}" could not be opened: ${errorMessage(error)}` };
  }
}
