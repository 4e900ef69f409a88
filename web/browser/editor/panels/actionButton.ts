/**
 * Buttons generated from the action registry: accessible name = the action's
 * label, tooltip = label + shortcut, aria-pressed for toggles, disabled when
 * the action is not enabled. `refreshActionButtons` re-reads all of them.
 */

import type { Action } from '../actions';
import { el } from '../../ui/dom';
import { icon } from '../../ui/icons';

export interface ActionButtonOptions {
  /** Show the label as text next to the icon (default: icon only). */
  text?: boolean;
  className?: string;
}

const bound = new Map<HTMLButtonElement, Action>();

export function actionButton(action: Action, options: ActionButtonOptions = {}): HTMLButtonElement {
  const button = el('button', {
    type: 'button',
    className: `btn${options.text ? ' btn-text' : ' btn-icon'}${options.className ? ` ${options.className}` : ''}`,
    'data-action': action.id,
    onclick: () => performAction(action),
  });
  if (action.icon) button.appendChild(icon(action.icon));
  if (options.text) button.appendChild(el('span', { className: 'btn-label' }));
  bound.set(button, action);
  updateButton(button, action);
  return button;
}

function updateButton(button: HTMLButtonElement, action: Action): void {
  const label = action.label();
  const reason = action.unavailable?.() ?? null;
  const title = reason ? `${label} — ${reason}` : action.shortcut ? `${label} (${action.shortcut})` : label;
  if (button.getAttribute('aria-label') !== label) {
    button.setAttribute('aria-label', label);
    const text = button.querySelector('.btn-label');
    if (text) text.textContent = label;
  }
  if (button.title !== title) button.title = title;
  // Unavailable: shown disabled (aria-disabled) but still clickable, so a click can explain.
  if (reason) {
    button.setAttribute('aria-disabled', 'true');
    button.setAttribute('aria-description', reason);
  } else {
    button.removeAttribute('aria-disabled');
    button.removeAttribute('aria-description');
  }
  button.disabled = !reason && !action.enabled();
  if (action.pressed) button.setAttribute('aria-pressed', String(action.pressed()));
}

/**
 * Performs `action` if it is enabled, then refreshes every action button at once: a
 * toggle shows its new state immediately, not at the next animation frame (the
 * editor's refresh), which a busy GPU can hold back for seconds.
 */
export function performAction(action: Action): void {
  if (action.enabled()) action.perform();
  refreshActionButtons();
}

/** Re-reads label, enabled and pressed state of every action button still in the page. */
export function refreshActionButtons(): void {
  for (const [button, action] of bound) {
    if (!button.isConnected) continue;
    updateButton(button, action);
  }
}
