/**
 * A labelled numeric text field committing on Enter or blur, with an inline
 * error message slot. Text (not type=number) so that invalid input reaches
 * validation and gets a message instead of being silently dropped.
 */

import { el, formatNumber } from '../../ui/dom';

export interface NumberField {
  input: HTMLInputElement;
  /** Shows `value` unless the user is editing this field. */
  show(value: number): void;
  /** True when the text differs from the value last shown (the user typed something). */
  edited(): boolean;
}

export function numberField(label: string, onCommit: (value: number, input: HTMLInputElement) => void, options: { id: string; visibleLabel?: string }): { field: NumberField; element: HTMLElement } {
  const input = el('input', { type: 'text', inputmode: 'decimal', id: options.id, 'aria-label': label, spellcheck: 'false', autocomplete: 'off', className: 'num' });
  let shown = '';
  /** The user typed since the field last showed a value or committed. */
  let dirty = false;
  input.addEventListener('input', () => (dirty = true));
  const commit = () => {
    const text = input.value.trim();
    dirty = false;
    if (text === shown) return;
    onCommit(text === '' ? Number.NaN : Number(text), input);
  };
  input.addEventListener('change', commit);
  input.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') {
      event.preventDefault();
      commit();
    } else if (event.key === 'Escape') {
      input.value = shown;
      dirty = false;
      input.blur();
    }
  });
  const element = options.visibleLabel ? el('label', { className: 'field', for: options.id }, el('span', { className: 'field-label', text: options.visibleLabel }), input) : input;
  return {
    element,
    field: {
      input,
      edited: () => input.value.trim() !== shown,
      show(value: number) {
        const text = formatNumber(value, 5);
        if (dirty && document.activeElement === input) return;
        // Keep rejected input visible next to its message until it is fixed or the selection changes.
        if (input.getAttribute('aria-invalid') === 'true') return;
        shown = text;
        if (input.value !== text) input.value = text;
        input.title = String(value);
      },
    },
  };
}
