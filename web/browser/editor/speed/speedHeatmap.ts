/**
 * "Speed heatmap" (a view preference, off by default): the eye path coloured by
 * perceived speed (web/headless/analysis speedColors: viridis on log speed, dark violet =
 * slow, yellow = fast) instead of plain blue, with a colour-scale legend in the
 * viewport's lower-left corner. Colours follow a drag live (they are set in the
 * same task as the new samples, so no frame shows stale colours).
 */
import { speedColors, speedRange, viridis, type SpeedRange } from '../../../headless/analysis/heatmap';
import { formatTick } from '../../../headless/analysis/plotScales';
import type { Editor } from '../editor';
import type { Viewport } from '../viewport/viewport';
import { el } from '../../ui/dom';
import type { SpeedAnalysis } from './speedAnalysis';

/** Colour stops of the legend's gradient. */
const LEGEND_STOPS = 9;

export interface SpeedHeatmap {
  /** The range the current colours span, metric units per second; undefined when off or without a path. */
  range(): SpeedRange | undefined;
}

export function installSpeedHeatmap(editor: Editor, viewport: Viewport, analysis: SpeedAnalysis): SpeedHeatmap {
  const gradient = Array.from({ length: LEGEND_STOPS }, (_, i) => {
    const [r, g, b] = viridis(i / (LEGEND_STOPS - 1)).map((c) => Math.round(c * 255));
    return `rgb(${r} ${g} ${b}) ${((i / (LEGEND_STOPS - 1)) * 100).toFixed(1)}%`;
  }).join(', ');
  const low = el('span', { className: 'speed-legend-value' });
  const high = el('span', { className: 'speed-legend-value' });
  const legend = el(
    'div',
    { className: 'speed-legend', role: 'img', 'data-testid': 'speed-heatmap-legend', hidden: true },
    el('span', { className: 'speed-legend-title', text: 'Perceived speed' }),
    el('span', { className: 'speed-legend-bar', style: `background: linear-gradient(90deg, ${gradient})` }),
    el('span', { className: 'speed-legend-scale' }, low, el('span', { className: 'speed-legend-unit', text: 'metric units / s (log)' }), high),
  );
  viewport.element.appendChild(legend);

  let range: SpeedRange | undefined;
  let applied: Float64Array | null = null;
  const apply = () => {
    const on = editor.prefs.speedHeatmap;
    const curve = on ? analysis.currentCurve() : null;
    range = curve ? speedRange(curve.speeds) : undefined;
    viewport.paths.setEyeColors(curve && range ? speedColors(curve.speeds, { range }) : null);
    applied = on ? editor.samples : null;
    viewport.requestRender();
  };
  editor.onSampled(() => {
    if (editor.prefs.speedHeatmap) apply();
  });
  editor.onRefresh(() => {
    const on = editor.prefs.speedHeatmap;
    if ((on && applied !== editor.samples) || (!on && viewport.paths.eyeColored)) apply();
    legend.hidden = !on || range === undefined;
    if (range) {
      low.textContent = formatTick(range.min);
      high.textContent = formatTick(range.max);
      legend.setAttribute('aria-label', `Speed heatmap scale: ${formatTick(range.min)} (violet, slow) to ${formatTick(range.max)} (yellow, fast) metric units per second`);
    }
  });
  return { range: () => range };
}
