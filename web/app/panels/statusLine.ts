/** The status line: the latest message (role status, polite live region) and the path summary. */

import type { Editor } from '../editor';
import { el } from '../dom';
import { duration, frameCount } from '../../model/time';

export function createStatusLine(editor: Editor): HTMLElement {
  const message = el('span', { className: 'status-message', role: 'status', 'aria-live': 'polite' });
  const summary = el('span', { className: 'status-summary' });
  const root = el('footer', { className: 'status-line' }, message, summary);
  editor.onRefresh(() => {
    const { text, tone } = editor.status;
    if (message.textContent !== text) {
      message.textContent = text;
      // The line cuts long messages short; hovering shows all of it.
      message.title = text;
    }
    message.dataset.tone = tone;
    const doc = editor.doc;
    const keys = doc.keyframes.length;
    const parts = [`${keys} keyframe${keys === 1 ? '' : 's'}`];
    if (keys >= 2) parts.push(`${duration(doc).toFixed(2)} s`, `${frameCount(doc)} frames @ ${doc.settings.fps} fps`);
    if (editor.gaps.length > 0) parts.push(`${editor.gaps.length} gap${editor.gaps.length === 1 ? '' : 's'}`);
    summary.textContent = parts.join(' · ');
  });
  return root;
}
