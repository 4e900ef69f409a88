/**
 * Point clouds from files: `.ply` (x/y/z, optional colour; ascii, binary little and big endian)
 * and `.pcd` (ascii, binary, binary_compressed), as one `PointCloud` — an ordinary three.js object
 * for the scene plus bounds and picking. Limits (file bytes, point count, decoded memory) are in
 * limits.ts and are checked from the header before decoding.
 */
import type * as THREE from 'three';
import { checkFileBytes } from './limits';
import { buildPointCloud } from './pointCloudObject';
import { readPcdPoints } from './pcdPoints';
import { readPlyPoints } from './plyPoints';

export interface PointCloud {
  /** Add this to the scene: chunks of points, each with its own origin (camera-relative precision). */
  object: THREE.Object3D;
  /** Points drawn (points without a finite position are left out). */
  count: number;
  /** Axis-aligned bounds of the points, scene units. */
  bounds: THREE.Box3;
  /** Typical distance between neighbouring points, scene units (the points' world size). */
  spacing: number;
  /**
   * The point nearest along `ray` among those within PICK_RADIUS_PX screen pixels of it
   * (`pixelAngle`: the angle one screen pixel subtends, radians), or null. Uses the k-d tree.
   */
  pick(ray: THREE.Ray, pixelAngle: number): THREE.Vector3 | null;
  /** Frees the GPU buffers and the index. Call once, after removing `object` from its scene. */
  dispose(): void;
}

/** The file name extensions `pointCloudFromFile` reads. */
export const POINT_CLOUD_EXTENSIONS = ['.ply', '.pcd'] as const;

/**
 * Reads a point cloud from the bytes of `fileName` (its extension chooses the reader). Throws an
 * Error whose message is for the user: a wrong or damaged file, truncation, or a limit passed
 * (the message names the limit).
 */
export function pointCloudFromFile(bytes: ArrayBuffer, fileName: string): PointCloud {
  checkFileBytes(fileName, bytes.byteLength);
  const extension = fileName.toLowerCase().match(/\.[^.]*$/)?.[0] ?? '';
  if (extension === '.ply') return buildPointCloud(readPlyPoints(bytes, fileName), fileName);
  if (extension === '.pcd') return buildPointCloud(readPcdPoints(bytes, fileName), fileName);
  throw new Error(`${fileName}: point clouds open from ${POINT_CLOUD_EXTENSIONS.join(' or ')} files.`);
}
