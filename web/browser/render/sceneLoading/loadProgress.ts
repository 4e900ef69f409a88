/**
 * The loading bar over the viewport while a scene file opens: the file's name, what is
 * happening (reading, decoding), bytes read of the total, and Cancel. The current scene stays
 * on screen underneath until the new one is ready.
 */
import { el } from '../../ui/dom';
import { formatBytes } from '../../../headless/gltf/limits';

export class LoadProgress {
  readonly element: HTMLElement;
  private readonly title: HTMLElement;
  private readonly detail: HTMLElement;
  private readonly bar: HTMLProgressElement;
  private controller: AbortController | null = null;

  constructor(host: HTMLElement) {
    this.title = el('span', { className: 'load-progress-title' });
    this.detail = el('span', { className: 'load-progress-detail' });
    this.bar = el('progress', { max: 1, value: 0, 'aria-label': 'Loading progress' });
    const cancel = el('button', { type: 'button', text: 'Cancel', title: 'Stop loading; the current scene stays' });
    cancel.addEventListener('click', () => this.controller?.abort());
    this.element = el('div', { className: 'load-progress', role: 'group', 'aria-label': 'Loading scene', 'data-testid': 'load-progress', hidden: true }, this.title, this.bar, this.detail, cancel);
    host.appendChild(this.element);
  }

  /** Shows the bar for `fileName`; the signal aborts on Cancel (or when a newer load starts). */
  begin(fileName: string): AbortSignal {
    this.controller?.abort();
    this.controller = new AbortController();
    this.title.textContent = `Opening ${fileName}`;
    this.detail.textContent = '';
    this.bar.removeAttribute('value');
    this.element.hidden = false;
    return this.controller.signal;
  }

  /** Reading: `loaded` of `total` bytes. */
  reading(loaded: number, total: number): void {
    this.bar.max = Math.max(1, total);
    this.bar.value = loaded;
    this.detail.textContent = `Reading ${formatBytes(loaded)} of ${formatBytes(total)}`;
  }

  /** A step without a byte count (decoding, sorting): the bar becomes indeterminate. */
  step(text: string): void {
    this.bar.removeAttribute('value');
    this.detail.textContent = text;
  }

  /** Hides the bar (done, failed or cancelled) if `signal` is still the current load's. */
  end(signal: AbortSignal): void {
    if (this.controller?.signal !== signal) return;
    this.controller = null;
    this.element.hidden = true;
  }
}
