/**
 * Turns decoded points into a `PointCloud`: drops points without a finite position, builds the
 * k-d tree (pointIndex.ts), cuts it into draw chunks of at most CHUNK_POINTS points, each a
 * THREE.Points whose object position is the chunk's centre (f64) and whose vertices are
 * float32 offsets from it. three.js forms modelViewMatrix on the CPU in f64, so a cloud 1e7
 * units from the origin draws with the precision of its chunk's size, not of 1e7 (no jitter).
 */
import * as THREE from 'three';
import type { DecodedPoints } from './decodedPoints';
import { buildPointTree, type ConeRay, pickInCone, type PointAttribute, type PointTree } from './pointIndex';
import type { PointCloud } from './pointCloud';
import { pointMaterial, trackPixelRatio, type PointMaterialOptions } from './pointMaterial';

/** Most points in one draw chunk. */
export const CHUNK_POINTS = 32768;
/** A point is hit when the ray passes within this many screen pixels of it. */
export const PICK_RADIUS_PX = 4;

/** How a cloud draws; default: opaque round dots sized from the cloud's own point spacing. */
export interface PointStyle extends Partial<Omit<PointMaterialOptions, 'vertexColors' | 'sizeAttribute'>> {
  /** Per-point world diameters (multiplied by `worldSize`, default 1 then). */
  sizes?: Float32Array;
  /** Per-point sRGB colours, a fallback when the points have none. */
  color?: THREE.ColorRepresentation;
}

const chunkObjects = new WeakSet<THREE.Object3D>();

/** True when `root` holds a point cloud's chunks (the editor shows "Point size" then). */
export function containsPointCloud(root: THREE.Object3D): boolean {
  let found = false;
  root.traverse((object) => {
    found ||= chunkObjects.has(object);
  });
  return found;
}

/** Builds the drawable, pickable cloud. Throws a user-facing Error when no point has a finite position. */
export function buildPointCloud(points: DecodedPoints, name: string, style: PointStyle = {}): PointCloud {
  const { positions, colors, count, sizes } = compactFinite(points, style.sizes);
  if (count === 0) throw new Error(`${name} has no points with a finite position.`);
  const attributes: PointAttribute[] = [];
  if (colors) attributes.push({ array: colors, itemSize: 3 });
  if (sizes) attributes.push({ array: sizes, itemSize: 1 });
  const tree = buildPointTree(positions, count, attributes);
  const chunks = chunkRanges(tree);
  const local = new Float32Array(count * 3);
  const origins = new Float64Array(chunks.length * 3);
  const starts = new Uint32Array(chunks.length + 1);
  const spacing = pointSpacing(tree);
  const material = pointMaterial({
    worldSize: style.worldSize ?? (sizes ? 1 : spacing),
    sizeAttribute: sizes !== null,
    fadeBelowFloor: style.fadeBelowFloor,
    additive: style.additive,
    alphaMap: style.alphaMap,
    vertexColors: colors !== null,
  });
  if (!colors) material.color.set(style.color ?? 0xd8dde6);
  const root = new THREE.Group();
  root.name = `point-cloud ${name}`;
  chunks.forEach((node, k) => {
    const start = tree.ranges[2 * node]!;
    const end = tree.ranges[2 * node + 1]!;
    starts[k] = start;
    const b = 6 * node;
    const centre = [0, 1, 2].map((c) => (tree.boxes[b + c]! + tree.boxes[b + 3 + c]!) / 2);
    origins.set(centre, 3 * k);
    for (let i = start; i < end; i++) for (let c = 0; c < 3; c++) local[3 * i + c] = positions[3 * i + c]! - centre[c]!;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(local.subarray(3 * start, 3 * end), 3));
    if (colors) geometry.setAttribute('color', new THREE.BufferAttribute(colors.subarray(3 * start, 3 * end), 3, true));
    if (sizes) geometry.setAttribute('pointSize', new THREE.BufferAttribute(sizes.subarray(start, end), 1));
    const half = 0.5 * Math.hypot(tree.boxes[b + 3]! - tree.boxes[b]!, tree.boxes[b + 4]! - tree.boxes[b + 1]!, tree.boxes[b + 5]! - tree.boxes[b + 2]!);
    geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), half * 1.0001);
    geometry.boundingBox = new THREE.Box3(
      new THREE.Vector3(tree.boxes[b]! - centre[0]!, tree.boxes[b + 1]! - centre[1]!, tree.boxes[b + 2]! - centre[2]!),
      new THREE.Vector3(tree.boxes[b + 3]! - centre[0]!, tree.boxes[b + 4]! - centre[1]!, tree.boxes[b + 5]! - centre[2]!),
    );
    const chunk = new THREE.Points(geometry, material);
    chunk.position.set(centre[0]!, centre[1]!, centre[2]!);
    chunk.name = `points ${k}`;
    chunk.onBeforeRender = (renderer) => trackPixelRatio(renderer);
    // Picking goes through the tree (`pick`); three's Points.raycast would loop over every point.
    chunk.raycast = () => {};
    chunkObjects.add(chunk);
    root.add(chunk);
  });
  starts[chunks.length] = count;
  const bounds = new THREE.Box3(new THREE.Vector3(tree.boxes[0], tree.boxes[1], tree.boxes[2]), new THREE.Vector3(tree.boxes[3], tree.boxes[4], tree.boxes[5]));
  const pointAt = worldPositionReader(local, origins, starts);
  return {
    object: root,
    count,
    bounds,
    spacing,
    pick(ray, pixelAngle) {
      const cone: ConeRay = { ox: ray.origin.x, oy: ray.origin.y, oz: ray.origin.z, dx: ray.direction.x, dy: ray.direction.y, dz: ray.direction.z };
      const length = Math.hypot(cone.dx, cone.dy, cone.dz);
      if (!(length > 0) || !(pixelAngle > 0)) return null;
      cone.dx /= length;
      cone.dy /= length;
      cone.dz /= length;
      const hit = pickInCone(tree, cone, Math.min(1.5, PICK_RADIUS_PX * pixelAngle), pointAt);
      if (hit < 0) return null;
      const out = new Float64Array(3);
      pointAt(hit, out);
      return new THREE.Vector3(out[0], out[1], out[2]);
    },
    dispose() {
      root.traverse((object) => (object as THREE.Points).geometry?.dispose());
      material.alphaMap?.dispose();
      material.dispose();
    },
  };
}

/** Point i's world position = its chunk's origin + its float32 offset (what the GPU draws). */
function worldPositionReader(local: Float32Array, origins: Float64Array, starts: Uint32Array): (i: number, out: Float64Array) => void {
  let chunk = 0;
  return (i, out) => {
    if (i < starts[chunk]! || i >= starts[chunk + 1]!) {
      let lo = 0;
      let hi = starts.length - 2;
      while (lo < hi) {
        const mid = (lo + hi + 1) >>> 1;
        if (starts[mid]! <= i) lo = mid;
        else hi = mid - 1;
      }
      chunk = lo;
    }
    for (let c = 0; c < 3; c++) out[c] = origins[3 * chunk + c]! + local[3 * i + c]!;
  };
}

/** The tree nodes that become draw chunks (the first with at most CHUNK_POINTS points on each branch), in point order. */
function chunkRanges(tree: PointTree): number[] {
  const chunks: number[] = [];
  const visit = (id: number) => {
    const size = tree.ranges[2 * id + 1]! - tree.ranges[2 * id]!;
    if (size <= CHUNK_POINTS || tree.left[id]! < 0) chunks.push(id);
    else {
      visit(tree.left[id]!);
      visit(tree.right[id]!);
    }
  };
  visit(0);
  return chunks;
}

/**
 * A typical distance between neighbouring points, scene units: the median over leaves of the
 * leaf's largest extent / √(its points) (exact for a square grid on a surface; a scan is mostly surfaces).
 */
function pointSpacing(tree: PointTree): number {
  const spacings: number[] = [];
  for (let id = 0; id < tree.nodeCount; id++) {
    if (tree.left[id]! >= 0) continue;
    const n = tree.ranges[2 * id + 1]! - tree.ranges[2 * id]!;
    const b = 6 * id;
    const extent = Math.max(tree.boxes[b + 3]! - tree.boxes[b]!, tree.boxes[b + 4]! - tree.boxes[b + 1]!, tree.boxes[b + 5]! - tree.boxes[b + 2]!);
    if (n > 1 && extent > 0) spacings.push(extent / Math.sqrt(n));
  }
  if (spacings.length === 0) {
    const b = tree.boxes;
    return Math.max(Math.hypot(b[3]! - b[0]!, b[4]! - b[1]!, b[5]! - b[2]!) * 1e-3, 1e-30);
  }
  spacings.sort((a, b) => a - b);
  return spacings[spacings.length >> 1]!;
}

/** The points with a finite position (copies only when some are not). */
function compactFinite(points: DecodedPoints, sizes: Float32Array | undefined): { positions: Float64Array; colors: Uint8Array | null; sizes: Float32Array | null; count: number } {
  const { positions, colors } = points;
  let kept = 0;
  for (let i = 0; i < points.count; i++) {
    const x = positions[3 * i]!;
    const y = positions[3 * i + 1]!;
    const z = positions[3 * i + 2]!;
    if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z))) continue;
    if (kept !== i) {
      positions.copyWithin(3 * kept, 3 * i, 3 * i + 3);
      colors?.copyWithin(3 * kept, 3 * i, 3 * i + 3);
      sizes?.copyWithin(kept, i, i + 1);
    }
    kept++;
  }
  return {
    positions: positions.subarray(0, 3 * kept),
    colors: colors ? colors.subarray(0, 3 * kept) : null,
    sizes: sizes ? sizes.subarray(0, kept) : null,
    count: kept,
  };
}
