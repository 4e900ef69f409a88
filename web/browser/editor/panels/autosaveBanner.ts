/**
 * The autosave banner: while autosave fails (storage full, or an unreadable earlier
 * autosave that cannot be backed up is in the way), a message over the viewport says that
 * the changes are not saved in this browser, with the buttons that help (Export JSON, and
 * for a held autosave: download it, discard it). It stays until autosave works again — a
 * status-line message would be replaced by the next edit's.
 */

import type { StatusAction } from '../editor';
import { el, replaceChildren } from '../../ui/dom';

export interface AutosaveBanner {
  element: HTMLElement;
  show(message: string, actions: readonly StatusAction[]): void;
  hide(): void;
}

export function createAutosaveBanner(): AutosaveBanner {
  const text = el('span', { className: 'banner-text' });
  const buttons = el('span', { className: 'banner-actions' });
  const element = el('div', { className: 'viewport-banner autosave-banner', role: 'alert', 'aria-label': 'Autosave problem', hidden: true }, text, buttons);
  let shown = '';
  return {
    element,
    show(message, actions) {
      element.hidden = false;
      const key = `${message}\n${actions.map((a) => a.label).join('\n')}`;
      if (key === shown) return;
      shown = key;
      text.textContent = message;
      replaceChildren(buttons, ...actions.map((a) => el('button', { type: 'button', className: 'btn btn-text btn-small', text: a.label, onclick: () => a.run() })));
    },
    hide() {
      element.hidden = true;
      shown = '';
    },
  };
}
