/** The keyboard-shortcut overlay ("?"), generated from the action registry. */

import { shortcutLabels, type Action, type ActionGroup } from '../actions';
import type { Editor } from '../editor';
import { el } from '../../ui/dom';
import { icon } from '../../ui/icons';

const GROUPS: ActionGroup[] = ['Keyframes', 'Playback', 'Edit', 'View', 'File'];

const NAVIGATION_HELP: [string, string][] = [
  ['Drag', 'Orbit around the target'],
  ['Right-drag', 'Pan (also Shift+drag)'],
  ['Wheel', 'Zoom to the point under the cursor'],
  ['← → ↑ ↓', 'Orbit (while the viewport has the focus)'],
  ['Shift+← → ↑ ↓', 'Pan (while the viewport has the focus)'],
  ['+ / −', 'Zoom to the surface at the centre (while the viewport has the focus)'],
  ['Click glyph', 'Select its keyframe'],
  ['Double-click', 'A list row: go to its view'],
];

/** An action's key combinations as `<kbd>`s separated by " / " (Redo: Ctrl+Shift+Z / Ctrl+Y). */
function shortcutKeys(action: Action): (HTMLElement | string)[] {
  return shortcutLabels(action).flatMap((label, i) => (i === 0 ? [el('kbd', { text: label })] : [' / ', el('kbd', { text: label })]));
}

export function createHelpOverlay(editor: Editor, actions: readonly Action[]): HTMLElement {
  const close = el('button', { type: 'button', className: 'btn btn-icon', 'aria-label': 'Close keyboard shortcuts', title: 'Close (Esc)', onclick: () => editor.setState({ helpOpen: false }) }, icon('close'));
  const columns = GROUPS.map((group) =>
    el(
      'section',
      { className: 'help-group' },
      el('h3', { text: group }),
      el('dl', {}, ...actions.filter((a) => a.group === group && a.keys.length > 0).flatMap((a) => [el('dt', {}, ...shortcutKeys(a)), el('dd', { text: a.id === 'play-pause' ? 'Play / Pause' : a.label() })])),
    ),
  );
  const navigation = el('section', { className: 'help-group help-wide' }, el('h3', { text: 'Navigation' }), el('dl', {}, ...NAVIGATION_HELP.flatMap(([k, v]) => [el('dt', {}, el('kbd', { text: k })), el('dd', { text: v })])));
  const dialog = el('div', { className: 'dialog help-dialog', role: 'dialog', 'aria-modal': 'true', 'aria-label': 'Keyboard shortcuts' }, el('header', { className: 'dialog-header' }, el('h2', { text: 'Keyboard shortcuts' }), close), el('div', { className: 'help-columns' }, ...columns, navigation));
  const backdrop = el('div', { className: 'backdrop', hidden: true }, dialog);
  backdrop.addEventListener('pointerdown', (event) => {
    if (event.target === backdrop) editor.setState({ helpOpen: false });
  });
  let wasOpen = false;
  editor.onRefresh(() => {
    const open = editor.state.helpOpen;
    backdrop.hidden = !open;
    if (open && !wasOpen) close.focus();
    wasOpen = open;
  });
  return backdrop;
}
