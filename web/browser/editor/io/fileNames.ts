/**
 * File names for everything the editor downloads: `<scene>-camera.<ext>`, where `<scene>` is
 * the sample-scene id, the opened file's name without its extension, or "untitled".
 * Names are reduced to a safe, portable set of characters (the scene name is user data).
 */

import type { CameraDocument } from '../../../headless/model/document';
import type { ExportFormat } from '../../../headless/export/exportDocument';

/** Longest stem we emit, characters (file systems allow 255; keep room for the suffix). */
const MAX_STEM_LENGTH = 80;

/** What a download holds: the project document itself, or one of the export formats. */
export type DownloadKind = 'document' | ExportFormat;

const SUFFIX: Record<DownloadKind, string> = {
  document: 'camera.json',
  glb: 'camera.glb',
  gltf: 'camera.gltf',
  csv: 'camera.csv',
  // The baked JSON must not look like the project JSON (Import JSON would reject it).
  json: 'camera.baked.json',
  gsc: 'camera.gsc',
  // nerfstudio's own name for the file (ns-render camera-path --camera-path-filename).
  nerfstudio: 'camera_path.json',
};

/** A portable file-name stem: letters, digits, `.`, `_`, `-`; other runs become `-`. */
export function safeStem(name: string): string {
  const cleaned = name
    .normalize('NFKD')
    .replace(/[^A-Za-z0-9._-]+/g, '-')
    .replace(/^[-.]+|[-.]+$/g, '')
    .slice(0, MAX_STEM_LENGTH);
  return cleaned === '' ? 'untitled' : cleaned;
}

/** The scene part of a file name for `doc`. */
export function sceneStem(doc: CameraDocument): string {
  const scene = doc.scene;
  if (scene.kind === 'sample') return safeStem(scene.id);
  if (scene.kind === 'file') return safeStem(scene.name.replace(/\.(glb|gltf|compressed\.ply|ply|spz|sog|pcd|ksplat|splat)$/i, ''));
  return 'untitled';
}

/** `<scene>-camera.<ext>` for a download of `kind`. */
export function downloadName(doc: CameraDocument, kind: DownloadKind): string {
  return `${sceneStem(doc)}-${SUFFIX[kind]}`;
}

/** `<scene>-<width>x<height><suffix>` for a rendered video, PNG sequence or still, e.g. `gallery-1280x720.mp4`. */
export function renderFileName(doc: CameraDocument, size: { width: number; height: number }, suffix: string): string {
  return `${sceneStem(doc)}-${size.width}x${size.height}${suffix}`;
}
