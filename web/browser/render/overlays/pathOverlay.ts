/**
 * The sampled path in the main view: the eye path in blue and the POI path in
 * red (web/browser/render's CameraRelativePath: f64 positions drawn camera-relative),
 * dots at equal playback-time steps so their spacing shows speed (optionally
 * the eye path coloured by perceived speed: `setEyeColors`), and gap markers at
 * the times the core reports discontinuities. Drawn over the scene (no depth
 * test) so paths stay readable on light and dark content.
 */

import * as THREE from 'three';
import { CameraRelativePath } from '../index';
import { SAMPLE, SAMPLE_STRIDE, sampleCount, sampleOffset, sampleTime } from '../../../headless/core/layout';
import { worldPerPixelAt } from './screenScale';
import type { Vec3 } from '../../../headless/model/document';

export const EYE_PATH_COLOR = 0x2f7dff;
export const POI_PATH_COLOR = 0xff3b30;
export const GAP_MARKER_COLOR = 0xffd60a;
/** Where the eye path enters scene geometry. */
export const COLLISION_MARKER_COLOR = 0xff5cd6;
/** On-screen diameter of gap markers, CSS px. */
const GAP_MARKER_PX = 18;
/** At most this many dots per path: one per `ceil(samples / MAX_DOTS)` samples (equal time steps). */
const MAX_DOTS = 160;

function drawOnTop(object: THREE.Object3D, order: number): void {
  object.traverse((child) => {
    const material = (child as THREE.Mesh).material as THREE.Material | undefined;
    if (material) {
      material.depthTest = false;
      material.transparent = true;
      // Overlay colours are exact sRGB values, not scene radiance: no tone mapping.
      material.toneMapped = false;
    }
    child.renderOrder = order;
  });
}

/** RGB triples 0, n, 2n, … of `colors`, `count` of them. */
function everyNth(colors: Float32Array, n: number, count: number): Float32Array {
  const out = new Float32Array(3 * count);
  for (let i = 0; i < count; i++) out.set(colors.subarray(3 * i * n, 3 * i * n + 3), 3 * i);
  return out;
}

/**
 * Per-vertex colours on a CameraRelativePath's line and dots (they share one geometry),
 * or its plain `color` with null. The colours multiply the material colour, so it is white.
 */
function setVertexColors(path: CameraRelativePath, colors: Float32Array | null, color: number): void {
  path.object.traverse((child) => {
    const object = child as THREE.Line | THREE.Points;
    const material = object.material as THREE.LineBasicMaterial | THREE.PointsMaterial | undefined;
    if (!material || !object.geometry) return;
    if (colors) object.geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    else if (object.geometry.getAttribute('color')) object.geometry.deleteAttribute('color');
    if (material.vertexColors !== (colors !== null)) {
      material.vertexColors = colors !== null;
      material.needsUpdate = true;
    }
    material.color.set(colors ? 0xffffff : color);
  });
}

export class PathOverlay {
  readonly group = new THREE.Group();
  private readonly eyeLine = new CameraRelativePath({ color: EYE_PATH_COLOR, dotSizePx: 1 });
  private readonly poiLine = new CameraRelativePath({ color: POI_PATH_COLOR, dotSizePx: 1 });
  private readonly eyeDots = new CameraRelativePath({ color: EYE_PATH_COLOR, dotSizePx: 6 });
  private readonly poiDots = new CameraRelativePath({ color: POI_PATH_COLOR, dotSizePx: 5 });
  private readonly gapMarkers = new THREE.Group();
  private readonly collisionMarkers = new THREE.Group();
  private readonly collisionGeometry = new THREE.CircleGeometry(0.3, 4);
  private readonly collisionMaterial = new THREE.MeshBasicMaterial({ color: COLLISION_MARKER_COLOR, side: THREE.DoubleSide, depthTest: false, transparent: true, toneMapped: false });
  private readonly gapGeometry = new THREE.RingGeometry(0.32, 0.5, 32);
  private readonly gapMaterial = new THREE.MeshBasicMaterial({ color: GAP_MARKER_COLOR, side: THREE.DoubleSide, depthTest: false, transparent: true, toneMapped: false });
  private hasPath = false;
  /** Sample count the eye colours were set for (-1: plain colour). */
  private eyeColorCount = -1;
  /** Dots are every `dotEvery`-th sample. */
  private dotEvery = 1;

  constructor() {
    this.group.name = 'path-overlay';
    this.eyeLine.setVisible(true, false);
    this.poiLine.setVisible(true, false);
    this.eyeDots.setVisible(false, true);
    this.poiDots.setVisible(false, true);
    for (const path of [this.poiLine, this.poiDots, this.eyeLine, this.eyeDots]) this.group.add(path.object);
    drawOnTop(this.poiLine.object, 2);
    drawOnTop(this.poiDots.object, 3);
    drawOnTop(this.eyeLine.object, 4);
    drawOnTop(this.eyeDots.object, 5);
    this.group.add(this.gapMarkers);
    this.group.add(this.collisionMarkers);
  }

  /**
   * New samples (web/headless/core/layout.ts) from the core, or null to hide the paths.
   * With `changed`, only samples `first..last` differ from the last call (same
   * array length): only those vertices are written and uploaded.
   */
  setSamples(samples: Float64Array | null, changed: { first: number; last: number } | null = null): void {
    const wasShown = this.hasPath;
    this.hasPath = samples !== null && sampleCount(samples) >= 2;
    this.group.visible = this.hasPath;
    if (!samples || !this.hasPath) return;
    const count = sampleCount(samples);
    if (changed && wasShown && count === this.eyeLine.count) {
      if (changed.last < changed.first) return;
      this.eyeLine.updatePositions(samples, SAMPLE_STRIDE, SAMPLE.eye, changed.first, changed.last);
      this.poiLine.updatePositions(samples, SAMPLE_STRIDE, SAMPLE.poi, changed.first, changed.last);
      // Dot j is sample j·dotEvery.
      const every = this.dotEvery;
      const [first, last] = [Math.ceil(changed.first / every), Math.floor(changed.last / every)];
      if (first <= last) {
        this.eyeDots.updatePositions(samples, SAMPLE_STRIDE * every, SAMPLE.eye, first, last);
        this.poiDots.updatePositions(samples, SAMPLE_STRIDE * every, SAMPLE.poi, first, last);
      }
      return;
    }
    // Colours for another sample count would not fit the new vertices.
    if (this.eyeColorCount !== count) this.setEyeColors(null);
    this.eyeLine.setPositions(samples, SAMPLE_STRIDE, SAMPLE.eye);
    this.poiLine.setPositions(samples, SAMPLE_STRIDE, SAMPLE.poi);
    const every = Math.max(1, Math.ceil(count / MAX_DOTS));
    this.dotEvery = every;
    this.eyeDots.setPositions(samples, SAMPLE_STRIDE * every, SAMPLE.eye);
    this.poiDots.setPositions(samples, SAMPLE_STRIDE * every, SAMPLE.poi);
  }

  /**
   * Colours the eye path per sample (linear-light RGB, 3 floats per sample of the
   * last `setSamples`, e.g. web/headless/analysis speedColors), or back to plain blue with
   * null (also when the length does not fit).
   */
  setEyeColors(colors: Float32Array | null): void {
    const count = this.eyeLine.count;
    const fits = colors !== null && count > 0 && colors.length === 3 * count;
    this.eyeColorCount = fits ? count : -1;
    setVertexColors(this.eyeLine, fits ? colors : null, EYE_PATH_COLOR);
    setVertexColors(this.eyeDots, fits ? everyNth(colors, this.dotEvery, this.eyeDots.count) : null, EYE_PATH_COLOR);
  }

  /** True while the eye path shows per-sample colours. */
  get eyeColored(): boolean {
    return this.eyeColorCount > 0;
  }

  /**
   * Places gap markers on the eye path at the given times: a ring on each side
   * of the jump (the uniform samples just before and just after the gap time).
   */
  setGaps(times: readonly number[], samples: Float64Array | null): void {
    this.gapMarkers.clear();
    if (!samples || sampleCount(samples) < 2) return;
    const n = sampleCount(samples);
    const t0 = sampleTime(samples, 0);
    const t1 = sampleTime(samples, n - 1);
    for (const t of times) {
      const u = t1 > t0 ? ((t - t0) / (t1 - t0)) * (n - 1) : 0;
      const i = Math.min(n - 2, Math.max(0, Math.floor(u)));
      for (const side of [i, i + 1]) {
        const marker = new THREE.Mesh(this.gapGeometry, this.gapMaterial);
        marker.position.fromArray(samples, sampleOffset(side, 'eye'));
        marker.renderOrder = 8;
        marker.name = `gap-marker-${t}`;
        this.gapMarkers.add(marker);
      }
    }
  }

  /** Diamond markers where the eye path enters scene geometry. */
  setCollisions(points: readonly Vec3[]): void {
    this.collisionMarkers.clear();
    for (const p of points) {
      const marker = new THREE.Mesh(this.collisionGeometry, this.collisionMaterial);
      marker.position.set(p[0], p[1], p[2]);
      marker.renderOrder = 8;
      marker.name = 'collision-marker';
      this.collisionMarkers.add(marker);
    }
  }

  get gapMarkerCount(): number {
    return this.gapMarkers.children.length;
  }

  /** Per frame: camera-relative re-anchoring and screen-size gap markers facing the camera. */
  update(camera: THREE.PerspectiveCamera, heightPx: number): void {
    if (!this.hasPath) return;
    this.eyeLine.update(camera);
    this.poiLine.update(camera);
    this.eyeDots.update(camera);
    this.poiDots.update(camera);
    for (const marker of [...this.gapMarkers.children, ...this.collisionMarkers.children]) {
      marker.quaternion.copy(camera.quaternion);
      marker.scale.setScalar(worldPerPixelAt(camera, marker.position, heightPx) * GAP_MARKER_PX);
    }
  }
}
