/**
 * How each interpolation method is drawn when methods are compared: one hue per
 * method, the same in the viewport's ghost paths, the speed plot and the summary
 * legend. The document's current method is always drawn as the main path, in
 * the eye path's blue; the others are ghosts in their own hue.
 */
import type { Method } from '../../../headless/model/document';

export const METHOD_LABELS: Readonly<Record<Method, string>> = {
  optflowcam: 'OptFlowCam',
  linear: 'Linear eye & POI',
  transformation: 'Transformation',
  'euclidean-catmull-rom': 'Euclidean Catmull-Rom',
};

/** The current path's colour in the plot and legend (the eye path's blue, a little lighter for text on dark). */
export const CURRENT_PATH_CSS = '#4a8dff';

/**
 * Ghost hues (sRGB hex), chosen apart from the editor's other overlay colours: eye
 * blue, POI red, gap yellow, collision magenta, playhead green and the viridis heatmap.
 */
export const GHOST_COLORS: Readonly<Record<Method, number>> = {
  optflowcam: 0xf2f2f2,
  linear: 0xff9f0a,
  transformation: 0x64d2ff,
  'euclidean-catmull-rom': 0xbf5af2,
};

/** Canvas line dash per ghost method in the plot (CSS px); the current path is solid. */
export const GHOST_DASHES: Readonly<Record<Method, number[]>> = {
  optflowcam: [6, 3],
  linear: [6, 3],
  transformation: [2, 3],
  'euclidean-catmull-rom': [8, 3, 2, 3],
};

export function cssHex(color: number): string {
  return `#${color.toString(16).padStart(6, '0')}`;
}

/** The CSS colour of `method` when `current` is the document's method. */
export function methodCss(method: Method, current: Method): string {
  return method === current ? CURRENT_PATH_CSS : cssHex(GHOST_COLORS[method]);
}
