/**
 * The sample-scene catalogue served from public/scenes/: index.json lists the
 * scenes, <id>.json holds a manifest with the initial view and the default
 * document (validated with web/headless/model's parseDocument).
 */

import { parseDocument, type CameraDocument, type CameraView, type Vec3 } from '../../../headless/model/document';

export interface SceneListing {
  id: string;
  name: string;
  description: string;
}

export interface SceneManifest extends SceneListing {
  units: string;
  initialView: CameraView;
  document: CameraDocument;
}

const BASE = `${import.meta.env.BASE_URL ?? '/'}scenes/`;

async function fetchJson(url: string, what: string): Promise<unknown> {
  let response: Response;
  try {
    response = await fetch(url);
  } catch {
    throw new Error(`Could not download ${what} (${url}); check the connection to the dev server.`);
  }
  if (!response.ok) throw new Error(`Could not download ${what} (${url}): HTTP ${response.status}.`);
  try {
    return await response.json();
  } catch {
    throw new Error(`${what} (${url}) is not valid JSON.`);
  }
}

const isRecord = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);
const isVec3 = (v: unknown): v is Vec3 => Array.isArray(v) && v.length === 3 && v.every((x) => typeof x === 'number' && Number.isFinite(x));

/** The list of sample scenes, in menu order. */
export async function loadSceneIndex(): Promise<SceneListing[]> {
  const raw = await fetchJson(`${BASE}index.json`, 'the scene list');
  const list = Array.isArray(raw) ? raw : isRecord(raw) && Array.isArray(raw.scenes) ? raw.scenes : null;
  if (!list) throw new Error('The scene list (scenes/index.json) must be an array of { id, name, description }.');
  return list.filter(isRecord).filter((s) => typeof s.id === 'string' && typeof s.name === 'string').map((s) => ({ id: String(s.id), name: String(s.name), description: String(s.description ?? '') }));
}

/** One scene's manifest; throws an Error naming the bad field. */
export async function loadSceneManifest(id: string): Promise<SceneManifest> {
  const raw = await fetchJson(`${BASE}${encodeURIComponent(id)}.json`, `the manifest of scene "${id}"`);
  if (!isRecord(raw)) throw new Error(`The manifest of scene "${id}" must be a JSON object.`);
  const view = raw.initialView;
  if (!isRecord(view) || !isVec3(view.eye) || !isVec3(view.poi) || !isVec3(view.up) || typeof view.fov !== 'number') {
    throw new Error(`The manifest of scene "${id}" needs initialView { eye, poi, up, fov }.`);
  }
  const parsed = parseDocument(raw.document);
  if (!parsed.ok) {
    const first = parsed.issues[0];
    throw new Error(`The default document of scene "${id}" is invalid: ${first ? `${first.path}: ${first.message}` : 'unknown problem'}.`);
  }
  return {
    id,
    name: typeof raw.name === 'string' ? raw.name : id,
    description: typeof raw.description === 'string' ? raw.description : '',
    units: typeof raw.units === 'string' ? raw.units : 'scene units',
    initialView: { eye: view.eye, poi: view.poi, up: view.up, fov: view.fov },
    document: parsed.document,
  };
}
