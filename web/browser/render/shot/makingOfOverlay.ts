/**
 * "Show paths and keyframes": the editor's overlays drawn into the rendered
 * shot — the eye path in blue and the POI path in red with their dots
 * (PathOverlay, camera-relative), a frustum glyph at every keyframe
 * (KeyframeGlyphs) and its label A, B, … / a, b, … as a sprite (the editor's
 * labels are HTML, which a video cannot show). Sizes are CSS pixels of the
 * frame (see web/browser/render/frameRenderer.ts REFERENCE_HEIGHT_PX).
 *
 * The paths go through the frames' own samples: dots at equal playback steps,
 * as in the editor.
 */
import * as THREE from 'three';
import type { Keyframe } from '../../../headless/model/document';
import { eyeOf, keyframeLabels } from '../../../headless/model/document';
import type { ShotOverlay } from '../frameRenderer';
import { disposeObjectTree } from '../scenes/sceneContent';
import { GLYPH_COLORS, KeyframeGlyphs } from '../overlays/keyframeGlyphs';
import { PathOverlay } from '../overlays/pathOverlay';
import { worldPerPixelAt } from '../overlays/screenScale';

/** Label height on screen, CSS px. */
const LABEL_PX = 18;
const LABEL_TEXTURE_PX = 64;

function labelSprite(text: string, color: number): THREE.Sprite {
  const canvas = document.createElement('canvas');
  canvas.width = LABEL_TEXTURE_PX;
  canvas.height = LABEL_TEXTURE_PX;
  const context = canvas.getContext('2d');
  if (context) {
    context.font = `600 ${Math.round(LABEL_TEXTURE_PX * 0.72)}px system-ui, sans-serif`;
    context.textAlign = 'center';
    context.textBaseline = 'middle';
    context.lineWidth = LABEL_TEXTURE_PX * 0.12;
    context.strokeStyle = 'rgba(0, 0, 0, 0.75)';
    context.strokeText(text, LABEL_TEXTURE_PX / 2, LABEL_TEXTURE_PX / 2);
    context.fillStyle = `#${color.toString(16).padStart(6, '0')}`;
    context.fillText(text, LABEL_TEXTURE_PX / 2, LABEL_TEXTURE_PX / 2);
  }
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthTest: false, transparent: true, toneMapped: false }));
  // Up and to the right of the eye, as the editor's labels.
  sprite.center.set(-0.35, -0.45);
  sprite.renderOrder = 12;
  return sprite;
}

export class MakingOfOverlay implements ShotOverlay {
  readonly object = new THREE.Group();
  private readonly paths = new PathOverlay();
  private readonly glyphs: KeyframeGlyphs;
  private readonly labels: THREE.Sprite[];

  /** `frames`: the shot's samples (layout SAMPLE_STRIDE); `keys` and `aspect` from the document. */
  constructor(frames: Float64Array, keys: readonly Keyframe[], aspect: number) {
    this.object.name = 'making-of-overlay';
    this.paths.setSamples(frames);
    // The glyphs' HTML labels go to a detached element; the sprites below stand in for them.
    this.glyphs = new KeyframeGlyphs(document.createElement('div'), () => undefined);
    this.glyphs.setKeyframes(keys, aspect, null);
    const names = keyframeLabels(keys);
    this.labels = keys.map((k) => {
      const sprite = labelSprite(names.get(k.id) ?? '?', k.origin === 'inserted' ? GLYPH_COLORS.inserted : GLYPH_COLORS.user);
      sprite.position.set(...eyeOf(k));
      return sprite;
    });
    this.object.add(this.paths.group, this.glyphs.group, ...this.labels);
  }

  update(camera: THREE.PerspectiveCamera, widthPx: number, heightPx: number): void {
    this.paths.update(camera, heightPx);
    this.glyphs.update(camera, widthPx, heightPx);
    for (const label of this.labels) {
      label.scale.setScalar(worldPerPixelAt(camera, label.position, heightPx) * LABEL_PX);
      label.updateMatrixWorld();
    }
  }

  /** Frees the overlay's geometries, materials and textures. */
  dispose(): void {
    disposeObjectTree(this.object);
  }
}
