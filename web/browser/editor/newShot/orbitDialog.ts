/**
 * New shot… → Orbit / Spiral: the dialog. The centre is the current POI (what the
 * view looks at), or a point the user picks on the scene ("Pick centre…" closes the
 * dialog for one click and reopens it around that point, the other fields as they were);
 * distance and elevation default to the current view's from that centre. Create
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

/** The fields a "Pick centre…" round trip keeps as the user left them (distance and elevation follow the new centre). */
export interface OrbitDraft {
  turns: string;
  direction: string;
  zoom: string;
  duration: string;
}

export interface OrbitDialogOptions {
  /** A centre the user picked; default the view's POI. */
  center?: Vec3;
  /** Field values to start from (after a pick). */
  draft?: OrbitDraft;
  /** Offered as "Pick centre…": close the dialog, let the user click a point, reopen with it. */
  pickCentre?: (draft: OrbitDraft) => void;
}

export function openOrbitDialog(host: HTMLElement, editor: Editor, kind: OrbitKind, view: KeyframeCamera, options: OrbitDialogOptions = {}): void {
  const picked = options.center !== undefined;
  const center: Vec3 = [...(options.center ?? view.poi)];
  const eye = eyeOf(view);
  const around = viewAround(center, eye);
  const seconds = editor.doc.keyframes.length >= 2 ? duration(editor.doc) : DEFAULT_ORBIT_SECONDS;
  const draft = options.draft;
  const turns = field('orbit-turns', 'Turns', draft?.turns ?? (kind === 'orbit' ? 1 : 2), kind === 'orbit' ? 'one full turn loops' : undefined);
  const distance = field('orbit-distance', 'Distance', round(around.distance), `from the ${picked ? 'centre' : 'POI'}; now the current distance`);
  const elevation = field('orbit-elevation', 'Elevation (°)', round(around.elevationDeg, 3));
  const zoom = field('orbit-zoom', 'Distance factor', draft?.zoom ?? 0.01, 'end ÷ start distance, 1e-12 to 1e12 (< 1 zooms in)');
  const secondsField = field('orbit-duration', 'Duration (s)', draft?.duration ?? round(seconds));
  const direction = el('select', { id: 'orbit-direction', 'aria-label': 'Direction' }, el('option', { value: '1', text: 'Counter-clockwise' }), el('option', { value: '-1', text: 'Clockwise' })) as HTMLSelectElement;
  if (draft) direction.value = draft.direction;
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
    const pick = options.pickCentre;
    const pickButton = pick
      ? el('button', {
          type: 'button',
          className: 'btn btn-small',
          id: 'orbit-pick-centre',
          text: 'Pick centre…',
          title: 'Close this dialog, click the point to turn around, and come back here',
          onclick: () => {
            const kept: OrbitDraft = { turns: turns.input.value, direction: direction.value, zoom: zoom.input.value, duration: secondsField.input.value };
            close();
            pick(kept);
          },
        })
      : null;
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
      el('p', { className: 'orbit-centre' }, el('span', { id: 'orbit-centre-text', text: `Around ${picked ? 'the picked point' : 'the current POI'} (${center.map((c) => round(c)).join(', ')}), starting from the current view.` }), pickButton ? ' ' : null, pickButton),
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
