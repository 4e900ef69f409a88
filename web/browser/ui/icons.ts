/**
 * Inline SVG icons (24×24 viewBox, stroked with currentColor) for toolbar and
 * panel buttons. Every icon button also carries a title and an aria-label.
 */

const PATHS = {
  add: 'M12 5v14M5 12h14',
  trash: 'M4 7h16M10 11v6M14 11v6M6 7l1 12h10l1-12M9 7V4h6v3',
  duplicate: 'M8 8h11v11H8zM5 16V5h11',
  undo: 'M9 14L4 9l5-5M4 9h10a6 6 0 0 1 0 12h-3',
  redo: 'M15 14l5-5-5-5M20 9H10a6 6 0 0 0 0 12h3',
  play: 'M7 4l13 8-13 8z',
  pause: 'M7 4h3v16H7zM14 4h3v16h-3z',
  toStart: 'M19 5l-8 7 8 7zM11 5l-8 7 8 7z',
  toEnd: 'M5 5l8 7-8 7zM13 5l8 7-8 7z',
  stepBack: 'M18 6l-8 6 8 6zM7 6v12',
  stepForward: 'M6 6l8 6-8 6zM17 6v12',
  prevKey: 'M15 6l-6 6 6 6',
  nextKey: 'M9 6l6 6-6 6',
  loop: 'M17 2l3 3-3 3M4 11V9a4 4 0 0 1 4-4h12M7 22l-3-3 3-3M20 13v2a4 4 0 0 1-4 4H4',
  camera: 'M3 7h12v10H3zM15 10l6-3v10l-6-3',
  goTo: 'M2 12s4-7 10-7 10 7 10 7-4 7-10 7S2 12 2 12zM12 9a3 3 0 1 0 0 6 3 3 0 0 0 0-6z',
  setView: 'M4 4h5M4 4v5M20 4h-5M20 4v5M4 20h5M4 20v-5M20 20h-5M20 20v-5M9 12h6M12 9v6',
  target: 'M12 2v4M12 18v4M2 12h4M18 12h4M12 7a5 5 0 1 0 0 10 5 5 0 0 0 0-10z',
  open: 'M3 7V5h7l2 2h9v12H3zM3 10h18',
  addToScene: 'M3 7V5h7l2 2h9v12H3zM12 11v6M9 14h6',
  frame: 'M4 9V4h5M15 4h5v5M20 15v5h-5M9 20H4v-5',
  framePath: 'M4 9V4h5M15 4h5v5M20 15v5h-5M9 20H4v-5M7 16c3-1 2-7 5-8s3 4 5 3',
  help: 'M9 9a3 3 0 1 1 4 2.8c-.7.3-1 .8-1 1.6V14M12 17.5v.5',
  fix: 'M14.7 6.3a4 4 0 0 0-5.4 5.4L3 18l3 3 6.3-6.3a4 4 0 0 0 5.4-5.4l-2.4 2.4-2.6-.4-.4-2.6z',
  close: 'M6 6l12 12M18 6L6 18',
  download: 'M12 4v11M7 10l5 5 5-5M5 20h14',
  upload: 'M12 16V5M7 10l5-5 5 5M5 20h14',
  render: 'M3 6h18v12H3zM3 10h18M7 6l2 4M12 6l2 4M17 6l2 4',
  publish: 'M7 18a5 5 0 0 1-.5-10A6 6 0 0 1 18 9a4.5 4.5 0 0 1-1 9M12 20v-8M9 15l3-3 3 3',
  importPath: 'M4 19c3-1 4-6 8-7s5-5 8-8M16 4h4v4M4 15v4h4',
  player: 'M4 5h16v14H4zM10 9v6l5-3z',
  link: 'M10 14a4 4 0 0 0 5.7 0l3-3a4 4 0 0 0-5.7-5.7l-1 1M14 10a4 4 0 0 0-5.7 0l-3 3a4 4 0 0 0 5.7 5.7l1-1',
} as const;

export type IconName = keyof typeof PATHS;

/**
 * An inline SVG icon element, hidden from assistive technology (the button is
 * named instead). `variant: 'fill'` fills the shape instead of stroking it.
 */
export function icon(name: IconName, variant: 'stroke' | 'fill' = 'stroke'): SVGSVGElement {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('viewBox', '0 0 24 24');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('class', variant === 'fill' ? 'icon icon-fill' : 'icon');
  const path = document.createElementNS(ns, 'path');
  path.setAttribute('d', PATHS[name]);
  svg.appendChild(path);
  return svg;
}
