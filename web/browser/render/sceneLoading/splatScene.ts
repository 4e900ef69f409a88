/**
 * Opening a Gaussian-splat or point-cloud file as the scene: the file is read (with progress),
 * checked by its content (web/headless/splat/sceneFormat.ts: the format — a .ply with Gaussian
 * properties is splats, one with only positions and colours a point cloud —, a truncated file,
 * the limits); splats go to Spark (SPZ v4 rewritten as v3 first: web/headless/splat/spz.ts,
 * then web/browser/render/splats/splatContent.ts), point clouds to the points reader
 * (web/browser/render/points/pointCloudContent.ts).
 * Identified in the document like a glTF: the file's name and SHA-256.
 */
import type * as THREE from 'three';
import { inspectSplatOrPointFile, type SplatFormat } from '../../../headless/splat/sceneFormat';
import { spzV4ToV3 } from '../../../headless/splat/spz';
import { buildSplatContent, SplatFileType } from '../splats/splatContent';
import { pointCloudContent } from '../points/pointCloudContent';
import { errorMessage } from '../../../headless/model/errors';
import { MAX_SPLAT_FILE_BYTES } from '../../../headless/splat/limits';
import { formatBytes } from '../../../headless/gltf/limits';
import { SceneOpenError, sha256Hex, type OpenedScene } from './gltfScene';
import { LoadCancelled, readFileWithProgress } from './readFile';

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
    const sha256 = await sha256Hex(bytes);
    if (progress.signal?.aborted) throw new LoadCancelled();
    if (kind.kind === 'points') {
      progress.step('Building the point cloud…');
      return { content: pointCloudContent(bytes, name), file, name, sha256, resources: [] };
    }
    if (kind.kind !== 'splat') throw new Error('It is not a splat or point-cloud file.');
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
