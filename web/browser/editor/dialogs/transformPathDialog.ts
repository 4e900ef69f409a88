/**
 * "Move / rotate / scale path…" (the Path panel): numeric fields for moving, rotating
 * and scaling every keyframe at once about the path's centre (the mean POI, or a given
 * pivot), to line a path up with a scene that moved. FOV and timing stay as they are;
 * Apply is one undo entry (web/model/transformPath.ts).
 */
import { pathCentre, transformPath, type PathTransform } from '../../../headless/model/transformPath';
import type { Vec3 } from '../../../headless/model/document';
import { openModal } from './modal';
import { el } from '../../ui/dom';
import type { Editor } from '../editor';

function trio(prefix: string, label: string, values: Vec3): { row: HTMLElement; inputs: HTMLInputElement[] } {
  const inputs = (['X', 'Y', 'Z'] as const).map((axis, i) =>
    el('input', { type: 'text', id: `${prefix}-${axis.toLowerCase()}`, 'aria-label': `${label} ${axis}`, inputmode: 'decimal', className: 'num', value: String(values[i]), autocomplete: 'off', spellcheck: 'false' }) as HTMLInputElement,
  );
  const row = el('div', { className: 'setting-row' }, el('span', { className: 'field-label', text: label }), el('div', { className: 'setting-control transform-trio' }, ...inputs));
  return { row, inputs };
}

export function openTransformPathDialog(host: HTMLElement, editor: Editor): void {
  const keys = editor.doc.keyframes;
  if (keys.length === 0) return editor.setStatus('There is no path to move yet: add keyframes first.', 'warning');
  const centre = pathCentre(keys).map((c) => Number(c.toPrecision(6))) as Vec3;
  const move = trio('transform-move', 'Move', [0, 0, 0]);
  const rotate = trio('transform-rotate', 'Rotate (°)', [0, 0, 0]);
  const pivot = trio('transform-pivot', 'About', centre);
  const scale = el('input', { type: 'text', id: 'transform-scale', 'aria-label': 'Scale', inputmode: 'decimal', className: 'num', value: '1', autocomplete: 'off' }) as HTMLInputElement;
  const error = el('p', { className: 'field-error', role: 'alert', hidden: true });
  const numbers = (inputs: HTMLInputElement[], name: string): Vec3 =>
    inputs.map((input, i) => {
      const v = Number(input.value.trim());
      if (input.value.trim() === '' || !Number.isFinite(v)) throw new RangeError(`${name} ${'XYZ'[i]} must be a number; got “${input.value}”.`);
      return v;
    }) as Vec3;
  openModal(host, 'Move / rotate / scale path', 'transform-dialog', (close) => {
    const apply = el('button', { type: 'button', className: 'btn btn-primary', text: 'Apply' });
    apply.addEventListener('click', () => {
      try {
        const s = Number(scale.value.trim());
        if (!(s > 0) || !Number.isFinite(s)) throw new RangeError(`Scale must be a positive number; got “${scale.value}”.`);
        const t: PathTransform = { translate: numbers(move.inputs, 'Move'), rotateDeg: numbers(rotate.inputs, 'Rotate'), scale: s, pivot: numbers(pivot.inputs, 'About') };
        const doc = editor.doc;
        const next = transformPath(doc, t);
        if (next === doc) throw new RangeError('Nothing to apply: the transform changes nothing, or it would move keyframes beyond the document\'s coordinate limits.');
        editor.history.apply(`Move / rotate / scale path (${doc.keyframes.length} keyframes)`, () => next);
        editor.setStatus(`Moved all ${doc.keyframes.length} keyframes; FOV and timing unchanged. Undo puts them back.`, 'success');
        close();
      } catch (e) {
        error.textContent = e instanceof Error ? e.message : String(e);
        error.hidden = false;
      }
    });
    return [
      el('p', { text: `All ${keys.length} keyframes move together: rotation (about X, then Y, then Z) and scale about the point “About” (the path's centre), then the move.` }),
      move.row,
      rotate.row,
      el('div', { className: 'setting-row' }, el('label', { for: 'transform-scale', className: 'field-label', text: 'Scale' }), el('div', { className: 'setting-control' }, scale)),
      pivot.row,
      error,
      el('div', { className: 'dialog-buttons' }, el('button', { type: 'button', className: 'btn', text: 'Cancel', onclick: () => close() }), apply),
    ];
  });
  move.inputs[0]!.focus();
}
