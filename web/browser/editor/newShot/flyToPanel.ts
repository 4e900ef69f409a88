/**
 * New shot… → Fly to / Tour: a bar over the viewport while the user picks. A click on
 * an object frames the object (its bounds); Shift+click frames the clicked point (at the
 * current distance). Fly to appends one keyframe at the first pick; Tour collects picks
 * in order and appends one keyframe each on "Make tour". Both pace every new segment at
 * "Fly-to speed" (metric units per second; default the current shot's mean perceived
 * speed), web/shots/flyTo.ts, as one undo entry. Escape or Cancel stops without change.
 * The same bar picks an orbit's centre ({@link FlyToPanel.pickPoint}): the clicked surface point.
 */
import { appendPaced, appendTour, DEFAULT_FLY_SPEED, framingView, meanSpeed, type FlyTarget } from '../../../headless/shots/flyTo';
import { viewOf, type CameraView, type Vec3 } from '../../../headless/model/document';
import { errorMessage } from '../../../headless/model/errors';
import { el, formatSeconds } from '../../ui/dom';
import type { Editor } from '../editor';
import type { Viewport } from '../viewport/viewport';

export type PickShotKind = 'fly-to' | 'tour' | 'point';

export class FlyToPanel {
  readonly element: HTMLElement;
  private kind: PickShotKind = 'fly-to';
  private targets: FlyTarget[] = [];
  /** While picking a point: what it is for (the bar's hint) and who takes it. */
  private pointPick: { title: string; onPoint: (point: Vec3) => void } | null = null;
  private readonly hint = el('span', { className: 'fly-hint' });
  private readonly speed = el('input', { type: 'text', id: 'fly-speed', inputmode: 'decimal', className: 'num', autocomplete: 'off', spellcheck: 'false' }) as HTMLInputElement;
  private readonly speedField = el('label', { className: 'field', for: 'fly-speed' }, el('span', { className: 'field-label', text: 'Fly-to speed' }), this.speed);
  private readonly make = el('button', { type: 'button', className: 'btn btn-primary btn-small', text: 'Make tour' });
  private readonly cancelButton = el('button', { type: 'button', className: 'btn btn-small', text: 'Cancel' });
  private readonly onKey = (event: KeyboardEvent) => {
    if (event.key !== 'Escape') return;
    event.preventDefault();
    event.stopPropagation();
    this.stop('cancelled');
  };

  constructor(private readonly editor: Editor, private readonly viewport: Viewport) {
    this.element = el(
      'div',
      { className: 'fly-panel', role: 'region', 'aria-label': 'Fly to', hidden: true },
      this.hint,
      this.speedField,
      this.make,
      this.cancelButton,
    );
    this.make.addEventListener('click', () => this.finishTour());
    this.cancelButton.addEventListener('click', () => this.stop('cancelled'));
  }

  get active(): boolean {
    return !this.element.hidden;
  }

  start(kind: 'fly-to' | 'tour'): void {
    const { editor } = this;
    if (!editor.core) return editor.setStatus('The interpolation core is not loaded; shots cannot be made.', 'error');
    this.kind = kind;
    this.targets = [];
    this.pointPick = null;
    let speed: number | null = null;
    try {
      speed = meanSpeed(editor.core, editor.doc.keyframes, editor.doc.settings);
    } catch {
      speed = null;
    }
    this.speed.value = String(Number((speed ?? DEFAULT_FLY_SPEED).toPrecision(4)));
    this.element.setAttribute('aria-label', kind === 'tour' ? 'Tour' : 'Fly to');
    this.make.hidden = kind !== 'tour';
    this.speedField.hidden = false;
    this.show();
  }

  /**
   * Picks one point on the scene for `title` (e.g. an orbit's centre): the bar asks for a
   * click, the surface point under it goes to `onPoint`; Escape or Cancel stops, nothing changes.
   */
  pickPoint(title: string, onPoint: (point: Vec3) => void): void {
    this.kind = 'point';
    this.targets = [];
    this.pointPick = { title, onPoint };
    this.element.setAttribute('aria-label', `${title}: pick a point`);
    this.make.hidden = true;
    this.speedField.hidden = true;
    this.show();
  }

  private show(): void {
    this.element.hidden = false;
    this.refresh();
    this.viewport.shotPick = (target, event) => this.picked(target, event.shiftKey);
    document.addEventListener('keydown', this.onKey, true);
    this.editor.requestRefresh(); // the gizmo hides while picking
  }

  private refresh(): void {
    const n = this.targets.length;
    this.hint.textContent = this.kind === 'tour'
      ? `Tour: click objects (Shift+click: points) in order — ${n} picked.`
      : this.kind === 'point'
        ? `${this.pointPick?.title ?? 'Pick'}: click the point to turn around (Escape cancels).`
        : 'Fly to: click an object (Shift+click: a point).';
    this.make.disabled = n === 0;
  }

  private readSpeed(): number {
    const v = Number(this.speed.value.trim());
    if (!(v > 0) || !Number.isFinite(v)) throw new RangeError(`Fly-to speed must be a positive number (metric units per second); got “${this.speed.value}”.`);
    return v;
  }

  private picked(hit: { point: { x: number; y: number; z: number }; bounds: { center: { x: number; y: number; z: number }; radius: number } } | null, pointOnly: boolean): void {
    if (!hit) return this.editor.setStatus('Nothing under the cursor — click on the scene, or press Escape to cancel.', 'warning');
    const v = (p: { x: number; y: number; z: number }): Vec3 => [p.x, p.y, p.z];
    if (this.kind === 'point') {
      const take = this.pointPick?.onPoint;
      this.stop(null);
      take?.(v(hit.point));
      return;
    }
    const target: FlyTarget = pointOnly ? { center: v(hit.point), radius: null } : { center: v(hit.bounds.center), radius: hit.bounds.radius };
    if (this.kind === 'fly-to') return this.flyTo(target);
    this.targets.push(target);
    this.refresh();
  }

  /** The view new keyframes start from: the current view (for an empty document). */
  private currentView(): CameraView {
    return viewOf(this.viewport.captureView());
  }

  private flyTo(target: FlyTarget): void {
    const { editor } = this;
    try {
      const speed = this.readSpeed();
      const doc = editor.doc;
      const start = this.currentView();
      const from = doc.keyframes.length > 0 ? viewOf(doc.keyframes[doc.keyframes.length - 1]!) : start;
      const step = appendPaced(editor.core!, doc, framingView(target, from, doc.settings.aspect), speed, start);
      editor.history.apply('New shot: Fly to', () => step.document);
      editor.setState({ selectedId: step.id });
      this.stop(null);
      editor.setStatus(`Fly to: a keyframe ${formatSeconds(step.seconds)} after the last, at ${step.speed.toPrecision(3)} metric units/s. Undo removes it.`, 'success');
    } catch (e) {
      editor.setStatus(`Fly to failed: ${editor.describePathError(e)}`, 'error');
    }
  }

  private finishTour(): void {
    const { editor } = this;
    try {
      const speed = this.readSpeed();
      const tour = appendTour(editor.core!, editor.doc, this.targets, speed, this.currentView());
      editor.history.apply(`New shot: Tour (${tour.ids.length} keyframes)`, () => tour.document);
      editor.setState({ selectedId: null });
      this.stop(null);
      const total = tour.seconds.reduce((a, b) => a + b, 0);
      editor.setStatus(`Tour: ${tour.ids.length} keyframes over ${formatSeconds(total)} at ${speed} metric units/s. Undo removes them.`, 'success');
    } catch (e) {
      editor.setStatus(`Tour failed: ${errorMessage(e)}`, 'error');
    }
  }

  private stop(reason: 'cancelled' | null): void {
    this.viewport.shotPick = null;
    document.removeEventListener('keydown', this.onKey, true);
    this.editor.requestRefresh();
    this.element.hidden = true;
    this.targets = [];
    const title = this.kind === 'point' ? `${this.pointPick?.title ?? 'The'} centre pick` : this.kind === 'tour' ? 'Tour' : 'Fly to';
    this.pointPick = null;
    if (reason) this.editor.setStatus(`${title} cancelled; nothing changed.`, 'info');
  }
}
