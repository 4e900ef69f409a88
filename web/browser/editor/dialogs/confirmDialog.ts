/** A small in-page confirmation dialog (never window.confirm). Resolves true for the confirm button. */

import { el } from '../../ui/dom';

export interface ConfirmOptions {
  title: string;
  message: string;
  confirmLabel: string;
  cancelLabel: string;
}

export function confirmDialog(host: HTMLElement, options: ConfirmOptions): Promise<boolean> {
  return new Promise((resolve) => {
    const previousFocus = document.activeElement as HTMLElement | null;
    const close = (result: boolean) => {
      backdrop.remove();
      previousFocus?.focus?.();
      resolve(result);
    };
    const confirm = el('button', { type: 'button', className: 'btn btn-text btn-primary', text: options.confirmLabel, onclick: () => close(true) });
    const cancel = el('button', { type: 'button', className: 'btn btn-text', text: options.cancelLabel, onclick: () => close(false) });
    const dialog = el(
      'div',
      { className: 'dialog', role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': 'confirm-title', 'aria-describedby': 'confirm-message' },
      el('h2', { id: 'confirm-title', text: options.title }),
      el('p', { id: 'confirm-message', text: options.message }),
      el('div', { className: 'dialog-buttons' }, cancel, confirm),
    );
    const backdrop = el('div', { className: 'backdrop' }, dialog);
    backdrop.addEventListener('keydown', (event) => {
      if (event.key === 'Escape') {
        event.stopPropagation();
        event.preventDefault();
        close(false);
      }
    });
    host.appendChild(backdrop);
    confirm.focus();
  });
}
