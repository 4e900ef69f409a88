/**
 * The in-page modal shell shared by the export and share-link dialogs (the look of
 * dialogs/confirmDialog.ts): a backdrop, a labelled dialog, Escape closes, and focus
 * returns to where it was.
 */

import { el } from '../../ui/dom';

export interface Modal {
  dialog: HTMLElement;
  close(): void;
}

let nextId = 0;

/**
 * Opens a dialog titled `title` with `body` in `host`; `onClose` runs once when it closes.
 * A click on the backdrop closes it unless `keepOnBackdrop()` says not now (e.g. while it works).
 */
export function openModal(
  host: HTMLElement,
  title: string,
  className: string,
  body: (close: () => void) => Node[],
  onClose: () => void = () => undefined,
  keepOnBackdrop: () => boolean = () => false,
): Modal {
  const previousFocus = document.activeElement as HTMLElement | null;
  const titleId = `modal-title-${++nextId}`;
  let open = true;
  const close = () => {
    if (!open) return;
    open = false;
    backdrop.remove();
    previousFocus?.focus?.();
    onClose();
  };
  const dialog = el('div', { className: `dialog ${className}`, role: 'dialog', 'aria-modal': 'true', 'aria-labelledby': titleId }, el('h2', { id: titleId, text: title }), ...body(close));
  const backdrop = el('div', { className: 'backdrop' }, dialog);
  backdrop.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape') return;
    event.stopPropagation();
    event.preventDefault();
    close();
  });
  backdrop.addEventListener('pointerdown', (event) => {
    if (event.target === backdrop && !keepOnBackdrop()) close();
  });
  host.appendChild(backdrop);
  return { dialog, close };
}
