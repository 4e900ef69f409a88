/**
 * The camera view: a picture-in-picture rendering of the shot through the
 * animated camera at the playhead, at the document's output aspect, letterboxed
 * inside a fixed inset box in the main viewport's lower-right corner. It uses
 * the sampled camera exactly (eye, quaternion, vertical FOV) — the same values
 * the exporters write — and the same scene with the editing overlays hidden.
 */

import * as THREE from 'three';
import { applyPose, type SampledPose } from '../shotCamera';

/** Inset box width as a fraction of the viewport width, and its bounds (CSS px). */
const INSET_WIDTH_FRACTION = 0.32;
const INSET_MIN_WIDTH = 220;
const INSET_MAX_WIDTH = 520;
/** Aspect of the inset box; the shot is letterboxed inside it. */
const INSET_BOX_ASPECT = 16 / 9;
/** Margin from the viewport's edges, CSS px. */
export const INSET_MARGIN = 12;

export interface InsetRect {
  /** Box (with letterbox bars) and picture rectangles, CSS px from the viewport's top-left. */
  box: { x: number; y: number; width: number; height: number };
  picture: { x: number; y: number; width: number; height: number };
}

/** Where the inset box and the letterboxed picture sit inside a viewport of the given size. */
export function insetLayout(viewportWidth: number, viewportHeight: number, aspect: number): InsetRect {
  const width = Math.round(Math.min(INSET_MAX_WIDTH, Math.max(INSET_MIN_WIDTH, viewportWidth * INSET_WIDTH_FRACTION), viewportWidth - 2 * INSET_MARGIN));
  const height = Math.round(Math.min(width / INSET_BOX_ASPECT, viewportHeight * 0.5));
  const box = { x: viewportWidth - width - INSET_MARGIN, y: viewportHeight - height - INSET_MARGIN, width, height };
  let pw = width;
  let ph = width / aspect;
  if (ph > height) {
    ph = height;
    pw = height * aspect;
  }
  const picture = { x: box.x + (width - pw) / 2, y: box.y + (height - ph) / 2, width: pw, height: ph };
  return { box, picture };
}

export class CameraViewInset {
  readonly camera = new THREE.PerspectiveCamera(50, 16 / 9, 0.1, 1000);

  /** Points the inset camera at the sampled pose and output aspect. */
  setPose(pose: SampledPose, aspect: number): void {
    applyPose(this.camera, pose, aspect);
  }

  /**
   * Renders the letterboxed shot. `renderer` viewport units are CSS px (three.js
   * multiplies by the pixel ratio); y is flipped because GL counts from the bottom.
   */
  render(renderer: THREE.WebGLRenderer, scene: THREE.Scene, viewportHeight: number, rect: InsetRect): void {
    const { box, picture } = rect;
    renderer.setScissorTest(true);
    renderer.setScissor(box.x, viewportHeight - box.y - box.height, box.width, box.height);
    renderer.setViewport(box.x, viewportHeight - box.y - box.height, box.width, box.height);
    const previous = renderer.getClearColor(new THREE.Color());
    const previousAlpha = renderer.getClearAlpha();
    renderer.setClearColor(0x000000, 1);
    renderer.clear(true, true, true);
    renderer.setScissor(picture.x, viewportHeight - picture.y - picture.height, picture.width, picture.height);
    renderer.setViewport(picture.x, viewportHeight - picture.y - picture.height, picture.width, picture.height);
    renderer.setClearColor(previous, previousAlpha);
    renderer.clear(true, true, true);
    renderer.render(scene, this.camera);
    renderer.setScissorTest(false);
  }
}
