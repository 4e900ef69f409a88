/**
 * The status line: the latest message (role status, polite live region), the buttons
 * that come with it (e.g. Export JSON when autosave fails), and the path summary.
 */

import type { Editor, StatusMessage } from '../editor';
import { el, replaceChildren } from '../../ui/dom';
import { frameCount } from '../../../headless/model/time';

export function createStatusLine(editor: Editor): HTMLElement {
  const message = el('span', { className: 'status-message', role: 'status', 'aria-live': 'polite' });
  const summary = el('span', { className: 'status-summary' });
  const actions = el('span', { className: 'status-actions' });
  const root = el('footer', { className: 'status-line' }, message, actions, summary);
  let shown: StatusMessage | null = null;
  editor.onRefresh(() => {
    const { text, tone } = editor.status;
    if (message.textContent !== text) {
      message.textContent = text;
      // The line cuts long messages short; hovering shows all of it.
      message.title = text;
    }
    message.dataset.tone = tone;
    if (shown !== editor.status) {
      shown = editor.status;
      replaceChildren(actions, ...(shown.actions ?? []).map((a) => el('button', { type: 'button', className: 'btn btn-text btn-small', text: a.label, onclick: () => a.run() })));
    }
    const doc = editor.doc;
    const keys = doc.keyframes.length;
    const parts = [`${keys} keyframe${keys === 1 ? '' : 's'}`];
    const [start, end] = editor.playbackRange;
    if (keys >= 2) parts.push(`${(end - start).toFixed(2)} s`, `${frameCount(doc, end - start)} frames @ ${doc.settings.fps} fps`);
    if (editor.gaps.length > 0) parts.push(`${editor.gaps.length} gap${editor.gaps.length === 1 ? '' : 's'}`);
    summary.textContent = parts.join(' · ');
  });
  return root;
}
