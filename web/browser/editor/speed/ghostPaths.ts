/**
 * Ghost paths for "Compare": the eye paths of the other interpolation methods in
 * the main viewport, each in its own hue (methodStyles.ts), a thin translucent
 * line plus small dots at equal playback steps (so their bunching shows where that
 * method would rush or crawl). web/browser/render's CameraRelativePath keeps them exact at
 * every scale, like the main path. Drawn over the scene, under the main path.
 */
import * as THREE from 'three';
import type { Method } from '../../../headless/model/document';
import { CameraRelativePath } from '../../render/index';
import { SAMPLE, SAMPLE_STRIDE, sampleCount } from '../../../headless/core/layout';
import type { MethodCurve } from '../../../headless/analysis/compare';
import { GHOST_COLORS } from './methodStyles';

/** Dots per ghost path (equal playback steps). */
const GHOST_DOTS = 64;
const GHOST_LINE_OPACITY = 0.8;
/**
 * Dot diameter (CSS px) and render order per method: baselines often share one eye path
 * (linear eye interpolation), so smaller dots draw on top of larger ones and each hue stays
 * visible; all below the main path's render orders (2–5 in pathOverlay.ts).
 */
const GHOST_DOTS_STYLE: Readonly<Record<Method, { px: number; order: number }>> = {
  optflowcam: { px: 6, order: 0.2 },
  linear: { px: 7, order: 0.4 },
  transformation: { px: 5, order: 0.6 },
  'euclidean-catmull-rom': { px: 3, order: 0.8 },
};

interface Ghost {
  line: CameraRelativePath;
  dots: CameraRelativePath;
}

export class GhostPaths {
  readonly object = new THREE.Group();
  private readonly ghosts = new Map<Method, Ghost>();

  constructor() {
    this.object.name = 'ghost-paths';
  }

  /** Shows the eye paths of `curves` except `current` (the main path); [] hides all. */
  setCurves(curves: readonly MethodCurve[], current: Method): void {
    for (const ghost of this.ghosts.values()) {
      ghost.line.dispose();
      ghost.dots.dispose();
    }
    this.ghosts.clear();
    for (const curve of curves) {
      if (curve.method === current || sampleCount(curve.samples) < 2) continue;
      const color = GHOST_COLORS[curve.method];
      const line = new CameraRelativePath({ color, dotSizePx: 1 });
      const style = GHOST_DOTS_STYLE[curve.method];
      const dots = new CameraRelativePath({ color, dotSizePx: style.px });
      line.setVisible(true, false);
      dots.setVisible(false, true);
      line.setPositions(curve.samples, SAMPLE_STRIDE, SAMPLE.eye);
      const every = Math.max(1, Math.floor(sampleCount(curve.samples) / GHOST_DOTS));
      dots.setPositions(curve.samples, SAMPLE_STRIDE * every, SAMPLE.eye);
      for (const [path, opacity] of [[line, GHOST_LINE_OPACITY], [dots, 1]] as const) {
        path.object.traverse((child) => {
          const material = (child as THREE.Line).material as THREE.Material | undefined;
          if (material) Object.assign(material, { depthTest: false, transparent: true, opacity, toneMapped: false });
          child.renderOrder = style.order;
        });
        this.object.add(path.object);
      }
      line.object.name = `ghost-path-${curve.method}`;
      this.ghosts.set(curve.method, { line, dots });
    }
  }

  /** Methods currently drawn. */
  get methods(): Method[] {
    return [...this.ghosts.keys()];
  }

  /** Per frame: camera-relative re-anchoring. */
  update(camera: THREE.Camera): void {
    for (const ghost of this.ghosts.values()) {
      ghost.line.update(camera);
      ghost.dots.update(camera);
    }
  }
}
