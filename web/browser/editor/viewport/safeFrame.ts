/**
 * The safe frame of the camera-view inset: when the render's picture has
 * another aspect than the document's, the inset shows both — the document's
 * frame and the picture the render will make (renderLook keptVerticalFov:
 * it keeps the vertical or the horizontal FOV) — by drawing the union of the
 * two and outlining the picture, dimming what lies outside it.
 */
import { el } from '../../ui/dom';
import { pictureInDocumentFrame, type RenderLook } from '../../../headless/renderOptions/renderLook';

/** The render's picture as the inset shows it. */
export interface SafeFrame {
  /** The picture's aspect (width / height). */
  aspect: number;
  keep: RenderLook['aspectKeep'];
}

/** The union of the document frame and the picture (fractions of the document frame) and the picture inside it (fractions of the union). */
export function safeFrameLayout(docAspect: number, frame: SafeFrame): { union: { width: number; height: number }; picture: { width: number; height: number } } {
  const p = pictureInDocumentFrame(docAspect, frame.aspect, frame.keep);
  const union = { width: Math.max(1, p.width), height: Math.max(1, p.height) };
  return { union, picture: { width: p.width / union.width, height: p.height / union.height } };
}

/** The outline element (kept inside the inset frame), positioned by `place`. */
export class SafeFrameOutline {
  private readonly outline = el('div', { className: 'safe-frame', 'data-testid': 'safe-frame' });
  /** Clips the dimming to the inset. */
  readonly element = el('div', { className: 'safe-frame-clip', hidden: true }, this.outline);

  /** Shows the picture as `picture` fractions of the inset's picture rect `rect` (CSS px, relative to the inset frame). */
  place(rect: { x: number; y: number; width: number; height: number } | null, picture?: { width: number; height: number }): void {
    this.element.hidden = rect === null || !picture;
    if (!rect || !picture) return;
    const width = rect.width * picture.width;
    const height = rect.height * picture.height;
    Object.assign(this.outline.style, { left: `${rect.x + (rect.width - width) / 2}px`, top: `${rect.y + (rect.height - height) / 2}px`, width: `${width}px`, height: `${height}px` });
  }
}
