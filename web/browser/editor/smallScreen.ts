/**
 * The editor on a small screen (a phone, or a tablet held upright): the editor is a desktop
 * tool — three columns of panels around the viewport need about 900 CSS px — so below that
 * width a notice covers it and says so, with the two ways on: "Play this shot" opens the
 * current document in the player (web/browser/player, which is made for touch screens), and
 * "Use the editor anyway" dismisses the notice for this page, leaving the editor stacked in
 * one scrolling column (smallScreen.css). Wider windows never see the notice; turning a
 * tablet sideways hides it (a media query, not a check at startup).
 */
import './smallScreen.css';
import { encodeShareLink } from '../../headless/export/share';
import type { CameraDocument } from '../../headless/model/document';
import { el } from '../ui/dom';
import { playerUrl } from './io/shareLinks';

/** The narrowest window the editor's layout is made for, CSS px (keep in step with smallScreen.css). */
export const EDITOR_MIN_WIDTH = 900;

/** The notice for windows narrower than EDITOR_MIN_WIDTH; `currentDocument` is read when the user asks to play. */
export function createSmallScreenNotice(currentDocument: () => CameraDocument): HTMLElement {
  const why = el('p', { className: 'small-screen-why', role: 'status' });
  const play = () => {
    const doc = currentDocument();
    if (doc.keyframes.length < 2) {
      why.textContent = `The document has ${doc.keyframes.length} keyframe(s); a shot needs at least 2 to play.`;
      return;
    }
    window.location.assign(encodeShareLink(doc, playerUrl(window.location.href)).url);
  };
  const notice = el(
    'div',
    { className: 'small-screen-notice', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'small-screen-title' },
    el(
      'div',
      { className: 'dialog small-screen-card' },
      el('h2', { id: 'small-screen-title', text: 'The editor needs a larger screen' }),
      el('p', { text: `The OptFlowCam editor is made for a window at least ${EDITOR_MIN_WIDTH} px wide: a computer, or a tablet held sideways. On this screen you can watch the shot in the player, which works by touch.` }),
      why,
      el(
        'div',
        { className: 'dialog-buttons' },
        el('button', { type: 'button', className: 'btn btn-text', text: 'Use the editor anyway', onclick: () => notice.remove() }),
        el('button', { type: 'button', className: 'btn btn-primary', text: 'Play this shot', onclick: play }),
      ),
    ),
  );
  return notice;
}
