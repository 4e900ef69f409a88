/**
 * Opening a Gaussian-splat file (or a plain point cloud: .ply without Gaussians, .pcd — built by
 * web/browser/render/points/pointCloud.ts) as the scene: the file is read (with progress), checked by its
 * content (web/splat/sceneFormat.ts: the format, a truncated file, the limits), SPZ v4 rewritten
 * as v3 for Spark (web/splat/spz.ts), then decoded by Spark (web/render/splats/splatContent.ts).
 * Identified in the document like a glTF: the file's name and SHA-256.
 */
import type * as THREE from 'three';
import { inspectSplatOrPointFile, type SplatFormat } from '../../../headless/splat/sceneFormat';
import { spzV4ToV3 } from '../../../headless/splat/spz';
import { buildSplatContent, SplatFileType } from '../splats/splatContent';
import { errorMessage } from '../../../headless/model/errors';
import { MAX_SPLAT_FILE_BYTES } from '../../../headless/splat/limits';
import { formatBytes } from '../../../headless/gltf/limits';
import { SceneOpenError, sha256Hex, type OpenedScene } from './gltfScene';
import { LoadCancelled, readFileWithProgress } from './readFile';
import { pointCloudFromFile } from '../points/pointCloud';
import { pointCloudContent } from '../points/pointCloudScene';

/** Spark's name for each of our formats (a .compressed.ply is a PLY to Spark). */
const SPARK_TYPE: Record<SplatFormat, SplatFileType> = {
  ply: SplatFileType.PLY,
  'compressed-ply': SplatFileType.PLY,
  spz: SplatFileType.SPZ,
  splat: SplatFileType.SPLAT,
  ksplat: SplatFileType.KSPLAT,
  sog: SplatFileType.PCSOGSZIP,
};

export interface OpenProgress {
  reading(loaded: number, total: number): void;
  step(text: string): void;
  signal?: AbortSignal;
}

/** Opens a splat file; throws a SceneOpenError (user-facing message) or LoadCancelled. */
export async function openSplatFile(file: File, _renderer: THREE.WebGLRenderer, progress: OpenProgress): Promise<OpenedScene> {
  const name = file.name;
  const fail = (error: unknown): never => {
    if (error instanceof LoadCancelled || error instanceof SceneOpenError) throw error;
    throw new SceneOpenError(name, errorMessage(error));
  };
  if (file.size > MAX_SPLAT_FILE_BYTES) throw new SceneOpenError(name, `It is ${formatBytes(file.size)}; the editor opens splat and point files of at most ${formatBytes(MAX_SPLAT_FILE_BYTES)}. Convert it to .spz or .sog (splat-transform in.ply out.spz), which is several times smaller.`);
  let bytes: Uint8Array;
  try {
    bytes = await readFileWithProgress(file, (loaded, total) => progress.reading(loaded, total), progress.signal);
  } catch (error) {
    return fail(error);
  }
  try {
    const kind = inspectSplatOrPointFile(name, bytes);
    if (kind.kind === 'gltf') throw new Error('It is a glTF file, not Gaussian splats or points.');
    const sha256 = await sha256Hex(bytes);
    if (progress.signal?.aborted) throw new LoadCancelled();
    if (kind.kind === 'points') {
      progress.step('Building the point cloud…');
      const whole = bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength ? bytes.buffer : bytes.slice().buffer;
      const content = pointCloudContent(pointCloudFromFile(whole as ArrayBuffer, name));
      return { content, file, name, sha256, resources: [] };
    }
    progress.step(`Decoding ${kind.count.toLocaleString('en-US')} splats…`);
    const sparkBytes = kind.format === 'spz' && kind.spzVersion === 4 ? spzV4ToV3(bytes) : bytes;
    const content = await buildSplatContent(sparkBytes, SPARK_TYPE[kind.format], name);
    if (progress.signal?.aborted) {
      content.dispose();
      throw new LoadCancelled();
    }
    return { content, file, name, sha256, resources: [] };
  } catch (error) {
    return fail(error);
  }
}
