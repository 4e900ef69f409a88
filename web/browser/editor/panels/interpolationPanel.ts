/**
 * Interpolation settings: method ("Interpolation"), knot spacing (the
 * parametrization used by "Redistribute times"), playback timing ("Constant
 * speed", "Ease in/out": toggles from the action registry), ρ (zoom-out amount),
 * frames per second, duration and output aspect. Every change is validated and
 * is one undo entry.
 */

import type { Method, Parametrization, Issue } from '../../../headless/model/document';
import type { PathCommands } from '../pathCommands';
import type { Action, ActionId } from '../actions';
import { actionButton } from './actionButton';
import type { Editor } from '../editor';
import { duration } from '../../../headless/model/time';
import { el } from '../../ui/dom';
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

export function createInterpolationPanel(editor: Editor, paths: PathCommands, actions: readonly Action[]): HTMLElement {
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
  const rho = numberField('ρ (zoom-out amount)', (v) => report(paths.changeSettings({ rho: v })), { id: 'setting-rho' });
  rho.field.input.title = 'Zoom-out amount ρ, 0.1–10 (√2 ≈ 1.414 is the paper)';
  const fps = numberField('Frames per second', (v) => report(paths.changeSettings({ fps: v })), { id: 'setting-fps' });
  const dur = numberField('Duration (s)', (v) => report(paths.changeDuration(v)), { id: 'setting-duration' });
  const aspect = numberField('Aspect (width / height)', (v) => report(paths.changeSettings({ aspect: v })), { id: 'setting-aspect' });

  const row = (label: string, forId: string, control: HTMLElement, extra?: HTMLElement) =>
    el('div', { className: 'setting-row' }, el('label', { for: forId, className: 'field-label', text: label }), el('div', { className: 'setting-control' }, control, extra ?? null));

  const root = el(
    'section',
    { className: 'panel interpolation-panel', 'aria-label': 'Interpolation settings' },
    el('header', { className: 'panel-header' }, el('h2', { text: 'Interpolation' })),
    row('Method', 'setting-method', method),
    row('Knot spacing', 'setting-parametrization', parametrization),
    el('div', { className: 'setting-row' }, el('span'), el('div', { className: 'setting-control' }, redistribute)),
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
    row('ρ zoom-out', 'setting-rho', rho.element),
    el('div', { className: 'setting-pair' }, row('FPS', 'setting-fps', fps.element), row('Duration s', 'setting-duration', dur.element)),
    row('Aspect', 'setting-aspect', aspect.element),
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
  });
  return root;
}
