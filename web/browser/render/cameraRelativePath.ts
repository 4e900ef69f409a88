/**
 * A polyline with sample dots whose positions are kept in f64 and drawn
 * relative to an anchor near the camera, so it stays exact at 1e−12 and 1e17.
 *
 * The float32 vertex buffer holds `p − anchor`; the drawn object sits at
 * `anchor` (an f64 Object3D position, combined with the view on the CPU in
 * f64). A vertex's float32 error is ≤ 2^−24·|p − anchor|. `update` re-anchors
 * at the eye whenever |eye − anchor| exceeds REANCHOR_FRACTION × the eye's
 * distance to the nearest path point, so the error stays
 * ≤ 2^−24·(1 + REANCHOR_FRACTION) of the viewing distance: sub-pixel at any
 * scale. Add `object` directly to the scene (its parent must be unscaled at
 * the origin).
 */
import * as THREE from 'three';
import { dotAlphaTexture } from './dotTexture';

/** Re-anchor when the eye has moved this fraction of its distance to the path. */
export const REANCHOR_FRACTION = 0.25;

export interface PathStyle {
  color: THREE.ColorRepresentation;
  /** Dot diameter in CSS pixels (constant on screen). */
  dotSizePx: number;
}

const DEFAULT_STYLE: PathStyle = { color: 0x2f6fe0, dotSizePx: 6 };

export class CameraRelativePath {
  /** Holds the line and the dots; add to the scene. */
  readonly object = new THREE.Group();
  private readonly line: THREE.Line;
  private readonly dots: THREE.Points;
  private readonly lineMaterial: THREE.LineBasicMaterial;
  private readonly dotMaterial: THREE.PointsMaterial;
  private positions = new Float64Array(0);
  private readonly anchorPoint = new THREE.Vector3();
  private anchored = false;

  constructor(style: Partial<PathStyle> = {}) {
    const { color, dotSizePx } = { ...DEFAULT_STYLE, ...style };
    this.lineMaterial = new THREE.LineBasicMaterial({ color });
    this.dotMaterial = new THREE.PointsMaterial({ color, size: dotSizePx, sizeAttenuation: false, alphaMap: dotAlphaTexture(), alphaTest: 0.5 });
    const geometry = new THREE.BufferGeometry();
    this.line = new THREE.Line(geometry, this.lineMaterial);
    this.dots = new THREE.Points(geometry, this.dotMaterial);
    this.object.name = 'camera-relative-path';
    this.object.add(this.line, this.dots);
  }

  /** Number of points currently held. */
  get count(): number {
    return this.positions.length / 3;
  }

  /** The current anchor (scene units); the float32 vertices are relative to it. */
  get anchor(): THREE.Vector3 {
    return this.anchorPoint.clone();
  }

  /**
   * Takes point i's xyz from `values[offset + i·stride ..]` (f64, scene units),
   * e.g. the core's samples with stride 13 and offset 1 (eye) or 4 (POI).
   * Keeps an f64 copy; the next `update` writes the vertices.
   */
  setPositions(values: ArrayLike<number>, stride = 3, offset = 0): void {
    if (!(stride >= 3) || offset < 0 || offset + 3 > stride) {
      throw new Error(`CameraRelativePath.setPositions: stride ${stride} / offset ${offset} do not fit an xyz triple`);
    }
    const count = Math.floor((values.length - offset + (stride - 3)) / stride);
    const packed = new Float64Array(Math.max(0, count) * 3);
    // Indices below are < values.length by the choice of count.
    for (let i = 0; i < count; i++) {
      const j = offset + i * stride;
      packed[3 * i] = values[j]!;
      packed[3 * i + 1] = values[j + 1]!;
      packed[3 * i + 2] = values[j + 2]!;
    }
    this.positions = packed;
    this.anchored = false;
    const geometry = this.line.geometry;
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(packed.length), 3));
  }

  /**
   * Replaces points `first..last` (inclusive; same layout as the last
   * `setPositions`, same point count) and uploads only their vertices (a
   * BufferAttribute update range), so an edit of part of a long path costs
   * what it touches. The bounding sphere grows to hold the new points.
   */
  updatePositions(values: ArrayLike<number>, stride: number, offset: number, first: number, last: number): void {
    const p = this.positions;
    const attribute = this.line.geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
    if (!attribute || first < 0 || last >= this.count || last < first) {
      throw new Error(`CameraRelativePath.updatePositions: points ${first}..${last} are not within the ${this.count} held`);
    }
    for (let i = first; i <= last; i++) {
      const j = offset + i * stride;
      p[3 * i] = values[j]!;
      p[3 * i + 1] = values[j + 1]!;
      p[3 * i + 2] = values[j + 2]!;
    }
    if (!this.anchored) return; // the next update() writes every vertex
    const out = attribute.array as Float32Array;
    const a = this.anchorPoint;
    const sphere = this.line.geometry.boundingSphere;
    const point = new THREE.Vector3();
    for (let i = first; i <= last; i++) {
      out[3 * i] = p[3 * i]! - a.x;
      out[3 * i + 1] = p[3 * i + 1]! - a.y;
      out[3 * i + 2] = p[3 * i + 2]! - a.z;
      sphere?.expandByPoint(point.set(out[3 * i]!, out[3 * i + 1]!, out[3 * i + 2]!));
    }
    attribute.addUpdateRange(3 * first, 3 * (last - first + 1));
    attribute.needsUpdate = true;
  }

  setColor(color: THREE.ColorRepresentation): void {
    this.lineMaterial.color.set(color);
    this.dotMaterial.color.set(color);
  }

  /** Dot diameter in CSS pixels. */
  setDotSize(px: number): void {
    this.dotMaterial.size = px;
  }

  setVisible(line: boolean, dots: boolean): void {
    this.line.visible = line;
    this.dots.visible = dots;
  }

  /** Call once per frame before rendering; re-anchors at the eye when needed. */
  update(camera: THREE.Camera): void {
    if (this.count === 0) return;
    const eye = camera.getWorldPosition(new THREE.Vector3());
    const nearest = this.nearestDistance(eye);
    if (!this.anchored || eye.distanceTo(this.anchorPoint) > REANCHOR_FRACTION * nearest) this.reanchor(eye);
  }

  /** Writes `p − anchor` for every point and moves the object to `anchor`. */
  reanchor(anchor: THREE.Vector3): void {
    this.anchorPoint.copy(anchor);
    this.anchored = true;
    const attribute = this.line.geometry.getAttribute('position') as THREE.BufferAttribute;
    const out = attribute.array as Float32Array;
    const p = this.positions;
    for (let i = 0; i < p.length; i += 3) {
      out[i] = p[i]! - anchor.x;
      out[i + 1] = p[i + 1]! - anchor.y;
      out[i + 2] = p[i + 2]! - anchor.z;
    }
    attribute.clearUpdateRanges(); // the whole buffer goes up, not only ranges of earlier partial updates
    attribute.needsUpdate = true;
    this.line.geometry.computeBoundingSphere();
    this.object.position.copy(anchor);
    this.object.updateMatrixWorld(true);
  }

  /** The float32 vertex values as uploaded (relative to `anchor`). */
  relativeVertices(): Float32Array {
    const attribute = this.line.geometry.getAttribute('position') as THREE.BufferAttribute | undefined;
    return attribute ? (attribute.array as Float32Array) : new Float32Array(0);
  }

  dispose(): void {
    this.line.geometry.dispose();
    this.lineMaterial.dispose();
    this.dotMaterial.alphaMap?.dispose();
    this.dotMaterial.dispose();
    this.object.removeFromParent();
  }

  private nearestDistance(eye: THREE.Vector3): number {
    const p = this.positions;
    let best = Infinity;
    for (let i = 0; i < p.length; i += 3) {
      const d = (p[i]! - eye.x) ** 2 + (p[i + 1]! - eye.y) ** 2 + (p[i + 2]! - eye.z) ** 2;
      if (d < best) best = d;
    }
    return Math.sqrt(best);
  }
}
