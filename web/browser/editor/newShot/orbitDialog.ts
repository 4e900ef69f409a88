/**
 * New shot… → Orbit / Spiral: the dialog. The centre is the current POI (what the
 * view looks at); distance and elevation default to the current view's. Create
 * replaces the keyframes with the generated shot (web/shots/orbitShot.ts) as one undo
 * entry; the core's measured deviation from the ideal curve is reported.
 */
import { orbitShot, viewAround, type OrbitShotOptions } from '../../../headless/shots/orbitShot';
import { eyeOf, type Vec3 } from '../../../headless/model/document';
import { duration } from '../../../headless/model/time';
import { errorMessage } from '../../../headless/model/errors';
import { openModal } from '../dialogs/modal';
import { el, formatSeconds } from '../../ui/dom';
import type { Editor } from '../editor';
import type { KeyframeCamera } from '../../../headless/model/schema';

export type OrbitKind = 'orbit' | 'spiral';

/** Default duration of a new orbit, seconds (the current shot's when it has one). */
const DEFAULT_ORBIT_SECONDS = 10;

function field(id: string, label: string, value: number | string, hint?: string): { row: HTMLElement; input: HTMLInputElement } {
  const input = el('input', { type: 'text', id, inputmode: 'decimal', className: 'num', value: String(value), autocomplete: 'off', spellcheck: 'false' }) as HTMLInputElement;
  const row = el('div', { className: 'setting-row' }, el('label', { for: id, className: 'field-label', text: label }), el('div', { className: 'setting-control' }, input, hint ? el('span', { className: 'field-hint', text: hint }) : null));
  return { row, input };
}

function round(x: number, digits = 4): string {
  return Number(x.toPrecision(digits)).toString();
}

export function openOrbitDialog(host: HTMLElement, editor: Editor, kind: OrbitKind, view: KeyframeCamera): void {
  const center: Vec3 = [...view.poi];
  const eye = eyeOf(view);
  const around = viewAround(center, eye);
  const seconds = editor.doc.keyframes.length >= 2 ? duration(editor.doc) : DEFAULT_ORBIT_SECONDS;
  const turns = field('orbit-turns', 'Turns', kind === 'orbit' ? 1 : 2, kind === 'orbit' ? 'one full turn loops' : undefined);
  const distance = field('orbit-distance', 'Distance', round(around.distance), 'from the POI; now the current distance');
  const elevation = field('orbit-elevation', 'Elevation (°)', round(around.elevationDeg, 3));
  const zoom = field('orbit-zoom', 'Distance factor', 0.01, 'end ÷ start distance, 1e-12 to 1e12 (< 1 zooms in)');
  const secondsField = field('orbit-duration', 'Duration (s)', round(seconds));
  const direction = el('select', { id: 'orbit-direction', 'aria-label': 'Direction' }, el('option', { value: '1', text: 'Counter-clockwise' }), el('option', { value: '-1', text: 'Clockwise' })) as HTMLSelectElement;
  const directionRow = el('div', { className: 'setting-row' }, el('label', { for: 'orbit-direction', className: 'field-label', text: 'Direction' }), el('div', { className: 'setting-control' }, direction));
  const error = el('p', { className: 'field-error', role: 'alert', hidden: true });
  const title = kind === 'orbit' ? 'Orbit' : 'Spiral';
  const read = (input: HTMLInputElement, name: string): number => {
    const v = Number(input.value.trim());
    if (input.value.trim() === '' || !Number.isFinite(v)) throw new RangeError(`${name} must be a number; got “${input.value}”.`);
    return v;
  };
  openModal(host, `New shot: ${title}`, 'orbit-dialog', (close) => {
    const create = el('button', { type: 'button', className: 'btn btn-primary', text: 'Create' });
    const cancel = el('button', { type: 'button', className: 'btn', text: 'Cancel', onclick: () => close() });
    create.addEventListener('click', () => {
      const core = editor.core;
      if (!core) {
        error.textContent = 'The interpolation core is not loaded; shots cannot be made.';
        error.hidden = false;
        return;
      }
      try {
        const options: OrbitShotOptions = {
          center,
          eye,
          distance: read(distance.input, 'Distance'),
          elevationDeg: read(elevation.input, 'Elevation'),
          turns: read(turns.input, 'Turns'),
          direction: direction.value === '-1' ? -1 : 1,
          zoom: kind === 'spiral' ? read(zoom.input, 'Distance factor') : 1,
          duration: read(secondsField.input, 'Duration'),
          fov: view.fov,
        };
        const shot = orbitShot(core, editor.doc, options);
        const replaced = editor.doc.keyframes.length;
        editor.history.apply(`New shot: ${title}`, () => shot.document);
        editor.setState({ selectedId: null, playhead: shot.document.keyframes[0]!.time });
        const loop = shot.closing !== null ? `, a closed loop (closing segment ${formatSeconds(shot.closing)})` : '';
        const was = replaced > 0 ? ` It replaced ${replaced} keyframe${replaced === 1 ? '' : 's'}; Undo brings ${replaced === 1 ? 'it' : 'them'} back.` : '';
        editor.setStatus(`${title}: ${shot.keyCount} keyframes${loop}, within ${shot.deviation.toExponential(1)} of the ideal ${kind === 'orbit' ? 'circle' : 'spiral'}.${was}`, 'success');
        close();
      } catch (e) {
        error.textContent = errorMessage(e);
        error.hidden = false;
      }
    });
    return [
      el('p', { text: `Around the current POI (${center.map((c) => round(c)).join(', ')}), starting from the current view.` }),
      turns.row,
      distance.row,
      elevation.row,
      directionRow,
      ...(kind === 'spiral' ? [zoom.row] : []),
      secondsField.row,
      error,
      el('div', { className: 'dialog-buttons' }, cancel, create),
    ];
  });
  turns.input.focus();
}
