/**
 * Shows a share link in a read-only text field when the clipboard refuses it, selected so
 * the user can copy it with Ctrl+C / ⌘C.
 */

import { el } from '../../ui/dom';
import { openModal } from './modal';

export function openLinkDialog(host: HTMLElement, url: string, message: string): void {
  const field = el('input', { type: 'text', readonly: true, className: 'link-field', 'aria-label': 'Share link', spellcheck: 'false' });
  field.value = url;
  field.addEventListener('focus', () => field.select());
  openModal(host, 'Share link', 'link-dialog', (close) => [
    el('p', { text: message }),
    field,
    el('div', { className: 'dialog-buttons' }, el('button', { type: 'button', className: 'btn btn-text btn-primary', text: 'Close', onclick: close })),
  ]);
  field.focus();
}
