/**
 * Keyframe glyphs in the main view: a small camera frustum at each keyframe's
 * eye (apex at the eye, opening towards the POI, a tick on the top edge shows
 * roll), a line to its POI for the selected one, and an HTML label A, B, … /
 * a, b, …. Glyphs keep a constant on-screen size. Each glyph's geometry is
 * O(1) and its object matrix carries the position, so three.js's f64
 * modelView product keeps it steady at any scale.
 */

import * as THREE from 'three';
import type { Keyframe } from '../../../headless/model/document';
import { eyeOf, keyframeLabels } from '../../../headless/model/document';
import { el } from '../../ui/dom';
import { projectToPixels, worldPerPixelAt } from './screenScale';

/** On-screen length of a glyph's frustum, CSS px. */
const GLYPH_SIZE_PX = 30;
/** Clicks within this many CSS px of a glyph's eye select it. */
export const GLYPH_PICK_RADIUS_PX = 16;

export const GLYPH_COLORS = {
  user: 0xb4bcff,
  inserted: 0xffb340,
  selected: 0xffd60a,
  playhead: 0x3ddc97,
} as const;

/** Unit frustum: apex at the origin looking down −Z, depth 1, with the given vertical FOV and aspect. */
export function frustumGeometry(fovDeg: number, aspect: number): THREE.BufferGeometry {
  const h = Math.tan(THREE.MathUtils.degToRad(fovDeg) / 2);
  const w = h * aspect;
  const c: number[][] = [
    [-w, -h, -1],
    [w, -h, -1],
    [w, h, -1],
    [-w, h, -1],
  ];
  const p: number[] = [];
  const seg = (a: number[], b: number[]) => p.push(...a, ...b);
  for (let i = 0; i < 4; i++) {
    seg([0, 0, 0], c[i]!);
    seg(c[i]!, c[(i + 1) % 4]!);
  }
  // Roll tick: a small triangle above the top edge.
  seg([-w * 0.35, h, -1], [0, h * 1.45, -1]);
  seg([0, h * 1.45, -1], [w * 0.35, h, -1]);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(p, 3));
  return geometry;
}

const ORIGIN = new THREE.Vector3();

/**
 * Orientation of a camera whose eye is `eyeOffset` from its POI, with `up` (three.js
 * convention: looks down −Z, towards the POI). Built from the offset itself, never from
 * two absolute points, so it is exact at any zoom.
 */
export function viewQuaternion(eyeOffset: THREE.Vector3, up: THREE.Vector3): THREE.Quaternion {
  return new THREE.Quaternion().setFromRotationMatrix(new THREE.Matrix4().lookAt(eyeOffset, ORIGIN, up));
}

interface Glyph {
  id: string;
  object: THREE.LineSegments;
  label: HTMLElement;
  eye: THREE.Vector3;
  /** Eye to POI distance, scene units. */
  poiDistance: number;
}

export class KeyframeGlyphs {
  readonly group = new THREE.Group();
  private glyphs: Glyph[] = [];
  private readonly poiLine: THREE.Line;
  private readonly materials = {
    user: new THREE.LineBasicMaterial({ color: GLYPH_COLORS.user, depthTest: false, transparent: true, toneMapped: false }),
    inserted: new THREE.LineBasicMaterial({ color: GLYPH_COLORS.inserted, depthTest: false, transparent: true, toneMapped: false }),
    selected: new THREE.LineBasicMaterial({ color: GLYPH_COLORS.selected, depthTest: false, transparent: true, toneMapped: false }),
  };

  constructor(
    private readonly labelLayer: HTMLElement,
    private readonly onLabelClick: (id: string) => void,
  ) {
    this.group.name = 'keyframe-glyphs';
    this.group.renderOrder = 10;
    const lineGeometry = new THREE.BufferGeometry();
    lineGeometry.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0, 0, 0, -1], 3));
    this.poiLine = new THREE.Line(
      lineGeometry,
      new THREE.LineDashedMaterial({ color: GLYPH_COLORS.selected, dashSize: 0.03, gapSize: 0.02, depthTest: false, transparent: true, opacity: 0.8, toneMapped: false }),
    );
    this.poiLine.computeLineDistances();
    this.poiLine.visible = false;
    this.group.add(this.poiLine);
  }

  /** Rebuilds the glyphs for the document's keyframes. */
  setKeyframes(keys: readonly Keyframe[], aspect: number, selectedId: string | null): void {
    for (const glyph of this.glyphs) {
      this.group.remove(glyph.object);
      glyph.object.geometry.dispose();
      glyph.label.remove();
    }
    const labels = keyframeLabels(keys);
    this.glyphs = keys.map((k) => {
      const eye = new THREE.Vector3(...eyeOf(k));
      const offset = new THREE.Vector3(...k.eyeOffset);
      const orientation = viewQuaternion(offset, new THREE.Vector3(...k.up));
      const selected = k.id === selectedId;
      const material = selected ? this.materials.selected : this.materials[k.origin];
      const object = new THREE.LineSegments(frustumGeometry(k.fov, aspect), material);
      object.renderOrder = 10;
      object.position.copy(eye);
      object.quaternion.copy(orientation);
      this.group.add(object);
      const text = labels.get(k.id) ?? '?';
      const label = el('button', {
        type: 'button',
        className: `glyph-label${selected ? ' selected' : ''}${k.origin === 'inserted' ? ' inserted' : ''}`,
        title: `Select keyframe ${text}`,
        'aria-label': `Select keyframe ${text} in the scene`,
        'data-testid': `glyph-${text}`,
        text,
        onclick: () => this.onLabelClick(k.id),
      });
      this.labelLayer.appendChild(label);
      return { id: k.id, object, label, eye, poiDistance: offset.length() };
    });
    const sel = this.glyphs.find((g) => g.id === selectedId);
    this.poiLine.visible = sel !== undefined;
    if (sel) {
      // The line runs along the glyph's −Z, from the eye to the POI.
      this.poiLine.position.copy(sel.eye);
      this.poiLine.quaternion.copy(sel.object.quaternion);
    }
  }

  /** Per frame: screen-size scaling and label placement. */
  update(camera: THREE.PerspectiveCamera, width: number, height: number): void {
    for (const glyph of this.glyphs) {
      glyph.object.scale.setScalar(worldPerPixelAt(camera, glyph.eye, height) * GLYPH_SIZE_PX);
      const p = projectToPixels(camera, glyph.eye, width, height);
      if (p && p.x >= -20 && p.y >= -20 && p.x <= width + 20 && p.y <= height + 20) {
        glyph.label.style.display = '';
        glyph.label.style.transform = `translate(${Math.round(p.x + 8)}px, ${Math.round(p.y - 22)}px)`;
      } else {
        glyph.label.style.display = 'none';
      }
    }
    if (this.poiLine.visible) {
      const sel = this.glyphs.find((g) => g.object.material === this.materials.selected);
      if (sel) this.poiLine.scale.setScalar(sel.poiDistance);
    }
  }

  /** The keyframe whose eye is nearest to a CSS-pixel position (within the pick radius), or null. */
  pickAt(camera: THREE.PerspectiveCamera, x: number, y: number, width: number, height: number): string | null {
    let best: string | null = null;
    let bestDistance = GLYPH_PICK_RADIUS_PX;
    for (const glyph of this.glyphs) {
      const p = projectToPixels(camera, glyph.eye, width, height);
      if (!p) continue;
      const d = Math.hypot(p.x - x, p.y - y);
      if (d <= bestDistance) {
        best = glyph.id;
        bestDistance = d;
      }
    }
    return best;
  }
}
