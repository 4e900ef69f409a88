/**
 * The look fields of the Render video dialog — Projection, Keep, Background,
 * Supersampling, Motion blur (shutter angle) and Sub-frames — started from the
 * document's render settings, and the RenderLook they describe.
 */
import { el } from '../../ui/dom';
import { RENDER_LIMITS, type AspectKeep, type Projection, type RenderBackground, type Supersample } from '../../../headless/model/renderSettings';
import type { RenderLook } from '../../../headless/renderOptions/renderLook';

let nextId = 0;

/** A labelled row of the dialog's grid. */
export function renderField(label: string, control: HTMLElement, content: HTMLElement = control): HTMLElement {
  control.id ||= `render-look-${++nextId}`;
  return el('div', { className: 'render-field' }, el('label', { for: control.id, text: label }), content);
}

function options(select: HTMLSelectElement, choices: [string, string][], value: string): HTMLSelectElement {
  select.replaceChildren(...choices.map(([v, text]) => el('option', { value: v, text })));
  select.value = value;
  return select;
}

export class RenderLookFields {
  readonly projection = el('select', { 'aria-label': 'Projection' });
  readonly keep = el('select', { 'aria-label': 'Keep' });
  readonly background = el('select', { 'aria-label': 'Background' });
  readonly supersample = el('select', { 'aria-label': 'Supersampling' });
  readonly shutter: HTMLInputElement;
  readonly subframes: HTMLInputElement;
  /** The rows, in dialog order. */
  readonly rows: HTMLElement[];
  private busy = false;

  constructor(initial: RenderLook, onChange: () => void) {
    options(this.projection, [['perspective', 'Perspective (the camera)'], ['equirect', 'Equirectangular (360°)']], initial.projection);
    options(this.keep, [['vertical', 'Vertical FOV'], ['horizontal', 'Horizontal FOV']], initial.aspectKeep);
    options(this.background, [['scene', 'Scene'], ['transparent', 'Transparent']], initial.background);
    options(this.supersample, [['1', '1× (off)'], ['2', '2× (4 samples per pixel)'], ['4', '4× (16 samples per pixel)']], String(initial.supersample));
    const { shutterMin, shutterMax, subframesMin, subframesMax } = RENDER_LIMITS;
    this.shutter = el('input', { type: 'number', min: shutterMin, max: shutterMax, step: 1, value: initial.shutterAngle, 'aria-label': 'Motion blur (shutter angle, °)', className: 'render-number' });
    this.subframes = el('input', { type: 'number', min: subframesMin, max: subframesMax, step: 1, value: initial.subframes, 'aria-label': 'Sub-frames', className: 'render-number' });
    const blur = el('div', { className: 'render-frames' }, this.shutter, el('span', { text: '° shutter,' }), this.subframes, el('span', { text: 'sub-frames (0° = off; 180° is film)' }));
    this.rows = [
      renderField('Projection', this.projection),
      renderField('Keep', this.keep),
      renderField('Background', this.background),
      renderField('Supersampling', this.supersample),
      renderField('Motion blur', this.shutter, blur),
    ];
    for (const control of [this.projection, this.keep, this.background, this.supersample]) control.addEventListener('change', () => (this.refresh(), onChange()));
    for (const control of [this.shutter, this.subframes]) control.addEventListener('input', () => (this.refresh(), onChange()));
    this.refresh();
  }

  /** Why the fields do not describe a look, or null. */
  problem(): string | null {
    const { shutterMin, shutterMax, subframesMin, subframesMax } = RENDER_LIMITS;
    const shutter = Number(this.shutter.value);
    if (this.shutter.value === '' || !(shutter >= shutterMin && shutter <= shutterMax)) return `Motion blur: the shutter angle must be from ${shutterMin}° to ${shutterMax}°.`;
    const subframes = Number(this.subframes.value);
    if (shutter > 0 && !(Number.isInteger(subframes) && subframes >= subframesMin && subframes <= subframesMax)) return `Motion blur: sub-frames must be a whole number from ${subframesMin} to ${subframesMax}.`;
    return null;
  }

  /** The look the fields describe (check problem() first). */
  look(): RenderLook {
    const subframes = Number(this.subframes.value);
    return {
      projection: this.projection.value as Projection,
      aspectKeep: this.keep.value as AspectKeep,
      background: this.background.value as RenderBackground,
      supersample: Number(this.supersample.value) as Supersample,
      shutterAngle: Number(this.shutter.value),
      subframes: Number.isInteger(subframes) && subframes >= RENDER_LIMITS.subframesMin && subframes <= RENDER_LIMITS.subframesMax ? subframes : 16,
    };
  }

  /** Whether the picture's aspect differs from the document's (Keep matters only then). */
  setAspectDiffers(differs: boolean): void {
    this.keep.dataset.applies = String(differs);
    this.refresh();
  }

  setBusy(busy: boolean): void {
    this.busy = busy;
    this.refresh();
  }

  private refresh(): void {
    const equirect = this.projection.value === 'equirect';
    this.projection.disabled = this.busy;
    this.keep.disabled = this.busy || equirect || this.keep.dataset.applies !== 'true';
    this.keep.title = equirect ? 'A 360° picture shows every direction' : this.keep.disabled ? 'The picture has the document\'s aspect' : 'Which FOV of the document\'s frame the picture keeps';
    this.background.disabled = this.supersample.disabled = this.shutter.disabled = this.busy;
    this.subframes.disabled = this.busy || !(Number(this.shutter.value) > 0);
  }
}
