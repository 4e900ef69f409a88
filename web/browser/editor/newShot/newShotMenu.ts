/**
 * The toolbar's "New shot…" menu: Orbit, Spiral (dialogs), Fly to, Tour (picking in
 * the viewport). A menu button (aria-haspopup, aria-expanded) with role=menu items;
 * Escape or a click elsewhere closes it, arrow keys move between items.
 */
import { el } from '../../ui/dom';
import type { Editor } from '../editor';
import type { Viewport } from '../viewport/viewport';
import { FlyToPanel } from './flyToPanel';
import { openOrbitDialog, type OrbitDraft, type OrbitKind } from './orbitDialog';
import type { Vec3 } from '../../../headless/model/document';

export function createNewShotMenu(editor: Editor, viewport: Viewport, host: HTMLElement, center: HTMLElement): HTMLElement {
  const panel = new FlyToPanel(editor, viewport);
  center.appendChild(panel.element);
  const button = el('button', { type: 'button', className: 'btn btn-text', id: 'new-shot-button', 'aria-haspopup': 'menu', 'aria-expanded': 'false', 'aria-controls': 'new-shot-menu', text: 'New shot…', title: 'Make an orbit, a spiral, a fly-to or a tour as ordinary keyframes' });
  const item = (text: string, run: () => void) => {
    const node = el('button', { type: 'button', role: 'menuitem', className: 'menu-item', text, tabindex: '-1' });
    node.addEventListener('click', () => {
      close();
      run();
    });
    return node;
  };
  const needsCore = (run: () => void) => () => (editor.core ? run() : editor.setStatus('The interpolation core is not loaded; shots cannot be made.', 'error'));
  const orbit = (kind: OrbitKind, center?: Vec3, draft?: OrbitDraft): void =>
    openOrbitDialog(host, editor, kind, viewport.captureView(), {
      ...(center ? { center } : {}),
      ...(draft ? { draft } : {}),
      pickCentre: (kept) => panel.pickPoint(kind === 'orbit' ? 'Orbit' : 'Spiral', (point) => orbit(kind, point, kept)),
    });
  const items = [
    item('Orbit', needsCore(() => orbit('orbit'))),
    item('Spiral', needsCore(() => orbit('spiral'))),
    item('Fly to', () => panel.start('fly-to')),
    item('Tour', () => panel.start('tour')),
  ];
  const menu = el('div', { className: 'menu', id: 'new-shot-menu', role: 'menu', 'aria-label': 'New shot', hidden: true }, ...items);
  const wrap = el('div', { className: 'menu-wrap' }, button, menu);
  const onOutside = (event: PointerEvent) => {
    if (!wrap.contains(event.target as Node)) close();
  };
  function open(): void {
    menu.hidden = false;
    button.setAttribute('aria-expanded', 'true');
    items[0]!.focus();
    document.addEventListener('pointerdown', onOutside, true);
  }
  function close(): void {
    if (menu.hidden) return;
    menu.hidden = true;
    button.setAttribute('aria-expanded', 'false');
    document.removeEventListener('pointerdown', onOutside, true);
  }
  button.addEventListener('click', () => (menu.hidden ? open() : close()));
  menu.addEventListener('keydown', (event) => {
    const i = items.indexOf(document.activeElement as HTMLButtonElement);
    if (event.key === 'Escape') {
      event.preventDefault();
      event.stopPropagation();
      close();
      button.focus();
    } else if (event.key === 'ArrowDown' || event.key === 'ArrowUp') {
      event.preventDefault();
      items[(i + (event.key === 'ArrowDown' ? 1 : items.length - 1)) % items.length]!.focus();
    }
  });
  return wrap;
}
