/**
 * The speed panel under the timeline: the image-flow speed plot (web/headless/analysis
 * SpeedPlot) of the current path against playback time — keyframe markers where
 * the keys land, the playhead, hover readout — and next to it the view toggles
 * ("Compare", "Speed heatmap") and one summary line per path (metric length,
 * max/min speed ratio). With Compare on, all four methods' curves and summaries.
 *
 * The plot's time axis is lined up with the timeline track above it (same range,
 * same pixels), so a time on the ruler, the playhead and the plot coincide.
 */
import type { Method } from '../../../headless/model/document';
import { formatSummary, type SpeedSummary } from '../../../headless/analysis/compare';
import { PLOT_MARGIN, SpeedPlot, type SpeedSeries } from './speedPlot';
import type { Action, ActionId } from '../actions';
import type { Editor } from '../editor';
import { el, replaceChildren } from '../../ui/dom';
import { actionButton } from '../panels/actionButton';
import { visibleRange } from '../panels/timeline';
import { GHOST_DASHES, METHOD_LABELS, methodCss } from './methodStyles';
import { formatTick } from '../../../headless/analysis/plotScales';
import type { SpeedAnalysis } from './speedAnalysis';

/** Short method names for the plot legend and the summary rows (full names in tooltips). */
const SHORT_LABELS: Readonly<Record<Method, string>> = {
  optflowcam: 'OptFlowCam',
  linear: 'Linear',
  transformation: 'Transformation',
  'euclidean-catmull-rom': 'Catmull-Rom',
};

const TOGGLES: ActionId[] = ['compare', 'speed-heatmap'];

/** What the plot was last given (for the test API). */
export interface PlotState {
  seriesCount: number;
  /** Methods of the series, in drawing order (the current method last). */
  methods: Method[];
  /** Playhead time handed to the plot, playback seconds; null when hidden. */
  playhead: number | null;
  /** Keyframe markers, playback seconds. */
  keyTimes: number[];
  /** Visible time range, seconds. */
  range: [number, number];
  /** The speed limit drawn (null: none): its value, where it binds, and the seconds it adds. */
  limit: { maxSpeed: number; bound: [number, number][]; extension: number } | null;
}

export interface SummaryRow {
  method: Method;
  current: boolean;
  summary: SpeedSummary;
}

export interface AnalysisPanel {
  element: HTMLElement;
  plotState(): PlotState;
  /** The summary rows shown: the current path, or every method while Compare is on. */
  summaries(): SummaryRow[];
}

export function createAnalysisPanel(editor: Editor, analysis: SpeedAnalysis, actions: readonly Action[], track: HTMLElement): AnalysisPanel {
  const byId = (id: ActionId) => actions.find((a) => a.id === id)!;
  // Focusable: on a short screen the list scrolls, and a keyboard user must be able to scroll it.
  const summaryList = el('ul', { className: 'speed-summary', 'aria-label': 'Speed summary', tabindex: 0 });
  const limitNote = el('p', { className: 'speed-limit-note', 'data-testid': 'speed-limit-note', hidden: true });
  const side = el(
    'div',
    { className: 'analysis-side' },
    el('div', { className: 'analysis-toggles' }, ...TOGGLES.map((id) => actionButton(byId(id), { text: true, className: 'btn-small' }))),
    summaryList,
    limitNote,
  );
  const plotHost = el('div', { className: 'analysis-plot' });
  const empty = el('p', { className: 'analysis-empty', hidden: true });
  plotHost.appendChild(empty);
  const root = el('section', { className: 'analysis-panel', 'aria-label': 'Speed analysis' }, side, plotHost);
  const plot = new SpeedPlot(plotHost);
  plot.element.title = 'Perceived (image-flow) speed against playback time; hover for values';

  let state: PlotState = { seriesCount: 0, methods: [], playhead: null, keyTimes: [], range: [0, 10], limit: null };
  let rows: SummaryRow[] = [];

  /** Lines the plot's axis area up with the timeline track (both ends). */
  const align = () => {
    const panel = root.getBoundingClientRect();
    const trackRect = track.getBoundingClientRect();
    if (panel.width === 0 || trackRect.width === 0) return;
    root.style.setProperty('--plot-left', `${Math.max(0, trackRect.left - PLOT_MARGIN.left - panel.left)}px`);
    root.style.setProperty('--plot-right', `${Math.max(0, panel.right - trackRect.right - PLOT_MARGIN.right)}px`);
  };
  new ResizeObserver(align).observe(track);

  let seriesKey: unknown[] = [];
  editor.onRefresh(() => {
    align();
    const current = analysis.currentCurve();
    const method = editor.doc.settings.method;
    const keys = editor.doc.keyframes;
    const [t0, t1] = editor.playbackRange;
    const range = visibleRange(t0, t1, keys.length);
    const keyTimes = keys.map((k) => editor.playbackTimeOfKey(k.id) ?? k.time);
    const limit = current ? editor.warp?.limit ?? null : null;
    const key = [current, analysis.version, method, range[0], range[1], keyTimes.join(), limit];
    if (key.some((v, i) => v !== seriesKey[i])) {
      seriesKey = key;
      const series: SpeedSeries[] = [];
      const ghosts = analysis.curves.filter((c) => c.method !== method);
      for (const c of ghosts) {
        series.push({ method: c.method, label: SHORT_LABELS[c.method], color: methodCss(c.method, method), dash: GHOST_DASHES[c.method], times: c.times, speeds: c.speeds });
      }
      if (current) series.push({ method, label: SHORT_LABELS[method], color: methodCss(method, method), times: current.times, speeds: current.speeds });
      plot.setSeries(series);
      plot.setRange(range[0], range[1]);
      plot.setKeyTimes(keyTimes);
      plot.setLimit(limit);
      limitNote.hidden = !limit;
      limitNote.textContent = limit ? describeLimit(limit.maxSpeed, limit.bound, limit.extension) : '';
      rows = current ? [{ method, current: true, summary: current.summary }] : [];
      if (current) for (const c of analysis.curves) if (c.method !== method) rows.push({ method: c.method, current: false, summary: c.summary });
      rows.sort((a, b) => methodOrder(a.method) - methodOrder(b.method));
      renderSummary(summaryList, rows, method, analysis.compareError);
      const limitState = limit ? { maxSpeed: limit.maxSpeed, bound: limit.bound.map(([a, b]) => [a, b] as [number, number]), extension: limit.extension } : null;
      state = { ...state, seriesCount: series.length, methods: series.map((s) => s.method as Method), keyTimes, range, limit: limitState };
      empty.hidden = current !== null;
      empty.textContent = editor.sampleError ? 'The path cannot be computed, so there is no speed to plot.' : 'Add two keyframes to see how fast the path looks.';
    }
    const playhead = current ? editor.state.playhead : null;
    plot.setPlayhead(playhead ?? undefined);
    state = { ...state, playhead };
  });
  return { element: root, plotState: () => ({ ...state, keyTimes: [...state.keyTimes] }), summaries: () => rows.map((r) => ({ ...r })) };
}

/** "Max perceived speed 0.5 /s: binds for 3.20 s (shaded); the shot is 1.40 s longer." */
function describeLimit(maxSpeed: number, bound: readonly (readonly [number, number])[], extension: number): string {
  if (bound.length === 0) return `Max perceived speed ${formatTick(maxSpeed)} /s: the path never reaches it.`;
  const binds = bound.reduce((sum, [a, b]) => sum + (b - a), 0);
  return `Max perceived speed ${formatTick(maxSpeed)} /s: binds for ${binds.toFixed(2)} s (shaded); the shot is ${extension.toFixed(2)} s longer.`;
}

const ORDER: Method[] = ['optflowcam', 'linear', 'transformation', 'euclidean-catmull-rom'];
function methodOrder(method: Method): number {
  return ORDER.indexOf(method);
}

/** Ratio cell: 3 significant digits, "∞" when the camera stops inside the range. */
function formatRatio(ratio: number): string {
  return Number.isFinite(ratio) ? formatTick(ratio) : '∞';
}

/**
 * One row per path: swatch, name, metric length, max/min speed ratio, under a column
 * header. Each row's accessible name is the whole line (formatSummary).
 */
function renderSummary(list: HTMLElement, rows: readonly SummaryRow[], current: Method, error: string | null): void {
  const header = el(
    'li',
    { className: 'speed-summary-row speed-summary-header', 'aria-hidden': 'true' },
    el('span'),
    el('span', { text: 'Path' }),
    el('span', { className: 'num-cell', text: 'Length', title: 'Metric path length ∫ v dt (metric units)' }),
    el('span', { className: 'num-cell', text: 'Max/min', title: 'Largest over smallest perceived speed (1 = perfectly even), ends trimmed by 1 %' }),
  );
  const items = rows.map((row) =>
    el(
      'li',
      {
        className: `speed-summary-row${row.current ? ' current' : ''}`,
        'data-method': row.method,
        'aria-label': `${METHOD_LABELS[row.method]}${row.current ? ' (current path)' : ''}: ${formatSummary(row.summary)}`,
        title: `${METHOD_LABELS[row.method]}${row.current ? ' — the current path (blue)' : ' — ghost path'}: ${formatSummary(row.summary)}`,
      },
      el('span', { className: 'speed-swatch', style: `background:${methodCss(row.method, current)}`, 'aria-hidden': 'true' }),
      el('span', { className: 'speed-summary-name', text: SHORT_LABELS[row.method] }),
      el('span', { className: 'num-cell', text: formatTick(row.summary.length) }),
      el('span', { className: 'num-cell', text: formatRatio(row.summary.ratio) }),
    ),
  );
  if (error) items.push(el('li', { className: 'speed-summary-error', text: `Compare failed: ${error}` }));
  replaceChildren(list, ...(rows.length > 0 ? [header] : []), ...items);
}
