/**
 * The keyframe panel: a listbox of keyframes in time order (label, time,
 * origin), selection by click or arrow keys, and the keyframe action buttons.
 */

import type { Action, ActionId } from '../actions';
import type { Commands } from '../commands';
import { keyframeLabels } from '../../../headless/model/document';
import { distinctTimeLabels } from '../../../headless/model/time';
import { el, replaceChildren } from '../../ui/dom';
import { actionButton } from './actionButton';

const KEY_ACTIONS: ActionId[] = ['go-to-keyframe', 'set-to-view', 'pick-poi', 'duplicate-keyframe', 'delete-keyframe'];

export function createKeyframePanel(commands: Commands, actions: readonly Action[]): HTMLElement {
  const { editor } = commands;
  const byId = (id: ActionId) => actions.find((a) => a.id === id)!;
  const count = el('span', { className: 'panel-count' });
  const list = el('ul', { className: 'keyframe-list', role: 'listbox', 'aria-label': 'Keyframes', tabindex: 0 });
  const empty = el('p', { className: 'panel-empty', text: 'No keyframes yet. Frame a view and press Add keyframe (K).' });
  const root = el(
    'section',
    { className: 'panel keyframe-panel', 'aria-label': 'Keyframes panel' },
    el('header', { className: 'panel-header' }, el('h2', { text: 'Keyframes' }), count),
    list,
    empty,
    el('div', { className: 'button-row' }, ...KEY_ACTIONS.map((id) => actionButton(byId(id)))),
  );

  list.addEventListener('keydown', (event) => {
    if (event.key !== 'ArrowDown' && event.key !== 'ArrowUp') return;
    event.preventDefault();
    commands.stepKeyframe(event.key === 'ArrowDown' ? 1 : -1);
  });

  let rendered: unknown[] = [];
  editor.onRefresh(() => {
    const keys = editor.doc.keyframes;
    const selectedId = editor.state.selectedId;
    count.textContent = String(keys.length);
    empty.hidden = keys.length > 0;
    if (rendered[0] === keys && rendered[1] === selectedId) return;
    rendered = [keys, selectedId];
    const labels = keyframeLabels(keys);
    const times = distinctTimeLabels(keys.map((k) => k.time));
    replaceChildren(
      list,
      ...keys.map((k, i) => {
        const label = labels.get(k.id) ?? '?';
        const selected = k.id === selectedId;
        const item = el(
          'li',
          {
            role: 'option',
            id: `keyframe-option-${k.id}`,
            'aria-selected': String(selected),
            'aria-label': `Keyframe ${label} at ${times[i]}${k.origin === 'inserted' ? ' (inserted)' : ''}`,
            className: `keyframe-item${selected ? ' selected' : ''}`,
            onclick: () => commands.select(k.id),
            ondblclick: () => {
              commands.select(k.id);
              commands.goToSelected();
            },
          },
          el('span', { className: `key-badge${k.origin === 'inserted' ? ' inserted' : ''}`, text: label }),
          el('span', { className: 'key-time', text: times[i] }),
          el('span', { className: 'key-origin', text: k.origin === 'inserted' ? 'inserted' : `${k.fov.toFixed(0)}° fov` }),
        );
        return item;
      }),
    );
    if (selectedId) {
      list.setAttribute('aria-activedescendant', `keyframe-option-${selectedId}`);
      list.querySelector('.selected')?.scrollIntoView({ block: 'nearest' });
    } else list.removeAttribute('aria-activedescendant');
  });
  return root;
}
