/**
 * The one place where failures become a readable in-page message (never a blank
 * page or a bare stack trace): startup is wrapped in `runStartup`, and fatal
 * conditions found later (WebGL context lost) call `showErrorCard`.
 */

import { errorMessage } from '../../headless/model/errors';
import { el } from './dom';

/** A failure the user can understand: a title, a sentence, and an optional hint. */
export class UserFacingError extends Error {
  constructor(
    readonly title: string,
    message: string,
    readonly hint?: string,
  ) {
    super(message);
    this.name = 'UserFacingError';
  }
}

/** Replaces `host`'s content with an error card (role alert). */
export function showErrorCard(host: HTMLElement, title: string, message: string, hint?: string): HTMLElement {
  const card = el(
    'section',
    { className: 'error-card', role: 'alert', 'aria-labelledby': 'error-card-title' },
    el('h1', { id: 'error-card-title', text: title }),
    el('p', { text: message }),
    hint ? el('p', { className: 'error-hint', text: hint }) : null,
    el('button', { type: 'button', text: 'Reload', onclick: () => location.reload() }),
  );
  host.textContent = '';
  host.appendChild(el('div', { className: 'error-screen' }, card));
  return card;
}

/** Runs the editor's startup; any failure renders an error card in `host`. */
export async function runStartup(host: HTMLElement, start: () => Promise<void>): Promise<void> {
  try {
    await start();
  } catch (error) {
    console.error(error);
    if (error instanceof UserFacingError) {
      showErrorCard(host, error.title, error.message, error.hint);
    } else {
      showErrorCard(host, 'The editor could not start', errorMessage(error), 'Reload the page; if this persists, report the message above.');
    }
  }
}
