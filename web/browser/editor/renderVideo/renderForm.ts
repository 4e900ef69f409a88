/**
 * The fields of the Render video dialog — Resolution, Format, Quality, Frames
 * (all, or from/to), the document's fps, Show paths and keyframes — and the
 * RenderRequest they describe. Only formats and sizes this browser can render
 * are offered (encoderSupport.ts); what is missing is said under the fields.
 */
import { el } from '../../ui/dom';
import type { FormatAvailability } from '../../render/shot/encoderSupport';
import type { RenderRequest } from '../../../headless/renderOptions/renderRequest';
import {
  bitrateFor, DEFAULT_QUALITY, DEFAULT_RESOLUTION_HEIGHT, formatBitrate, formatSize, QUALITY_PRESETS, rangeLength, rangeProblem, sizeAtAspect, type FrameRange, type QualityId, type RenderFormatId, type ResolutionHeight,
} from '../../../headless/renderOptions/renderOptions';

/** What the form is for: the document's frame count, fps and output aspect. */
export interface ShotFacts {
  frameCount: number;
  fps: number;
  aspect: number;
}

let nextId = 0;

/** A labelled row: `label` names `control`; `content` (default the control) fills the row. */
function field(label: string, control: HTMLElement, content: HTMLElement = control): HTMLElement {
  control.id ||= `render-field-${++nextId}`;
  return el('div', { className: 'render-field' }, el('label', { for: control.id, text: label }), content);
}

function numberInput(label: string, max: number, value: number): HTMLInputElement {
  return el('input', { type: 'number', min: 0, max, step: 1, value, 'aria-label': label, className: 'render-number' });
}

export class RenderForm {
  readonly element: HTMLElement;
  readonly resolution = el('select', { 'aria-label': 'Resolution' });
  readonly format = el('select', { 'aria-label': 'Format' });
  readonly quality = el('select', { 'aria-label': 'Quality' });
  readonly frames = el('select', { 'aria-label': 'Frames' }, el('option', { value: 'all', text: 'All frames' }), el('option', { value: 'range', text: 'From … to …' }));
  readonly from: HTMLInputElement;
  readonly to: HTMLInputElement;
  readonly showPaths = el('input', { type: 'checkbox', id: `render-show-paths-${++nextId}` });
  /** Frames, duration and expected size; problems with the range. */
  readonly summary = el('p', { className: 'render-summary', 'aria-live': 'polite' });
  private readonly notes = el('p', { className: 'render-notes' });
  private availability: FormatAvailability[] = [];
  /** Null until the browser has been asked what it can encode. */
  private checked = false;
  private busy = false;

  constructor(
    private readonly shot: ShotFacts,
    private readonly onChange: () => void,
  ) {
    const last = shot.frameCount - 1;
    this.from = numberInput('From frame', last, 0);
    this.to = numberInput('To frame', last, last);
    this.element = el(
      'div',
      { className: 'render-form' },
      field('Resolution', this.resolution),
      field('Format', this.format),
      field('Quality', this.quality),
      field('Frames', this.frames, el('div', { className: 'render-frames' }, this.frames, this.from, el('span', { text: 'to' }), this.to)),
      el('div', { className: 'render-field' }, el('span', { className: 'render-label', text: 'Frame rate' }), el('span', { className: 'render-fps', text: `${shot.fps} fps (the document's)` })),
      el('label', { className: 'export-check render-check', for: this.showPaths.id }, this.showPaths, el('span', { text: 'Show paths and keyframes' })),
      this.summary,
      this.notes,
    );
    for (const control of [this.resolution, this.format, this.quality, this.frames, this.from, this.to, this.showPaths]) {
      control.addEventListener(control instanceof HTMLInputElement && control.type === 'number' ? 'input' : 'change', () => this.changed(control));
    }
    this.resolution.append(el('option', { text: 'Checking what this browser can encode…' }));
    this.refreshEnabled();
  }

  /** Fills Format and Resolution with what the browser supports. */
  setAvailability(availability: FormatAvailability[]): void {
    this.availability = availability.filter((a) => a.heights.length > 0);
    this.format.replaceChildren(...this.availability.map((a) => el('option', { value: a.format.id, text: a.format.label })));
    this.checked = true;
    const notes = availability.map((a) => a.note).filter((n): n is string => n !== null);
    this.notes.textContent = notes.length > 0 ? `Not offered: ${[...new Set(notes)].join(' ')}` : '';
    this.notes.hidden = notes.length === 0;
    this.fillResolutions();
    this.changed(this.format);
  }

  private current(): FormatAvailability | undefined {
    return this.availability.find((a) => a.format.id === (this.format.value as RenderFormatId));
  }

  private fillResolutions(): void {
    const heights = this.current()?.heights ?? [];
    const previous = Number(this.resolution.value) || DEFAULT_RESOLUTION_HEIGHT;
    this.resolution.replaceChildren(
      ...heights.map((h) => el('option', { value: h, text: `${formatSize(sizeAtAspect(h, this.shot.aspect))} (${h}p)` })),
    );
    const keep = heights.includes(previous as ResolutionHeight) ? previous : (heights.filter((h) => h <= previous).at(-1) ?? heights[0]);
    if (keep !== undefined) this.resolution.value = String(keep);
  }

  private fillQualities(): void {
    const request = this.partial();
    const previous = (this.quality.value || DEFAULT_QUALITY) as QualityId;
    if (!request || request.format.kind === 'png-zip') {
      this.quality.replaceChildren(el('option', { value: previous, text: 'Lossless (PNG)' }));
      return;
    }
    const { format, size } = request;
    this.quality.replaceChildren(...QUALITY_PRESETS.map((q) => el('option', { value: q.id, text: `${q.label} — ${formatBitrate(bitrateFor(q.id, format.codec, size, this.shot.fps))}` })));
    this.quality.value = previous;
  }

  private changed(control: HTMLElement): void {
    if (control === this.format) this.fillResolutions();
    if (control === this.format || control === this.resolution) this.fillQualities();
    if (this.frames.value === 'all') {
      this.from.value = '0';
      this.to.value = String(this.shot.frameCount - 1);
    }
    this.refreshEnabled();
    this.describe();
    this.onChange();
  }

  private refreshEnabled(): void {
    const busy = this.busy;
    const format = this.current()?.format;
    this.format.disabled = busy || this.availability.length === 0;
    this.resolution.disabled = busy || !format;
    this.quality.disabled = busy || !format || format.kind === 'png-zip';
    this.frames.disabled = busy;
    this.from.disabled = this.to.disabled = busy || this.frames.value === 'all';
    this.showPaths.disabled = busy;
  }

  private range(): FrameRange {
    return { first: Number(this.from.value), last: Number(this.to.value) };
  }

  /** Why the form cannot render now, or null. */
  problem(): string | null {
    if (!this.checked) return 'Checking what this browser can encode…';
    if (this.availability.length === 0) return 'This browser can render no format.';
    const problem = rangeProblem(this.range(), this.shot.frameCount);
    return problem && `Frames: ${problem}.`;
  }

  private partial(): Omit<RenderRequest, 'range' | 'quality' | 'showPaths'> | null {
    const available = this.current();
    const height = Number(this.resolution.value);
    if (!available || !available.heights.includes(height as ResolutionHeight)) return null;
    return { format: available.format, size: sizeAtAspect(height, this.shot.aspect) };
  }

  /** The render the fields describe; null while they are incomplete or invalid. */
  request(): RenderRequest | null {
    const partial = this.partial();
    if (!partial || this.problem()) return null;
    return { ...partial, quality: this.quality.value as QualityId, range: this.range(), showPaths: this.showPaths.checked };
  }

  private describe(): void {
    const problem = this.problem();
    const request = this.request();
    if (problem || !request) {
      this.summary.textContent = problem ?? '';
      this.summary.dataset.tone = 'warning';
      return;
    }
    const frames = rangeLength(request.range);
    const seconds = frames / this.shot.fps;
    let text = `${frames} frame${frames === 1 ? '' : 's'}, ${seconds.toFixed(2)} s, ${formatSize(request.size)}`;
    if (request.format.kind === 'video') {
      const megabytes = (bitrateFor(request.quality, request.format.codec, request.size, this.shot.fps) * seconds) / 8e6;
      text += `, about ${megabytes < 10 ? megabytes.toFixed(1) : megabytes.toFixed(0)} MB`;
    }
    this.summary.textContent = `${text}.`;
    this.summary.dataset.tone = 'ok';
  }

  /** Disables every field while a render runs. */
  setBusy(busy: boolean): void {
    this.busy = busy;
    this.refreshEnabled();
  }
}
