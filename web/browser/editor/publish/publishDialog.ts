/**
 * The Publish dialog: progress while the scene uploads (bytes and percent, Cancel), then the
 * shot's link with Copy and the private delete link with Copy — or the server's reason when
 * publishing failed. Built on the shared modal shell (dialogs/modal.ts).
 */
import { el, replaceChildren } from '../../ui/dom';
import { openModal, type Modal } from '../dialogs/modal';

export interface PublishedLinks {
  /** Absolute link to the shot in the editor. */
  url: string;
  /** Absolute link that deletes the shot (carries the secret token). */
  deleteUrl: string;
  /** Absolute link to the shot in the player view, when this editor has one. */
  playerUrl?: string;
}

const MB = 1e6;

export class PublishDialog {
  private readonly modal: Modal;
  private readonly body: HTMLElement;
  private readonly abort = new AbortController();
  private closed = false;
  private progressView: { step: HTMLElement; bar: HTMLProgressElement; detail: HTMLElement } | null = null;

  constructor(host: HTMLElement) {
    this.body = el('div', { className: 'publish-body' });
    this.modal = openModal(host, 'Publish', 'publish-dialog', () => [this.body], () => {
      this.closed = true;
      this.abort.abort();
    });
  }

  /** Aborted when the user cancels or closes the dialog. */
  get signal(): AbortSignal {
    return this.abort.signal;
  }

  get isOpen(): boolean {
    return !this.closed;
  }

  /** A step in progress; with `total`, a progress bar of `done` / `total` bytes. */
  progress(text: string, done?: number, total?: number): void {
    if (this.closed) return;
    const view = (this.progressView ??= this.buildProgressView());
    view.step.textContent = text;
    if (done !== undefined && total !== undefined) {
      view.bar.max = Math.max(1, total);
      view.bar.value = done;
      view.detail.textContent = `${(done / MB).toFixed(1)} of ${(total / MB).toFixed(1)} MB (${Math.floor((100 * done) / Math.max(1, total))} %)`;
    } else {
      view.bar.removeAttribute('value');
      view.detail.textContent = '';
    }
  }

  private buildProgressView(): { step: HTMLElement; bar: HTMLProgressElement; detail: HTMLElement } {
    const step = el('p', { className: 'publish-step' });
    const bar = el('progress', { 'aria-label': 'Upload progress' });
    const detail = el('p', { className: 'publish-detail' });
    const cancel = el('button', { type: 'button', className: 'btn btn-text', text: 'Cancel', onclick: () => this.modal.close() });
    replaceChildren(this.body, step, bar, detail, el('div', { className: 'dialog-buttons' }, cancel));
    cancel.focus();
    return { step, bar, detail };
  }

  published(links: PublishedLinks, note: string, copy: (text: string, what: string) => Promise<boolean>): void {
    if (this.closed) return;
    this.progressView = null;
    const row = (label: string, url: string, what: string) => {
      const field = el('input', { type: 'text', readonly: true, className: 'link-field', 'aria-label': label, spellcheck: 'false' });
      field.value = url;
      field.addEventListener('focus', () => field.select());
      const feedback = el('span', { className: 'publish-copied', role: 'status' });
      const button = el('button', {
        type: 'button',
        className: 'btn btn-text',
        text: 'Copy',
        'aria-label': `Copy ${what}`,
        onclick: async () => {
          const ok = await copy(url, what);
          feedback.textContent = ok ? 'Copied' : 'Press Ctrl+C (⌘C) to copy';
          if (!ok) field.select();
        },
      });
      return el('div', { className: 'publish-link-row' }, field, button, feedback);
    };
    replaceChildren(
      this.body,
      el('p', { text: `Published. Anyone who can reach this server opens the shot — document and scene — with this link. ${note}` }),
      row('Shot link', links.url, 'link'),
      links.playerUrl ? el('p', { className: 'publish-label', text: 'In the player view:' }) : null,
      links.playerUrl ? row('Player link', links.playerUrl, 'player link') : null,
      el('p', { className: 'publish-label', text: 'Delete link — keep it private: whoever has it can delete the shot.' }),
      row('Delete link', links.deleteUrl, 'delete link'),
      el('div', { className: 'dialog-buttons' }, el('button', { type: 'button', className: 'btn btn-text btn-primary', text: 'Done', onclick: () => this.modal.close() })),
    );
    this.body.querySelector<HTMLButtonElement>('button[aria-label="Copy link"]')?.focus();
  }

  failed(message: string): void {
    if (this.closed) return;
    this.progressView = null;
    replaceChildren(
      this.body,
      el('p', { className: 'publish-error', role: 'alert', text: `${message} Your document is unchanged.` }),
      el('div', { className: 'dialog-buttons' }, el('button', { type: 'button', className: 'btn btn-text btn-primary', text: 'Close', onclick: () => this.modal.close() })),
    );
  }
}
