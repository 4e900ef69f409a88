/**
 * The recorded camera path as a ghost beside the fitted one while "Import camera path…" is
 * open: the recorded eye positions as a thin white line with a dot per second, drawn over
 * the scene and under the main path (web/browser/render's CameraRelativePath keeps it exact at every
 * scale, like the ghosts of Compare).
 */
import * as THREE from 'three';
import { CameraRelativePath } from '../../render/index';
import type { OverlayLayer } from '../viewport/viewport';
import type { Recording } from '../../../headless/import/recording';

const GHOST_COLOR = 0xf2f4f8;
const LINE_OPACITY = 0.75;
/** Below the main path's render orders (2–5 in pathOverlay.ts) and the Compare ghosts'. */
const RENDER_ORDER = 0.1;

export class RecordedGhost {
  private readonly group = new THREE.Group();
  private line: CameraRelativePath | null = null;
  private dots: CameraRelativePath | null = null;
  readonly layer: OverlayLayer = {
    object: this.group,
    update: (camera) => {
      this.line?.update(camera);
      this.dots?.update(camera);
    },
  };

  constructor() {
    this.group.name = 'recorded-camera-path';
  }

  /** Shows `rec`'s eye path; null hides it. */
  show(rec: Recording | null): void {
    for (const path of [this.line, this.dots]) {
      if (!path) continue;
      this.group.remove(path.object);
      path.dispose();
    }
    this.line = this.dots = null;
    if (!rec) return;
    const eyes = rec.frames.flatMap((f) => f.eye);
    const perSecond = Math.max(1, Math.round(rec.fps));
    const line = new CameraRelativePath({ color: GHOST_COLOR, dotSizePx: 1 });
    const dots = new CameraRelativePath({ color: GHOST_COLOR, dotSizePx: 5 });
    line.setVisible(true, false);
    dots.setVisible(false, true);
    line.setPositions(eyes, 3, 0);
    dots.setPositions(eyes, 3 * perSecond, 0);
    for (const [path, opacity] of [[line, LINE_OPACITY], [dots, 1]] as const) {
      path.object.traverse((child) => {
        const material = (child as THREE.Line).material as THREE.Material | undefined;
        if (material) Object.assign(material, { depthTest: false, transparent: true, opacity, toneMapped: false });
        child.renderOrder = RENDER_ORDER;
      });
      this.group.add(path.object);
    }
    this.line = line;
    this.dots = dots;
  }
}
