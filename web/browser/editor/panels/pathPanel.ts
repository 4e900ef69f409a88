/**
 * Path summary: sample count, and the gaps the core found — each with its
 * time (click to move the playhead there), eye jump and rotation jump — and
 * the keyframes "Fix gaps" inserted, each with why it was inserted and
 * buttons to keep or remove it (accept or reject each insertion).
 */

import { openTransformPathDialog } from '../dialogs/transformPathDialog';
import type { Editor } from '../editor';
import type { PathCommands } from '../pathCommands';
import { keyframeLabels } from '../../../headless/model/document';
import { el, formatSeconds, replaceChildren } from '../../ui/dom';
import { sampleCount } from '../../../headless/core/layout';

export function createPathPanel(editor: Editor, paths: PathCommands, host: HTMLElement): HTMLElement {
  const transform = el('button', { type: 'button', className: 'btn btn-text btn-small', text: 'Move / rotate / scale path…', title: 'Move, rotate or scale every keyframe at once (FOV and timing unchanged)', onclick: () => openTransformPathDialog(host, editor) });
  const summary = el('p', { className: 'path-summary' });
  const gaps = el('ul', { className: 'gap-list', 'aria-label': 'Gaps' });
  const inserted = el('ul', { className: 'inserted-list', 'aria-label': 'Inserted keyframes' });
  const collisions = el('ul', { className: 'gap-list collision-list', 'aria-label': 'Collisions with the scene' });
  const root = el('section', { className: 'panel path-panel', 'aria-label': 'Path' }, el('header', { className: 'panel-header' }, el('h2', { text: 'Path' })), summary, gaps, collisions, inserted, transform);
  let renderedCollisions: unknown = null;
  editor.onRefresh(() => {
    transform.disabled = editor.doc.keyframes.length === 0;
    if (renderedCollisions === editor.collisions) return;
    renderedCollisions = editor.collisions;
    replaceChildren(
      collisions,
      ...editor.collisions.map((c) =>
        el(
          'li',
          {},
          el(
            'button',
            { type: 'button', className: 'gap-item collision-item', title: 'Move the playhead to where the eye path enters the scene geometry', onclick: () => editor.setState({ playhead: c.start }) },
            el('span', { className: 'collision-dot', 'aria-hidden': 'true' }),
            c.end > c.start ? `Eye passes through the scene ${formatSeconds(c.start)}–${formatSeconds(c.end)}` : `Eye touches the scene at ${formatSeconds(c.start)}`,
          ),
          el('span', { className: 'gap-detail', text: 'Add a keyframe near here to route the camera around it.' }),
        ),
      ),
    );
  });
  let rendered: unknown = null;
  let renderedInserted: unknown[] = [];
  editor.onRefresh(() => {
    const keys = editor.doc.keyframes;
    const review = editor.state.insertionReview;
    if (renderedInserted[0] === keys && renderedInserted[1] === review) return;
    renderedInserted = [keys, review];
    const labels = keyframeLabels(keys);
    replaceChildren(
      inserted,
      ...keys
        .filter((k) => k.origin === 'inserted')
        .map((k) => {
          const label = labels.get(k.id) ?? '?';
          const reason = review[k.id];
          return el(
            'li',
            {},
            el('span', { className: 'inserted-title', text: `Inserted ${label} at ${formatSeconds(k.time)}` }),
            reason ? el('span', { className: 'gap-detail', text: reason }) : el('span', { className: 'gap-detail', text: 'Added by Fix gaps.' }),
            el(
              'span',
              { className: 'inserted-actions' },
              ...(reason ? [el('button', { type: 'button', className: 'btn btn-text', text: 'Keep', 'aria-label': `Keep inserted keyframe ${label}`, onclick: () => paths.keepInserted(k.id) })] : []),
              el('button', { type: 'button', className: 'btn btn-text', text: 'Remove', 'aria-label': `Remove inserted keyframe ${label}`, onclick: () => paths.removeInserted(k.id) }),
            ),
          );
        }),
    );
  });
  editor.onRefresh(() => {
    const count = editor.samples ? sampleCount(editor.samples) : 0;
    summary.textContent = editor.sampleError
      ? `Cannot be computed: ${editor.sampleError}`
      : !editor.core
        ? 'No path: the interpolation core is not loaded.'
        : count > 0
          ? `${count} samples drawn (dots every ${Math.max(1, Math.ceil(count / 160))}). ${editor.gaps.length === 0 ? 'No gaps.' : ''}`
          : 'Add at least two keyframes to see the path.';
    summary.classList.toggle('error', editor.sampleError !== null);
    if (rendered === editor.gaps) return;
    rendered = editor.gaps;
    replaceChildren(
      gaps,
      ...editor.gaps.map((g) =>
        el(
          'li',
          {},
          el('button', { type: 'button', className: 'gap-item', title: 'Move the playhead to this gap', onclick: () => editor.setState({ playhead: g.time }) }, el('span', { className: 'gap-dot', 'aria-hidden': 'true' }), `Gap at ${formatSeconds(g.time)}`),
          el('span', { className: 'gap-detail', text: `eye jumps ${g.eyeJump.toPrecision(3)}, view turns ${g.rotationJumpDeg.toFixed(0)}°` }),
        ),
      ),
    );
  });
  return root;
}
