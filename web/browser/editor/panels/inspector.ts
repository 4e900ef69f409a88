/**
 * The inspector: numeric editing of the selected keyframe's time, its timing
 * (hold, eases, segment duration: keyTimingFields.ts), POI, eye
 * (as its offset from the POI, the way the document stores it: full precision
 * at any zoom, with the absolute eye shown below), up and FOV. Editing the POI
 * keeps the eye where it is, as dragging it does. Each commit is validated
 * with web/headless/model's validateKeyframe; the issues appear inline under the field
 * group they name, and nothing changes.
 */

import type { Commands } from '../commands';
import type { Keyframe, Vec3 } from '../../../headless/model/document';
import { eyeOf, keyframeLabels, withPoi } from '../../../headless/model/document';
import { el, formatNumber } from '../../ui/dom';
import { numberField, type NumberField } from './numberField';
import { createKeyTimingFields } from './keyTimingFields';
import type { TimingCommands } from '../timingCommands';

type Group = 'time' | 'poi' | 'eyeOffset' | 'up' | 'fov';
type VectorGroup = 'poi' | 'eyeOffset' | 'up';
const VECTOR_GROUPS: readonly VectorGroup[] = ['poi', 'eyeOffset', 'up'];
const AXES = ['x', 'y', 'z'] as const;
const GROUP_TITLES: Record<Group, string> = { time: 'Time (s)', poi: 'POI', eyeOffset: 'Eye − POI', up: 'Up', fov: 'FOV °' };
const GROUP_NAMES: Record<Group, string> = { time: 'Keyframe time', poi: 'POI', eyeOffset: 'Eye offset', up: 'Up', fov: 'FOV' };

/** Which field group an issue path such as "keyframes[2].eyeOffset[1]" belongs to. */
export function groupOfIssuePath(path: string): Group | null {
  const match = /\.(time|poi|eyeOffset|up|fov)\b/.exec(path);
  return match ? (match[1] as Group) : null;
}

export function createInspector(commands: Commands, timing: TimingCommands): HTMLElement {
  const { editor } = commands;
  const keyTiming = createKeyTimingFields(editor, timing);
  const fields = new Map<string, NumberField>();
  const errors = new Map<Group, HTMLElement>();
  const title = el('h2', { text: 'Keyframe' });
  const handle = el('div', { className: 'segmented', role: 'group', 'aria-label': 'Gizmo moves' });
  const handleButtons = (['eye', 'poi'] as const).map((h) =>
    el('button', { type: 'button', className: 'btn btn-text btn-small', 'aria-pressed': 'false', text: h === 'eye' ? 'Move eye' : 'Move POI', title: `The scene gizmo moves the keyframe's ${h === 'eye' ? 'eye' : 'POI'}`, onclick: () => editor.setState({ gizmoHandle: h }) }),
  );
  handle.append(...handleButtons);

  const commitGroup = (group: Group, input: HTMLInputElement) => {
    const k = editor.selected;
    if (!k) return;
    // Untouched fields keep the document's exact value (the display is rounded).
    const read = (name: string, exact: number) => {
      const field = fields.get(name)!;
      if (!field.edited()) return exact;
      const text = field.input.value.trim();
      return text === '' ? Number.NaN : Number(text);
    };
    const vector = (g: VectorGroup): Vec3 => AXES.map((a, i) => read(`${g}-${a}`, k[g][i]!)) as Vec3;
    const patch: Partial<Omit<Keyframe, 'id'>> =
      group === 'time' ? { time: read('time', k.time) }
      : group === 'fov' ? { fov: read('fov', k.fov) }
      : group === 'poi' ? withPoi(k, vector('poi'))
      : { [group]: vector(group) };
    const issues = commands.editKeyframe(k.id, patch);
    const groupInputs = [...fields.entries()].filter(([name]) => name.startsWith(group)).map(([, f]) => f.input);
    for (const i of groupInputs) i.setAttribute('aria-invalid', String(issues.length > 0));
    const box = errors.get(group)!;
    box.textContent = issues.map((i) => i.message).join(' ');
    box.hidden = issues.length === 0;
    if (issues.length > 0) editor.setStatus(`Keyframe not changed: ${issues[0]!.message}`, 'error');
    else editor.setStatus(`Keyframe ${keyframeLabels(editor.doc.keyframes).get(k.id) ?? ''}: ${GROUP_NAMES[group]} changed.`, 'success');
  };

  const groupRow = (group: Group, names: string[], labels: string[]) => {
    const inputs = names.map((name, i) => {
      const { field, element } = numberField(labels[i]!, (_v, input) => commitGroup(group, input), { id: `inspector-${name}`, visibleLabel: names.length > 1 ? AXES[i] : undefined });
      fields.set(name, field);
      return element;
    });
    const error = el('p', { className: 'field-error', role: 'alert', hidden: true, id: `inspector-${group}-error` });
    errors.set(group, error);
    return el('div', { className: 'field-group' }, el('span', { className: 'group-label', text: GROUP_TITLES[group] }), el('div', { className: `inputs inputs-${names.length}` }, ...inputs), error);
  };

  const vectorRow = (g: VectorGroup) => groupRow(g, AXES.map((a) => `${g}-${a}`), AXES.map((a) => `${GROUP_NAMES[g]} ${a}`));
  const absoluteEye = el('p', { className: 'inspector-note', 'data-testid': 'inspector-eye' });
  const form = el(
    'div',
    { className: 'inspector-fields' },
    groupRow('time', ['time'], [GROUP_NAMES.time]),
    keyTiming.element,
    vectorRow('poi'),
    vectorRow('eyeOffset'),
    absoluteEye,
    vectorRow('up'),
    groupRow('fov', ['fov'], [GROUP_NAMES.fov]),
  );
  const empty = el('p', { className: 'panel-empty', text: 'Select a keyframe to edit its time, hold, eases, POI, eye offset, up and FOV.' });
  const root = el('section', { className: 'panel inspector', 'aria-label': 'Inspector' }, el('header', { className: 'panel-header' }, title, handle), form, empty);

  let lastSelected: string | null = null;
  editor.onRefresh(() => {
    const k = editor.selected;
    form.hidden = !k;
    handle.hidden = !k;
    empty.hidden = !!k;
    handleButtons.forEach((b, i) => b.setAttribute('aria-pressed', String((i === 0 ? 'eye' : 'poi') === editor.state.gizmoHandle)));
    if ((k?.id ?? null) !== lastSelected) {
      lastSelected = k?.id ?? null;
      for (const f of fields.values()) f.input.setAttribute('aria-invalid', 'false');
      for (const e of errors.values()) e.hidden = true;
      keyTiming.reset();
    }
    if (!k) {
      title.textContent = 'Keyframe';
      return;
    }
    title.textContent = `Keyframe ${keyframeLabels(editor.doc.keyframes).get(k.id) ?? ''}`;
    fields.get('time')!.show(k.time);
    fields.get('fov')!.show(k.fov);
    keyTiming.show(k);
    for (const g of VECTOR_GROUPS) AXES.forEach((a, i) => fields.get(`${g}-${a}`)!.show(k[g][i]!));
    absoluteEye.textContent = `Eye at ${eyeOf(k).map((c) => formatNumber(c, 5)).join(', ')} (editing the POI keeps the eye in place).`;
  });
  return root;
}
