/**
 * The spatial index behind point picking and chunked drawing: a k-d tree over the points,
 * built by reordering them in place (median split on the longest axis of each node's box,
 * Hoare quickselect), so every node is one contiguous range of the arrays. Leaves hold at most
 * LEAF_POINTS points; build O(n log n), memory 7 f64 + 3 int32 per node (≈ 2n / LEAF_POINTS nodes).
 *
 * Picking (`pickInCone`) asks for the point nearest along a ray among those whose angle from the
 * ray is within a threshold: a best-first walk over the nodes by their nearest possible distance
 * along the ray, rejecting nodes whose bounding sphere lies outside the cone, visiting leaves only
 * until no remaining node can hold a nearer hit. A pick visits O(log n + hits near the ray) points.
 */

/** Most points in a leaf. */
export const LEAF_POINTS = 64;

export interface PointTree {
  /** Per node: min x, y, z, max x, y, z (f64, scene units). */
  boxes: Float64Array;
  /** Per node: first point, end point (exclusive) in the reordered arrays. */
  ranges: Uint32Array;
  /** Per node: left child index or −1 for a leaf (the right child is `right[i]`). */
  left: Int32Array;
  right: Int32Array;
  nodeCount: number;
}

/** A per-point array reordered with the points (e.g. colours, 3 bytes per point). */
export interface PointAttribute { array: Uint8Array | Float32Array; itemSize: number }

/**
 * Builds the tree over `positions` (x, y, z per point), reordering `positions` and every array
 * of `attributes` in place. Preconditions: every coordinate finite.
 */
export function buildPointTree(positions: Float64Array, count: number, attributes: readonly PointAttribute[] = []): PointTree {
  const capacity = Math.max(1, 2 * Math.ceil(count / LEAF_POINTS) * 2);
  const boxes = new Float64Array(capacity * 6);
  const ranges = new Uint32Array(capacity * 2);
  const left = new Int32Array(capacity).fill(-1);
  const right = new Int32Array(capacity).fill(-1);
  let nodeCount = 0;
  // Attributes follow through one permutation applied at the end (cheaper than swapping each in the hot loop).
  const order = attributes.length > 0 ? new Uint32Array(count).map((_, i) => i) : null;
  const swap = (a: number, b: number) => {
    const a3 = 3 * a;
    const b3 = 3 * b;
    const x = positions[a3]!;
    const y = positions[a3 + 1]!;
    const z = positions[a3 + 2]!;
    positions[a3] = positions[b3]!;
    positions[a3 + 1] = positions[b3 + 1]!;
    positions[a3 + 2] = positions[b3 + 2]!;
    positions[b3] = x;
    positions[b3 + 1] = y;
    positions[b3 + 2] = z;
    if (order) {
      const t = order[a]!;
      order[a] = order[b]!;
      order[b] = t;
    }
  };
  /** Reorders [lo, hi) so that point k has the k-th smallest coordinate `axis` (Hoare's selection). */
  const select = (lo: number, hi: number, k: number, axis: number) => {
    let l = lo;
    let r = hi - 1;
    while (r > l) {
      const pivot = positions[3 * ((l + r) >>> 1) + axis]!;
      let i = l;
      let j = r;
      while (i <= j) {
        while (positions[3 * i + axis]! < pivot) i++;
        while (positions[3 * j + axis]! > pivot) j--;
        if (i <= j) {
          swap(i, j);
          i++;
          j--;
        }
      }
      if (k <= j) r = j;
      else if (k >= i) l = i;
      else return;
    }
  };
  const stack: number[] = [];
  const addNode = (start: number, end: number): number => {
    const id = nodeCount++;
    ranges[2 * id] = start;
    ranges[2 * id + 1] = end;
    const b = 6 * id;
    boxes.fill(Infinity, b, b + 3);
    boxes.fill(-Infinity, b + 3, b + 6);
    for (let i = start; i < end; i++) {
      for (let c = 0; c < 3; c++) {
        const v = positions[3 * i + c]!;
        if (v < boxes[b + c]!) boxes[b + c] = v;
        if (v > boxes[b + 3 + c]!) boxes[b + 3 + c] = v;
      }
    }
    stack.push(id);
    return id;
  };
  addNode(0, count);
  while (stack.length > 0) {
    const id = stack.pop()!;
    const start = ranges[2 * id]!;
    const end = ranges[2 * id + 1]!;
    if (end - start <= LEAF_POINTS) continue;
    const b = 6 * id;
    const extent = [0, 1, 2].map((c) => boxes[b + 3 + c]! - boxes[b + c]!);
    const axis = extent[0]! >= extent[1]! && extent[0]! >= extent[2]! ? 0 : extent[1]! >= extent[2]! ? 1 : 2;
    if (extent[axis] === 0) continue; // all points coincide: one (large) leaf
    const mid = (start + end) >>> 1;
    select(start, end, mid, axis);
    left[id] = addNode(start, mid);
    right[id] = addNode(mid, end);
  }
  if (order) {
    for (const { array, itemSize } of attributes) {
      const source = array.slice(0, count * itemSize);
      for (let i = 0; i < count; i++) {
        const from = order[i]! * itemSize;
        for (let c = 0; c < itemSize; c++) array[i * itemSize + c] = source[from + c]!;
      }
    }
  }
  return { boxes, ranges, left, right, nodeCount };
}

/** A ray: origin and unit direction (f64, scene units). */
export interface ConeRay { ox: number; oy: number; oz: number; dx: number; dy: number; dz: number }

/**
 * The index of the point nearest along `ray` (distance t > 0) whose angle from the ray is at
 * most `halfAngle` (radians, < π/2), or −1. `pointAt(i, out)` writes point i's position (f64)
 * into out[0..3] — the caller's storage (the tree's own order).
 */
export function pickInCone(tree: PointTree, ray: ConeRay, halfAngle: number, pointAt: (i: number, out: Float64Array) => void): number {
  if (tree.nodeCount === 0) return -1;
  const tanA = Math.tan(halfAngle);
  const tan2 = tanA * tanA;
  const sinA = Math.sin(halfAngle);
  const cosA = Math.cos(halfAngle);
  const heap = new MinHeap();
  /** Nearest possible t of node `id` if its bounding sphere meets the cone, else Infinity. */
  const nodeKey = (id: number): number => {
    const b = 6 * id;
    const { boxes } = tree;
    const cx = (boxes[b]! + boxes[b + 3]!) / 2 - ray.ox;
    const cy = (boxes[b + 1]! + boxes[b + 4]!) / 2 - ray.oy;
    const cz = (boxes[b + 2]! + boxes[b + 5]!) / 2 - ray.oz;
    const radius = 0.5 * Math.hypot(boxes[b + 3]! - boxes[b]!, boxes[b + 4]! - boxes[b + 1]!, boxes[b + 5]! - boxes[b + 2]!);
    const t = cx * ray.dx + cy * ray.dy + cz * ray.dz;
    const perp = Math.sqrt(Math.max(0, cx * cx + cy * cy + cz * cz - t * t));
    // A lower bound of the sphere centre's distance to the cone (exact beside it, smaller behind the apex).
    if (perp * cosA - t * sinA > radius || t + radius <= 0) return Infinity;
    return Math.max(0, t - radius);
  };
  const p = new Float64Array(3);
  let best = -1;
  let bestT = Infinity;
  heap.push(0, nodeKey(0));
  while (heap.size > 0) {
    const key = heap.topKey();
    if (key >= bestT) break;
    const id = heap.pop();
    const l = tree.left[id]!;
    if (l >= 0) {
      for (const child of [l, tree.right[id]!]) {
        const k = nodeKey(child);
        if (k < bestT) heap.push(child, k);
      }
      continue;
    }
    for (let i = tree.ranges[2 * id]!, end = tree.ranges[2 * id + 1]!; i < end; i++) {
      pointAt(i, p);
      const vx = p[0]! - ray.ox;
      const vy = p[1]! - ray.oy;
      const vz = p[2]! - ray.oz;
      const t = vx * ray.dx + vy * ray.dy + vz * ray.dz;
      if (t <= 0 || t >= bestT) continue;
      const perp2 = vx * vx + vy * vy + vz * vz - t * t;
      if (perp2 <= tan2 * t * t) {
        best = i;
        bestT = t;
      }
    }
  }
  return best;
}

/** A binary min-heap of node ids keyed by f64. */
class MinHeap {
  private ids: number[] = [];
  private keys: number[] = [];
  get size(): number { return this.ids.length; }
  topKey(): number { return this.keys[0]!; }
  push(id: number, key: number): void {
    const { ids, keys } = this;
    let i = ids.length;
    ids.push(id);
    keys.push(key);
    while (i > 0) {
      const parent = (i - 1) >> 1;
      if (keys[parent]! <= key) break;
      ids[i] = ids[parent]!;
      keys[i] = keys[parent]!;
      i = parent;
    }
    ids[i] = id;
    keys[i] = key;
  }
  pop(): number {
    const { ids, keys } = this;
    const top = ids[0]!;
    const lastId = ids.pop()!;
    const lastKey = keys.pop()!;
    const n = ids.length;
    if (n > 0) {
      let i = 0;
      for (;;) {
        let child = 2 * i + 1;
        if (child >= n) break;
        if (child + 1 < n && keys[child + 1]! < keys[child]!) child++;
        if (keys[child]! >= lastKey) break;
        ids[i] = ids[child]!;
        keys[i] = keys[child]!;
        i = child;
      }
      ids[i] = lastId;
      keys[i] = lastKey;
    }
    return top;
  }
}
