/**
 * Tiny DOM construction helpers for the editor UI. No framework: panels build
 * their elements once and update text/attributes when the editor state changes.
 */

type Child = Node | string | null | undefined | false;
type Props = Record<string, string | number | boolean | undefined | EventListener>;

/** Creates an element; `on*` function props become listeners, others attributes. */
export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Props = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (value === undefined || value === false) continue;
    if (typeof value === 'function') {
      node.addEventListener(key.slice(2).toLowerCase(), value);
    } else if (key === 'text') {
      node.textContent = String(value);
    } else {
      node.setAttribute(key === 'className' ? 'class' : key, value === true ? '' : String(value));
    }
  }
  append(node, children);
  return node;
}

export function append(parent: Node, children: readonly Child[]): void {
  for (const child of children) {
    if (child === null || child === undefined || child === false) continue;
    parent.appendChild(typeof child === 'string' ? document.createTextNode(child) : child);
  }
}

/**
 * Opens the browser's file chooser for one file; `onFile` gets the chosen file. The input
 * lives in `host` only while the chooser is open, so the page keeps a single permanent
 * file input (the scene's).
 */
export function chooseFile(host: HTMLElement, accept: string, label: string, onFile: (file: File) => void): void {
  chooseFiles(host, accept, label, (files) => onFile(files[0]!), false);
}

/** Opens the browser's file chooser for one or (`multiple`) several files. */
export function chooseFiles(host: HTMLElement, accept: string, label: string, onFiles: (files: File[]) => void, multiple = true): void {
  const input = el('input', { type: 'file', accept, hidden: true, 'aria-label': label, multiple });
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    input.remove();
    if (files.length > 0) onFiles(files);
  });
  input.addEventListener('cancel', () => input.remove());
  host.appendChild(input);
  input.click();
}

/** Replaces all children of `parent`. */
export function replaceChildren(parent: Element, ...children: Child[]): void {
  parent.textContent = '';
  append(parent, children);
}

/** True when keyboard input is going to a text field (shortcuts must not fire). */
export function isTextInput(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  if (target instanceof HTMLInputElement) {
    return !['button', 'checkbox', 'radio', 'range', 'file'].includes(target.type);
  }
  return false;
}

/** Formats a number for display in a numeric field: up to 6 significant digits, no -0. */
export function formatNumber(value: number, digits = 6): string {
  if (!Number.isFinite(value)) return String(value);
  if (Object.is(value, -0) || Math.abs(value) < 1e-300) return '0';
  const abs = Math.abs(value);
  if (abs >= 1e6 || abs < 1e-4) return value.toExponential(digits - 1).replace(/\.?0+e/, 'e');
  return String(Number(value.toPrecision(digits)));
}

/** Seconds as "1.25 s". */
export function formatSeconds(t: number): string {
  return `${t.toFixed(2)} s`;
}
