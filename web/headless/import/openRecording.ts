/**
 * "Import camera path…" and `npm run import`: which reader a file needs (by its name, else
 * by its first bytes) and the recordings it offers — one per animated glTF camera, one per
 * camera of a COLMAP rig, a nerfstudio camera path's baked cameras and its keyframes, one
 * for the other formats. A capture's cameras come as several files (a COLMAP model's
 * `cameras.*` + `images.*`, or its folder): {@link recordingFilesToRead} picks the files to
 * read from a folder's names, {@link openRecordingFiles} opens them.
 */
import { DEFAULT_FOV } from '../model/document';
import { errorMessage } from '../model/errors';
import { recordBaked } from './bakedRecording';
import { readGltfAsset } from './gltfAsset';
import { listCameraChoices, noCameraReason, recordCamera } from './gltfCamera';
import { recordGsc } from './gscRecording';
import { openColmap } from './colmapRecording';
import { COLMAP_MODEL_FILES } from './colmapModel';
import { isTransformsJson, recordTransforms } from './nerfstudioTransforms';
import { openNerfstudioPath } from './nerfstudioPath';
import { isNerfstudioCameraPath } from '../export/nerfstudio';
import { ImportError, type Recording, type RecordingFormat } from './recording';

/** File types the importer reads, for a file chooser's `accept` (COLMAP models: `.txt`/`.bin`). */
export const RECORDING_FILE_TYPES = '.glb,.gltf,.gsc,.csv,.json,.txt,.bin';

/** One file of a recording: its path (a dropped folder's files keep theirs, `sparse/0/images.bin`), its bytes. */
export interface RecordingFile {
  path: string;
  bytes: Uint8Array;
}

export interface RecordingOptions {
  /** .gsc: scene units → Gaia Sky internal units (default 1e-9, metres). */
  gscUnitScale?: number;
  /** .gsc: the vertical FOV to assume, degrees (default the editor's 50°). */
  gscFovDeg?: number;
  /** Captures (COLMAP, transforms.json): image i at i / fps (default 30). */
  fps?: number;
}

export interface RecordingSource {
  format: RecordingFormat;
  /** What was opened, for messages: the file's name, or a COLMAP model's folder. */
  name: string;
  /** True for a capture's cameras: no times (image i at i / fps), hand-held jitter. */
  capture: boolean;
  /** One label per recording the file offers (glTF: each animated camera). */
  choices: string[];
  /** Reads recording `index` of `choices`. Throws ImportError. */
  record(index: number, options?: RecordingOptions): Recording;
}

function formatOf(name: string, bytes: Uint8Array): 'gltf' | 'gsc' | 'csv' | 'json' {
  const ext = /\.([a-z0-9]+)$/i.exec(name)?.[1]?.toLowerCase();
  if (ext === 'glb' || ext === 'gltf') return 'gltf';
  if (ext === 'gsc' || ext === 'csv' || ext === 'json') return ext;
  const head = new TextDecoder().decode(bytes.subarray(0, 256)).trimStart();
  if (head.startsWith('glTF')) return 'gltf';
  if (head.startsWith('frame,time')) return 'csv';
  if (head.startsWith('{')) return head.includes('"asset"') ? 'gltf' : 'json';
  return 'gsc';
}

function text(bytes: Uint8Array, name: string): string {
  try {
    return new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new ImportError(`"${name}" is not a text file`);
  }
}

const baseName = (path: string) => path.replace(/\\/g, '/').split('/').pop()!;
const folderOf = (path: string) => path.replace(/\\/g, '/').split('/').slice(0, -1).join('/');
const isColmapFile = (path: string) => (COLMAP_MODEL_FILES as readonly string[]).includes(baseName(path));

/**
 * Of the files of a chosen or dropped folder (paths), the ones the importer reads: a COLMAP
 * model's cameras/images/rigs files (of the first folder, in name order, that has an images
 * file; never the large points3D or the photos), else the one camera-path file. Empty when
 * nothing there is a camera path.
 */
export function recordingFilesToRead(paths: readonly string[]): string[] {
  const images = paths.filter((p) => /^images\.(txt|bin)$/.test(baseName(p))).sort();
  if (images.length > 0) {
    const folder = folderOf(images[0]!);
    return paths.filter((p) => isColmapFile(p) && folderOf(p) === folder);
  }
  if (paths.some(isColmapFile)) return paths.filter(isColmapFile);
  const named = paths.filter((p) => /^(transforms|camera_path)\.json$/i.test(baseName(p)));
  if (named.length > 0) return [named.sort()[0]!];
  const readable = paths.filter((p) => /\.(glb|gltf|gsc|csv|json)$/i.test(p));
  return readable.length === 1 ? readable : paths.length === 1 ? [...paths] : [];
}

/** True when dropped files (paths) are a capture's cameras or a nerfstudio path for Import camera path… rather than a scene. */
export function isCameraPathDrop(paths: readonly string[]): boolean {
  return paths.some((p) => isColmapFile(p) || /^(transforms|camera_path)\.json$/i.test(baseName(p)));
}

function openColmapFiles(files: readonly RecordingFile[]): RecordingSource {
  const byName = new Map(files.filter((f) => isColmapFile(f.path)).map((f) => [baseName(f.path), f.bytes]));
  const folder = folderOf(files[0]!.path);
  const name = folder === '' ? 'COLMAP model' : folder;
  const model = openColmap(byName, name);
  model.record(0); // refused here, before any dialog
  return { format: 'colmap', name, capture: true, choices: model.choices.map((c) => c.label), record: (i, options = {}) => model.record(i, options.fps) };
}

/**
 * Opens the files of one recording: a single camera-path file, or a COLMAP model's files
 * (`cameras.*` + `images.*`, optionally `rigs.*`). Throws ImportError naming the problem.
 */
export function openRecordingFiles(files: readonly RecordingFile[]): RecordingSource {
  if (files.length === 0) throw new ImportError('no file was chosen');
  if (files.some((f) => isColmapFile(f.path))) return openColmapFiles(files);
  if (files.length > 1) throw new ImportError(`choose one camera path file, or a COLMAP model's cameras and images files (got ${files.map((f) => baseName(f.path)).join(', ')})`);
  return openRecording(baseName(files[0]!.path), files[0]!.bytes);
}

function openJson(body: string, name: string): RecordingSource | null {
  if (!/"(camera_path|transform_matrix)"/.test(body)) return null;
  let value: unknown;
  try {
    value = JSON.parse(body);
  } catch (e) {
    throw new ImportError(`the file is not valid JSON (${errorMessage(e)})`);
  }
  if (isNerfstudioCameraPath(value)) {
    const path = openNerfstudioPath(body, name);
    return { format: 'nerfstudio', name, capture: false, choices: path.choices, record: (i) => path.record(i) };
  }
  if (isTransformsJson(value)) {
    const record = (_i: number, options: RecordingOptions = {}) => recordTransforms(value, name, options.fps);
    record(0);
    return { format: 'transforms', name, capture: true, choices: ['Capture cameras (transforms.json)'], record };
  }
  return null;
}

/** Opens `bytes` (a file named `name`). Throws ImportError with a message naming the problem. */
export function openRecording(name: string, bytes: Uint8Array): RecordingSource {
  if (isColmapFile(name)) return openColmapFiles([{ path: name, bytes }]);
  if (/\.(txt|bin)$/i.test(name)) throw new ImportError(`"${baseName(name)}" is not a COLMAP model file (${COLMAP_MODEL_FILES.join(', ')})`);
  const format = formatOf(name, bytes);
  if (format === 'gltf') {
    const asset = readGltfAsset(bytes);
    const choices = listCameraChoices(asset);
    if (choices.length === 0) throw new ImportError(noCameraReason(asset));
    return { format, name, capture: false, choices: choices.map((c) => c.label), record: (i) => recordCamera(asset, choices[i]!) };
  }
  const body = text(bytes, name);
  if (format === 'json' && body.includes('"optflowcam-document"')) {
    throw new ImportError(`"${name}" is a project document, not a recorded camera path; open it with Import JSON`);
  }
  const json = format === 'json' ? openJson(body, name) : null;
  if (json) return json;
  const label = format === 'gsc' ? 'Gaia Sky camera path' : `Baked cameras (${format.toUpperCase()})`;
  const record = (_i: number, options: RecordingOptions = {}) =>
    format === 'gsc'
      ? recordGsc(body, name, { unitScale: options.gscUnitScale, fovDeg: options.gscFovDeg ?? DEFAULT_FOV })
      : recordBaked(body, name, format);
  record(0); // a file that is no camera path is refused here, before any dialog
  return { format, name, capture: false, choices: [label], record };
}

/** The message for a file that cannot be imported. */
export function importFailure(name: string, error: unknown): string {
  return `"${name}" cannot be imported as a camera path: ${errorMessage(error)}.`;
}
