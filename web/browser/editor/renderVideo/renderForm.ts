/**
 * The fields of the Render video dialog — Resolution (presets at the
 * document's aspect, other shapes, 360° sizes, Custom W × H), Format, Quality,
 * Frames (all, or from/to), the document's fps, the look (renderLookFields.ts),
 * Show paths and keyframes — and the RenderRequest they describe. They start
 * from the document's render settings. Only formats and sizes this browser can
 * render are offered (encoderSupport.ts); what is missing is said under the
 * fields, and a size outside the presets is checked when it is chosen.
 */
import { el } from '../../ui/dom';
import { renderSettingsOf, RENDER_LIMITS, type RenderSettings } from '../../../headless/model/renderSettings';
import { sizeRefusal, type FormatAvailability } from '../../render/shot/encoderSupport';
import type { RenderRequest } from '../../../headless/renderOptions/renderRequest';
import { describeLook, drawsPerFrame, lookOf, lookProblem } from '../../../headless/renderOptions/renderLook';
import { renderField as field, RenderLookFields } from './renderLookFields';
import {
  bitrateFor, DEFAULT_QUALITY, DEFAULT_RESOLUTION_HEIGHT, EQUIRECT_PRESETS, formatBitrate, formatSize, QUALITY_PRESETS, rangeLength, rangeProblem, SHAPE_PRESETS, sizeAtAspect, sizeProblem,
  type FrameRange, type FrameSize, type QualityId, type RenderFormat, type RenderFormatId, type ResolutionHeight,
} from '../../../headless/renderOptions/renderOptions';

/** What the form is for: the document's frame count, fps, output aspect and saved render settings. */
export interface ShotFacts {
  frameCount: number;
  fps: number;
  aspect: number;
  render?: RenderSettings;
}

let nextId = 0;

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
  readonly width: HTMLInputElement;
  readonly height: HTMLInputElement;
  private readonly customSize: HTMLElement;
  readonly lookFields: RenderLookFields;
  /** Answers of sizeRefusal by format, size and supersampling ('pending' while asked). */
  private readonly refusals = new Map<string, string | null | 'pending'>();
  private maxDimension = 0;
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
    const saved = renderSettingsOf(shot);
    const initial = saved.size ?? sizeAtAspect(DEFAULT_RESOLUTION_HEIGHT, shot.aspect);
    this.width = el('input', { type: 'number', min: RENDER_LIMITS.sideMin, max: RENDER_LIMITS.sideMax, step: 2, value: initial.width, 'aria-label': 'Width (px)', className: 'render-number' });
    this.height = el('input', { type: 'number', min: RENDER_LIMITS.sideMin, max: RENDER_LIMITS.sideMax, step: 2, value: initial.height, 'aria-label': 'Height (px)', className: 'render-number' });
    this.customSize = el('div', { className: 'render-frames' }, this.width, el('span', { text: '×' }), this.height, el('span', { text: 'pixels' }));
    this.lookFields = new RenderLookFields(lookOf(saved), () => this.changed(this.lookFields.projection));
    this.savedSize = saved.size;
    this.element = el(
      'div',
      { className: 'render-form' },
      this.lookFields.rows[0]!,
      field('Resolution', this.resolution),
      field('Size', this.width, this.customSize),
      ...this.lookFields.rows.slice(1),
      field('Format', this.format),
      field('Quality', this.quality),
      field('Frames', this.frames, el('div', { className: 'render-frames' }, this.frames, this.from, el('span', { text: 'to' }), this.to)),
      el('div', { className: 'render-field' }, el('span', { className: 'render-label', text: 'Frame rate' }), el('span', { className: 'render-fps', text: `${shot.fps} fps (the document's)` })),
      el('label', { className: 'export-check render-check', for: this.showPaths.id }, this.showPaths, el('span', { text: 'Show paths and keyframes' })),
      this.summary,
      this.notes,
    );
    for (const control of [this.resolution, this.format, this.quality, this.frames, this.from, this.to, this.showPaths, this.width, this.height]) {
      control.addEventListener(control instanceof HTMLInputElement && control.type === 'number' ? 'input' : 'change', () => this.changed(control));
    }
    this.resolution.append(el('option', { text: 'Checking what this browser can encode…' }));
    this.refreshEnabled();
  }

  /** Set once: the size the document's render settings ask for (selected when the menu is first filled). */
  private savedSize: FrameSize | null;

  /** Fills Format and Resolution with what the browser supports; `maxDimension` is WebGL's largest side. */
  setAvailability(availability: FormatAvailability[], maxDimension = Infinity): void {
    this.maxDimension = maxDimension;
    this.availability = availability.filter((a) => a.heights.length > 0);
    for (const a of this.availability) for (const h of a.heights) this.refusals.set(this.refusalKey(a.format, sizeAtAspect(h, this.shot.aspect), 1), null);
    this.format.replaceChildren(...this.availability.map((a) => el('option', { value: a.format.id, text: a.format.label })));
    // Saved transparent settings start on a format that keeps the alpha.
    if (this.lookFields.look().background === 'transparent' && this.availability.some((a) => a.format.id === 'webm-vp9')) this.format.value = 'webm-vp9';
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

  /** The Resolution menu: `h<height>` at the document's aspect, shape presets, 360° sizes, or `custom`. */
  private fillResolutions(): void {
    const equirect = this.lookFields.projection.value === 'equirect';
    const heights = this.current()?.heights ?? [];
    const previous = this.resolution.value;
    const choices: [string, string][] = equirect
      ? EQUIRECT_PRESETS.map((p) => [p.id, `${formatSize(p.size)} (${p.name})`])
      : [
          ...heights.map((h): [string, string] => [`h${h}`, `${formatSize(sizeAtAspect(h, this.shot.aspect))} (${h}p)`]),
          ...SHAPE_PRESETS.map((p): [string, string] => [p.id, `${formatSize(p.size)} (${p.name})`]),
        ];
    choices.push(['custom', 'Custom…']);
    this.resolution.replaceChildren(...choices.map(([value, text]) => el('option', { value, text })));
    const ids = choices.map(([id]) => id);
    const saved = this.savedSize;
    this.savedSize = null;
    let keep: string | undefined;
    if (saved) keep = this.presetFor(saved) ?? 'custom';
    else if (ids.includes(previous)) keep = previous;
    else if (equirect) keep = '360-4k';
    else {
      const wanted = Number(/^h(\d+)$/.exec(previous)?.[1] ?? DEFAULT_RESOLUTION_HEIGHT);
      const h = heights.includes(wanted as ResolutionHeight) ? wanted : (heights.filter((x) => x <= wanted).at(-1) ?? heights[0]);
      keep = h === undefined ? ids[0] : `h${h}`;
    }
    if (keep !== undefined) this.resolution.value = keep;
  }

  /** The menu entry showing `size`, if one does. */
  private presetFor(size: FrameSize): string | undefined {
    const same = (s: FrameSize) => s.width === size.width && s.height === size.height;
    if (this.lookFields.projection.value === 'equirect') return EQUIRECT_PRESETS.find((p) => same(p.size))?.id;
    const h = (this.current()?.heights ?? []).find((x) => same(sizeAtAspect(x, this.shot.aspect)));
    return h !== undefined ? `h${h}` : SHAPE_PRESETS.find((p) => same(p.size))?.id;
  }

  /** The size the Resolution menu (and the custom fields) give; null while incomplete. */
  private size(): FrameSize | null {
    const value = this.resolution.value;
    const h = /^h(\d+)$/.exec(value);
    if (h) return sizeAtAspect(Number(h[1]), this.shot.aspect);
    const preset = [...SHAPE_PRESETS, ...EQUIRECT_PRESETS].find((p) => p.id === value);
    if (preset) return { ...preset.size };
    if (value === 'custom') return { width: Number(this.width.value), height: Number(this.height.value) };
    return null;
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
    if (control === this.format || control === this.lookFields.projection) this.fillResolutions();
    const size = this.size();
    if (control === this.resolution && size && this.resolution.value !== 'custom') {
      this.width.value = String(size.width);
      this.height.value = String(size.height);
    }
    this.fillQualities();
    this.lookFields.setAspectDiffers(size !== null && Math.abs(size.width / size.height / this.shot.aspect - 1) > 1e-3);
    this.checkSize();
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
    this.width.disabled = this.height.disabled = busy || this.resolution.value !== 'custom';
    this.lookFields.setBusy(busy);
  }

  private refusalKey(format: RenderFormat, size: FrameSize, supersample: number): string {
    return `${format.id} ${size.width}x${size.height} ${supersample}`;
  }

  /** Asks the browser about a size the availability check did not cover; describes again when it answers. */
  private checkSize(): void {
    const partial = this.partial();
    if (!partial || sizeProblem(partial.size, partial.format.kind === 'video', RENDER_LIMITS.sideMax)) return;
    const supersample = this.lookFields.look().supersample;
    const key = this.refusalKey(partial.format, partial.size, supersample);
    if (this.refusals.has(key)) return;
    this.refusals.set(key, 'pending');
    void sizeRefusal(partial.format, partial.size, this.shot.fps, this.maxDimension, supersample).then((refusal) => {
      this.refusals.set(key, refusal);
      this.refreshEnabled();
      this.describe();
      this.onChange();
    });
  }

  private range(): FrameRange {
    return { first: Number(this.from.value), last: Number(this.to.value) };
  }

  /** Why the form cannot render now, or null. */
  problem(): string | null {
    if (!this.checked) return 'Checking what this browser can encode…';
    if (this.availability.length === 0) return 'This browser can render no format.';
    const partial = this.partial();
    if (!partial) return 'Resolution: choose a size.';
    const { format, size } = partial;
    const bad = sizeProblem(size, format.kind === 'video', RENDER_LIMITS.sideMax);
    if (bad) return `Size: ${bad}.`;
    const lookBad = this.lookFields.problem();
    if (lookBad) return lookBad;
    const look = this.lookFields.look();
    const refused = lookProblem(look, format, size);
    if (refused) return `${refused[0]!.toUpperCase()}${refused.slice(1)}.`;
    const refusal = this.refusals.get(this.refusalKey(format, size, look.supersample));
    if (refusal === 'pending' || refusal === undefined) return `Checking whether this browser renders ${formatSize(size)}…`;
    if (refusal) return `Size: ${refusal}.`;
    const problem = rangeProblem(this.range(), this.shot.frameCount);
    return problem && `Frames: ${problem}.`;
  }

  private partial(): Pick<RenderRequest, 'format' | 'size'> | null {
    const available = this.current();
    const size = this.size();
    if (!available || !size) return null;
    return { format: available.format, size };
  }

  /** The render the fields describe; null while they are incomplete or invalid. */
  request(): RenderRequest | null {
    const partial = this.partial();
    if (!partial || this.problem()) return null;
    return { ...partial, quality: this.quality.value as QualityId, range: this.range(), showPaths: this.showPaths.checked, look: this.lookFields.look() };
  }

  /** The render settings the fields describe (saved with the document when a render starts). */
  settings(): RenderSettings | null {
    const request = this.request();
    return request && { size: request.size, ...request.look };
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
    const look = describeLook(request.look);
    if (look.length > 0) {
      const draws = drawsPerFrame(request.look);
      text += `; ${look.join(', ')}${draws > 1 ? ` (${draws} draws per frame${request.look.projection === 'equirect' ? ', of a cube face each' : ''})` : ''}`;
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
