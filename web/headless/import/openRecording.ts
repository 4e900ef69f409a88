/**
 * "Import camera path…" and `npm run import`: which reader a file needs (by its name, else
 * by its first bytes) and the recordings it offers — one per animated glTF camera, one for
 * the other formats.
 */
import { DEFAULT_FOV } from '../model/document';
import { errorMessage } from '../model/errors';
import { recordBaked } from './bakedRecording';
import { readGltfAsset } from './gltfAsset';
import { listCameraChoices, noCameraReason, recordCamera } from './gltfCamera';
import { recordGsc } from './gscRecording';
import { ImportError, type Recording, type RecordingFormat } from './recording';

/** File types the importer reads, for a file chooser's `accept`. */
export const RECORDING_FILE_TYPES = '.glb,.gltf,.gsc,.csv,.json';

export interface RecordingOptions {
  /** .gsc: scene units → Gaia Sky internal units (default 1e-9, metres). */
  gscUnitScale?: number;
  /** .gsc: the vertical FOV to assume, degrees (default the editor's 50°). */
  gscFovDeg?: number;
}

export interface RecordingSource {
  format: RecordingFormat;
  /** One label per recording the file offers (glTF: each animated camera). */
  choices: string[];
  /** Reads recording `index` of `choices`. Throws ImportError. */
  record(index: number, options?: RecordingOptions): Recording;
}

function formatOf(name: string, bytes: Uint8Array): RecordingFormat {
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

/** Opens `bytes` (a file named `name`). Throws ImportError with a message naming the problem. */
export function openRecording(name: string, bytes: Uint8Array): RecordingSource {
  const format = formatOf(name, bytes);
  if (format === 'gltf') {
    const asset = readGltfAsset(bytes);
    const choices = listCameraChoices(asset);
    if (choices.length === 0) throw new ImportError(noCameraReason(asset));
    return { format, choices: choices.map((c) => c.label), record: (i) => recordCamera(asset, choices[i]!) };
  }
  const body = text(bytes, name);
  if (format === 'json' && body.includes('"optflowcam-document"')) {
    throw new ImportError(`"${name}" is a project document, not a recorded camera path; open it with Import JSON`);
  }
  const label = format === 'gsc' ? 'Gaia Sky camera path' : `Baked cameras (${format.toUpperCase()})`;
  const record = (_i: number, options: RecordingOptions = {}) =>
    format === 'gsc'
      ? recordGsc(body, name, { unitScale: options.gscUnitScale, fovDeg: options.gscFovDeg ?? DEFAULT_FOV })
      : recordBaked(body, name, format);
  record(0); // a file that is no camera path is refused here, before any dialog
  return { format, choices: [label], record };
}

/** The message for a file that cannot be imported. */
export function importFailure(name: string, error: unknown): string {
  return `"${name}" cannot be imported as a camera path: ${errorMessage(error)}.`;
}
