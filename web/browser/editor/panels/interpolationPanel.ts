/**
 * Interpolation settings: method ("Interpolation"), knot spacing (the
 * parametrization used by "Redistribute times"), playback timing ("Constant
 * speed", "Ease in/out": toggles from the action registry; "Max perceived speed",
 * the speed limit), "Seconds per transition" (every segment equally long, a loop's
 * closing one too), ρ (zoom-out amount), frames per second, duration and output aspect,
 * and "Loop path" (a closed path, model/loop.ts). Every change is validated and is one
 * undo entry.
 */

import type { Method, Parametrization, Issue } from '../../../headless/model/document';
import type { PathCommands } from '../pathCommands';
import type { Action, ActionId } from '../actions';
import { actionButton } from './actionButton';
import type { Editor } from '../editor';
import { duration } from '../../../headless/model/time';
import { el, formatNumber, formatSeconds } from '../../ui/dom';
import type { TimingCommands } from '../timingCommands';
import { numberField } from './numberField';

const METHOD_LABELS: Record<Method, string> = {
  optflowcam: 'OptFlowCam',
  linear: 'Linear eye & POI',
  transformation: 'Transformation',
  'euclidean-catmull-rom': 'Euclidean Catmull-Rom',
};

const PARAMETRIZATION_LABELS: Record<Parametrization, string> = {
  uniform: 'Uniform',
  centripetal: 'Centripetal',
  chordal: 'Chordal',
};

function select<T extends string>(id: string, label: string, options: Record<T, string>, onChange: (value: T) => void): HTMLSelectElement {
  const node = el('select', { id, 'aria-label': label }, ...Object.entries(options).map(([value, text]) => el('option', { value, text: text as string })));
  node.addEventListener('change', () => onChange(node.value as T));
  return node;
}

const PLAYBACK_TOGGLES: ActionId[] = ['constant-speed', 'ease-in-out'];

export function createInterpolationPanel(editor: Editor, paths: PathCommands, timing: TimingCommands, actions: readonly Action[]): HTMLElement {
  const error = el('p', { className: 'field-error', role: 'alert', hidden: true });
  const report = (issues: Issue[]) => {
    error.textContent = issues.map((i) => i.message).join(' ');
    error.hidden = issues.length === 0;
  };
  const method = select<Method>('setting-method', 'Interpolation', METHOD_LABELS, (m) => report(paths.changeSettings({ method: m })));
  const parametrization = select<Parametrization>('setting-parametrization', 'Knot spacing', PARAMETRIZATION_LABELS, (p) => report(paths.changeSettings({ parametrization: p })));
  const redistribute = el('button', {
    type: 'button',
    className: 'btn btn-text btn-small',
    text: 'Redistribute times',
    title: 'Set keyframe times from the camera-space distances with the chosen knot spacing (first and last kept)',
    onclick: () => paths.redistributeTimes(editor.doc.settings.parametrization),
  });
  // Seconds per transition: applied by Enter or its button, never by leaving the field (it moves every keyframe).
  const perTransition = el('input', { type: 'text', inputmode: 'decimal', id: 'setting-seconds-per-transition', 'aria-label': 'Seconds per transition', spellcheck: 'false', autocomplete: 'off', className: 'num', title: 'Every segment takes this many seconds (first keyframe kept); Enter applies' });
  const applyPerTransition = () => {
    const text = perTransition.value.trim();
    const issues = timing.spaceEvenly(text === '' ? Number.NaN : Number(text));
    perTransition.setAttribute('aria-invalid', String(issues.length > 0));
    report(issues);
  };
  perTransition.addEventListener('keydown', (event) => {
    if (event.key !== 'Enter') return;
    event.preventDefault();
    applyPerTransition();
  });
  const perTransitionButton = el('button', { type: 'button', className: 'btn btn-text btn-small', text: 'Space evenly', title: 'Set every segment to the seconds per transition', onclick: applyPerTransition });
  const maxSpeed = numberField('Max perceived speed', (v, input) => {
    const issues = timing.setMaxSpeed(Number.isNaN(v) ? null : v);
    input.setAttribute('aria-invalid', String(issues.length > 0));
    report(issues);
  }, { id: 'setting-max-speed' });
  maxSpeed.field.input.title = 'Largest image-flow speed, metric units per second (one unit: the view moves by its own width); empty = no limit. Where the path would be faster, playback slows down and the shot gets longer.';
  maxSpeed.field.input.placeholder = 'no limit';
  const maxSpeedNote = el('p', { className: 'setting-note', id: 'setting-max-speed-note', 'aria-live': 'polite' });
  const rho = numberField('ρ (zoom-out amount)', (v) => report(paths.changeSettings({ rho: v })), { id: 'setting-rho' });
  rho.field.input.title = 'Zoom-out amount ρ, 0.1–10 (√2 ≈ 1.414 is the paper)';
  const fps = numberField('Frames per second', (v) => report(paths.changeSettings({ fps: v })), { id: 'setting-fps' });
  const dur = numberField('Duration (s)', (v) => report(paths.changeDuration(v)), { id: 'setting-duration' });
  const aspect = numberField('Aspect (width / height)', (v) => report(paths.changeSettings({ aspect: v })), { id: 'setting-aspect' });
  const loop = el('input', {
    type: 'checkbox',
    id: 'setting-loop',
    title: 'Join the last keyframe back to the first, as smoothly as everywhere else: the shot plays seamlessly on repeat',
  }) as HTMLInputElement;
  loop.addEventListener('change', () => paths.setLoop(loop.checked));

  const row = (label: string, forId: string, control: HTMLElement, extra?: HTMLElement) =>
    el('div', { className: 'setting-row' }, el('label', { for: forId, className: 'field-label', text: label }), el('div', { className: 'setting-control' }, control, extra ?? null));

  const root = el(
    'section',
    { className: 'panel interpolation-panel', 'aria-label': 'Interpolation settings' },
    el('header', { className: 'panel-header' }, el('h2', { text: 'Interpolation' })),
    row('Method', 'setting-method', method),
    row('Knot spacing', 'setting-parametrization', parametrization),
    el('div', { className: 'setting-row' }, el('span'), el('div', { className: 'setting-control' }, redistribute)),
    row('Seconds per transition', 'setting-seconds-per-transition', perTransition, perTransitionButton),
    el(
      'div',
      { className: 'setting-row' },
      el('span', { className: 'field-label', id: 'setting-playback-label', text: 'Playback' }),
      el(
        'div',
        { className: 'setting-control playback-toggles', role: 'group', 'aria-labelledby': 'setting-playback-label' },
        ...PLAYBACK_TOGGLES.map((id) => actionButton(actions.find((a) => a.id === id)!, { text: true, className: 'btn-small' })),
      ),
    ),
    row('Max perceived speed', 'setting-max-speed', maxSpeed.element),
    maxSpeedNote,
    row('ρ zoom-out', 'setting-rho', rho.element),
    el('div', { className: 'setting-pair' }, row('FPS', 'setting-fps', fps.element), row('Duration s', 'setting-duration', dur.element)),
    row('Aspect', 'setting-aspect', aspect.element),
    el('div', { className: 'setting-row' }, el('span'), el('div', { className: 'setting-control' }, el('label', { className: 'checkbox-label', for: 'setting-loop' }, loop, ' Loop path'))),
    error,
  );

  editor.onRefresh(() => {
    const { settings } = editor.doc;
    if (method.value !== settings.method) method.value = settings.method;
    if (parametrization.value !== settings.parametrization) parametrization.value = settings.parametrization;
    rho.field.show(settings.rho);
    fps.field.show(settings.fps);
    aspect.field.show(settings.aspect);
    dur.field.show(duration(editor.doc));
    dur.field.input.disabled = editor.doc.keyframes.length < 2;
    redistribute.disabled = editor.doc.keyframes.length < 3 || !editor.core;
    const keys = editor.doc.keyframes;
    perTransitionButton.disabled = keys.length < 2;
    perTransition.disabled = keys.length < 2;
    if (document.activeElement !== perTransition && keys.length >= 2 && perTransition.getAttribute('aria-invalid') !== 'true') {
      // The mean transition: a loop has one more (its closing segment).
      perTransition.value = formatNumber(duration(editor.doc) / (keys.length - (settings.loop ? 0 : 1)), 4);
    }
    const limit = settings.timing.maxSpeed;
    if (limit === undefined) {
      if (document.activeElement !== maxSpeed.field.input && maxSpeed.field.input.getAttribute('aria-invalid') !== 'true') maxSpeed.field.input.value = '';
    } else maxSpeed.field.show(limit);
    maxSpeedNote.textContent = limitNote(editor);
    maxSpeedNote.hidden = maxSpeedNote.textContent === '';
    loop.checked = settings.loop !== undefined;
    loop.disabled = editor.doc.keyframes.length < 2 && settings.loop === undefined;
  });
  return root;
}

/** "The limit slows 3.2 s of the shot; it is 1.40 s longer." or "" without a limit. */
function limitNote(editor: Editor): string {
  const limit = editor.warp?.limit;
  if (!limit) return editor.doc.settings.timing.maxSpeed === undefined ? '' : 'The limit applies once the path can be measured.';
  if (limit.extension <= 0) return 'The path never reaches the limit.';
  const slowed = limit.bound.reduce((sum, [a, b]) => sum + (b - a), 0);
  return `The limit slows ${formatSeconds(slowed)} of the shot; it is ${formatSeconds(limit.extension)} longer.`;
}
