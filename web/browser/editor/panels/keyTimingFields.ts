/**
 * The inspector's timing block for the selected keyframe: "Hold (s)", "Ease in" / "Ease
 * out" (checkboxes) with their strengths (%), and "Segment duration (s)" — the time to
 * the next keyframe (editing it moves the later keyframes with it). A note says when the
 * camera arrives in playback. Each commit is one undo entry through TimingCommands; a
 * refused value keeps its text and shows why.
 */
import type { Issue, Keyframe } from '../../../headless/model/document';
import { keyframeLabels } from '../../../headless/model/document';
import type { Editor } from '../editor';
import type { EaseSide, TimingCommands } from '../timingCommands';
import { loopClosing, pathEnd } from '../../../headless/model/time';
import { el, formatSeconds } from '../../ui/dom';
import { numberField, type NumberField } from './numberField';

/** Strength a newly ticked ease gets: the full ramp (the whole run eases). */
const DEFAULT_EASE_STRENGTH = 1;

export interface KeyTimingFields {
  element: HTMLElement;
  show(k: Keyframe): void;
  /** Clears error marks (another keyframe was selected). */
  reset(): void;
}

export function createKeyTimingFields(editor: Editor, timing: TimingCommands): KeyTimingFields {
  const error = el('p', { className: 'field-error', role: 'alert', hidden: true, id: 'inspector-timing-error' });
  const fields: NumberField[] = [];
  const report = (issues: Issue[], input: HTMLInputElement | null) => {
    for (const f of fields) f.input.setAttribute('aria-invalid', 'false');
    input?.setAttribute('aria-invalid', String(issues.length > 0));
    error.textContent = issues.map((i) => i.message).join(' ');
    error.hidden = issues.length === 0;
    if (issues.length > 0) editor.setStatus(`Keyframe not changed: ${issues[0]!.message}`, 'error');
  };
  const selectedId = () => editor.selected?.id;

  const hold = numberField('Hold (s)', (v, input) => {
    const id = selectedId();
    if (id) report(timing.setHold(id, v), input);
  }, { id: 'inspector-hold' });
  const segment = numberField('Segment duration (s)', (v, input) => {
    const id = selectedId();
    if (id) report(timing.setSegmentDuration(id, v), input);
  }, { id: 'inspector-segment' });
  fields.push(hold.field, segment.field);

  const easeControl = (side: EaseSide) => {
    const name = side === 'in' ? 'Ease in' : 'Ease out';
    const box = el('input', { type: 'checkbox', id: `inspector-ease-${side}` });
    const strength = numberField(`${name} strength (%)`, (v, input) => {
      const id = selectedId();
      if (id) report(timing.setEase(id, side, v / 100), input);
    }, { id: `inspector-ease-${side}-strength` });
    fields.push(strength.field);
    box.addEventListener('change', () => {
      const id = selectedId();
      if (id) report(timing.setEase(id, side, box.checked ? DEFAULT_EASE_STRENGTH : 0), null);
    });
    const label = el('label', { className: 'ease-toggle', for: box.id }, box, el('span', { text: name }));
    const row = el('div', { className: 'ease-row' }, label, strength.element, el('span', { className: 'unit', text: '%' }));
    return { side, box, label, strength: strength.field, row };
  };
  const eases = [easeControl('in'), easeControl('out')];

  const arrival = el('p', { className: 'inspector-note', 'data-testid': 'inspector-timing-note' });
  const row = (title: string, forId: string, control: HTMLElement) =>
    el('div', { className: 'field-group' }, el('label', { className: 'group-label', for: forId, text: title }), el('div', { className: 'inputs inputs-1' }, control));
  const element = el(
    'div',
    { className: 'key-timing', role: 'group', 'aria-label': 'Keyframe timing' },
    row('Hold (s)', 'inspector-hold', hold.element),
    el('div', { className: 'field-group' }, el('span', { className: 'group-label', text: 'Ease' }), el('div', { className: 'ease-rows' }, ...eases.map((e) => e.row))),
    row('Segment (s)', 'inspector-segment', segment.element),
    arrival,
    error,
  );

  return {
    element,
    reset() {
      for (const f of fields) f.input.setAttribute('aria-invalid', 'false');
      error.hidden = true;
    },
    show(k) {
      const keys = editor.doc.keyframes;
      const i = keys.findIndex((x) => x.id === k.id);
      const loop = loopClosing(keys, editor.doc.settings) !== null;
      const last = i === keys.length - 1;
      // A loop's last keyframe leads into the closing segment, back to the first keyframe.
      const nextKey = last ? (loop ? keys[0] : undefined) : keys[i + 1];
      hold.field.show(k.hold ?? 0);
      for (const e of eases) {
        const value = (e.side === 'in' ? k.easeIn : k.easeOut) ?? 0;
        // On an open path nothing arrives at the first keyframe, nothing leaves the last one.
        const pointless = !loop && (e.side === 'in' ? i === 0 : last);
        e.box.checked = value > 0;
        e.box.disabled = pointless;
        e.label.title = pointless
          ? (e.side === 'in' ? 'The first keyframe: the camera does not arrive here' : 'The last keyframe: the camera does not leave here')
          : e.side === 'in'
            ? (loop && i === 0 ? 'The camera slows down to rest as it arrives back here at the loop\'s end' : 'The camera slows down to rest as it arrives here')
            : 'The camera starts from rest as it leaves here';
        e.strength.show(Math.round((value > 0 ? value : DEFAULT_EASE_STRENGTH) * 1000) / 10);
        e.strength.input.disabled = value === 0;
      }
      segment.field.input.disabled = !nextKey;
      segment.field.input.placeholder = nextKey ? '' : 'last keyframe';
      if (!nextKey) segment.field.input.value = '';
      else segment.field.show(last ? pathEnd(keys, editor.doc.settings) - k.time : nextKey.time - k.time);
      const labels = keyframeLabels(keys);
      const plays = editor.warp && i >= 0 ? editor.warp.playbackTimeOfKey(i) : k.time;
      const next = !nextKey ? '' : last ? ` Segment back to ${labels.get(nextKey.id)} (closing the loop).` : ` Segment to ${labels.get(nextKey.id)}.`;
      arrival.textContent = `Reached at ${formatSeconds(plays)} in playback${(k.hold ?? 0) > 0 ? `, left at ${formatSeconds(plays + (k.hold ?? 0))}` : ''}.${next}`;
    },
  };
}
