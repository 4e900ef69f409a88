/**
 * A self-contained canvas plot of image-flow speed against time (the paper's
 * Fig. 10b), for under the timeline. Several series (one per method), keyframe
 * markers, a playhead, hover readout, log or linear y, legend, and the speed
 * limit (a dashed line, shaded where it binds); dark theme.
 *
 * Usage: `const plot = new SpeedPlot(container)`, then `setSeries`, `setKeyTimes`,
 * `setRange` when the path changes and `setPlayhead` every frame. It redraws at
 * most once per animation frame and follows its container's size. The root
 * element has role="img", aria-label "Image-flow speed plot" and
 * data-testid="speed-plot"; the hover readout is mirrored to an aria-live region.
 */
import { formatTick, linearScale, timeTickCount, logScale, nearestIndex, positiveExtent, shouldUseLogY, type Scale } from '../../../headless/analysis/plotScales';

export interface SpeedSeries {
  method: string;
  label: string;
  /** CSS colour. */
  color: string;
  /** Canvas line dash in CSS pixels, e.g. [6, 3]. */
  dash?: number[];
  /** Seconds, increasing. */
  times: Float64Array;
  /** Metric units per second, one per time. */
  speeds: Float64Array;
}

export type YScaleMode = 'auto' | 'log' | 'linear';

/** The speed limit to show: a dashed line at `maxSpeed`, shaded bands where it binds (playback seconds). */
export interface PlotLimit {
  maxSpeed: number;
  bound: readonly (readonly [number, number])[];
}

const THEME = Object.freeze({
  background: '#1b1d21',
  grid: '#2a2d33',
  axis: '#454a53',
  text: '#d7dae0',
  dim: '#9198a3',
  key: '#6b717b',
  playhead: '#ffd60a',
  limit: '#ff8a5c',
  limitBand: 'rgba(255, 138, 92, 0.16)',
  font: '11px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif',
});
/** Plot margins, CSS pixels (exported so a host can line the time axis up with a timeline). */
export const PLOT_MARGIN = Object.freeze({ left: 52, right: 10, top: 22, bottom: 20 });
const MARGIN = PLOT_MARGIN;
/** Below this positive value a log axis would not show a speed of 0: zeros are drawn at the bottom edge. */
const LOG_FLOOR_FRACTION = 0.5;

export class SpeedPlot {
  /** The root element (append it where you like; the constructor appends it to `container`). */
  readonly element: HTMLDivElement;
  private readonly canvas: HTMLCanvasElement;
  private readonly live: HTMLDivElement;
  private readonly resizeObserver: ResizeObserver;
  private series: SpeedSeries[] = [];
  private keyTimes: number[] = [];
  private playhead: number | undefined;
  private range: [number, number] | undefined;
  private limit: PlotLimit | null = null;
  private yMode: YScaleMode = 'auto';
  private hoverX: number | undefined;
  private frame = 0;
  private size = { width: 0, height: 0 };

  constructor(container: HTMLElement) {
    const doc = container.ownerDocument;
    this.element = doc.createElement('div');
    this.element.setAttribute('role', 'img');
    this.element.setAttribute('aria-label', 'Image-flow speed plot');
    this.element.dataset.testid = 'speed-plot';
    this.element.style.cssText = 'position:relative;width:100%;height:100%;min-height:80px;overflow:hidden;';
    this.canvas = doc.createElement('canvas');
    this.canvas.style.cssText = 'position:absolute;inset:0;width:100%;height:100%;display:block;';
    this.live = doc.createElement('div');
    this.live.setAttribute('aria-live', 'polite');
    this.live.dataset.testid = 'speed-plot-readout';
    // Visually hidden, still read by screen readers.
    this.live.style.cssText = 'position:absolute;width:1px;height:1px;overflow:hidden;clip:rect(0 0 0 0);white-space:nowrap;';
    this.element.append(this.canvas, this.live);
    container.append(this.element);
    this.canvas.addEventListener('pointermove', (e) => this.hover(e.offsetX));
    this.canvas.addEventListener('pointerleave', () => this.hover(undefined));
    this.resizeObserver = new ResizeObserver(() => this.requestDraw());
    this.resizeObserver.observe(this.element);
    this.requestDraw();
  }

  /** The curves to draw (replaces the previous ones). */
  setSeries(series: readonly SpeedSeries[]): void {
    this.series = [...series];
    this.requestDraw();
  }

  /** Keyframe markers, seconds. */
  setKeyTimes(times: readonly number[]): void {
    this.keyTimes = [...times];
    this.requestDraw();
  }

  /** The playhead, seconds (undefined hides it). */
  setPlayhead(t: number | undefined): void {
    if (t === this.playhead) return;
    this.playhead = t;
    this.requestDraw();
  }

  /** The visible time range, seconds; by default the series' extent. */
  setRange(t0: number, t1: number): void {
    this.range = t1 > t0 ? [t0, t1] : undefined;
    this.requestDraw();
  }

  /** The speed limit (null: none). */
  setLimit(limit: PlotLimit | null): void {
    this.limit = limit;
    this.requestDraw();
  }

  /** 'auto' (default): log when the positive speeds span more than a factor 100. */
  setYScale(mode: YScaleMode): void {
    this.yMode = mode;
    this.requestDraw();
  }

  /** The y scale the current series and mode give: 'log' or 'linear'. */
  get yScale(): 'log' | 'linear' {
    return this.useLog() ? 'log' : 'linear';
  }

  /** Stops observing the container and removes the element. */
  dispose(): void {
    this.resizeObserver.disconnect();
    if (this.frame) cancelAnimationFrame(this.frame);
    this.element.remove();
  }

  private hover(x: number | undefined): void {
    this.hoverX = x;
    this.live.textContent = x === undefined ? '' : this.readout(x);
    this.requestDraw();
  }

  private requestDraw(): void {
    if (this.frame) return;
    this.frame = requestAnimationFrame(() => {
      this.frame = 0;
      this.draw();
    });
  }

  private useLog(): boolean {
    return this.yMode === 'log' || (this.yMode === 'auto' && shouldUseLogY(this.series.map((s) => s.speeds)));
  }

  private timeRange(): [number, number] {
    if (this.range) return this.range;
    let lo = Infinity;
    let hi = -Infinity;
    for (const s of this.series) {
      if (s.times.length === 0) continue;
      lo = Math.min(lo, s.times[0]!);
      hi = Math.max(hi, s.times[s.times.length - 1]!);
    }
    return hi > lo ? [lo, hi] : [0, 1];
  }

  private scales(): { x: Scale; y: Scale } {
    const { width, height } = this.size;
    const [t0, t1] = this.timeRange();
    const x = linearScale(t0, t1, MARGIN.left, width - MARGIN.right);
    const extent = positiveExtent(this.series.map((s) => s.speeds));
    // The limit line stays in view.
    const min = extent.min;
    const max = this.limit ? Math.max(extent.max, this.limit.maxSpeed) : extent.max;
    const bottom = height - MARGIN.bottom;
    if (max === 0) return { x, y: linearScale(0, 1, bottom, MARGIN.top) };
    const y = this.useLog() ? logScale(min * LOG_FLOOR_FRACTION, max * 1.25, bottom, MARGIN.top) : linearScale(0, max * 1.1, bottom, MARGIN.top);
    return { x, y };
  }

  private readout(px: number): string {
    if (this.series.length === 0 || this.size.width === 0) return '';
    const { x } = this.scales();
    const t = x.fromPixel(px);
    const parts = this.series.map((s) => {
      const i = nearestIndex(s.times, t);
      return i < 0 ? `${s.label}: no data` : `${s.label} ${formatTick(s.speeds[i]!)}`;
    });
    return `t = ${t.toFixed(2)} s · ${parts.join(' · ')} (metric units / s)`;
  }

  private draw(): void {
    const width = this.element.clientWidth;
    const height = this.element.clientHeight;
    const dpr = globalThis.devicePixelRatio || 1;
    this.size = { width, height };
    const pw = Math.max(1, Math.round(width * dpr));
    const ph = Math.max(1, Math.round(height * dpr));
    if (this.canvas.width !== pw) this.canvas.width = pw;
    if (this.canvas.height !== ph) this.canvas.height = ph;
    const ctx = this.canvas.getContext('2d');
    if (!ctx || width === 0 || height === 0) return;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = THEME.background;
    ctx.fillRect(0, 0, width, height);
    ctx.font = THEME.font;
    const { x, y } = this.scales();
    this.drawGrid(ctx, x, y);
    this.drawLimit(ctx, x, y);
    this.drawKeys(ctx, x);
    for (const s of this.series) this.drawSeries(ctx, s, x, y);
    this.drawPlayhead(ctx, x);
    this.drawLegend(ctx);
    this.drawHover(ctx, x, y);
  }

  private drawGrid(ctx: CanvasRenderingContext2D, x: Scale, y: Scale): void {
    const { width, height } = this.size;
    const bottom = height - MARGIN.bottom;
    ctx.lineWidth = 1;
    ctx.textBaseline = 'middle';
    ctx.textAlign = 'right';
    for (const v of y.ticks(Math.max(2, Math.floor((bottom - MARGIN.top) / 28)))) {
      const py = crisp(y.toPixel(v));
      line(ctx, MARGIN.left, py, width - MARGIN.right, py, THEME.grid);
      ctx.fillStyle = THEME.dim;
      ctx.fillText(formatTick(v), MARGIN.left - 6, py);
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    const timeTicks = x.ticks(timeTickCount(width - MARGIN.left - MARGIN.right));
    // What the axis shows, readable without pixels (the timeline ruler shows the same steps).
    this.element.dataset.timeTicks = timeTicks.join(' ');
    for (const t of timeTicks) {
      const px = crisp(x.toPixel(t));
      line(ctx, px, MARGIN.top, px, bottom, THEME.grid);
      ctx.fillStyle = THEME.dim;
      ctx.fillText(`${formatTick(t)} s`, px, bottom + 4);
    }
    line(ctx, MARGIN.left, crisp(bottom), width - MARGIN.right, crisp(bottom), THEME.axis);
  }

  private drawLimit(ctx: CanvasRenderingContext2D, x: Scale, y: Scale): void {
    const limit = this.limit;
    if (!limit) return;
    const bottom = this.size.height - MARGIN.bottom;
    const right = this.size.width - MARGIN.right;
    ctx.fillStyle = THEME.limitBand;
    for (const [a, b] of limit.bound) {
      const x0 = Math.max(MARGIN.left, x.toPixel(a));
      const x1 = Math.min(right, x.toPixel(b));
      if (x1 > x0) ctx.fillRect(x0, MARGIN.top, Math.max(1, x1 - x0), bottom - MARGIN.top);
    }
    const py = crisp(y.toPixel(limit.maxSpeed));
    ctx.setLineDash([5, 4]);
    line(ctx, MARGIN.left, py, right, py, THEME.limit);
    ctx.setLineDash([]);
    ctx.fillStyle = THEME.limit;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'bottom';
    ctx.fillText(`limit ${formatTick(limit.maxSpeed)}`, MARGIN.left + 4, py - 2);
  }

  private drawKeys(ctx: CanvasRenderingContext2D, x: Scale): void {
    const bottom = this.size.height - MARGIN.bottom;
    ctx.setLineDash([2, 3]);
    for (const t of this.keyTimes) {
      const px = crisp(x.toPixel(t));
      if (px < MARGIN.left - 1 || px > this.size.width - MARGIN.right + 1) continue;
      line(ctx, px, MARGIN.top, px, bottom, THEME.key);
    }
    ctx.setLineDash([]);
  }

  private drawSeries(ctx: CanvasRenderingContext2D, s: SpeedSeries, x: Scale, y: Scale): void {
    const bottom = this.size.height - MARGIN.bottom;
    ctx.save();
    ctx.beginPath();
    ctx.rect(MARGIN.left, MARGIN.top, this.size.width - MARGIN.left - MARGIN.right, bottom - MARGIN.top);
    ctx.clip();
    ctx.strokeStyle = s.color;
    ctx.lineWidth = 1.5;
    ctx.lineJoin = 'round';
    ctx.setLineDash(s.dash ?? []);
    ctx.beginPath();
    for (let i = 0; i < s.times.length; i++) {
      const v = s.speeds[i]!;
      const py = y.kind === 'log' && !(v > 0) ? bottom : y.toPixel(v);
      const px = x.toPixel(s.times[i]!);
      if (i === 0) ctx.moveTo(px, py);
      else ctx.lineTo(px, py);
    }
    ctx.stroke();
    ctx.restore();
  }

  private drawPlayhead(ctx: CanvasRenderingContext2D, x: Scale): void {
    if (this.playhead === undefined) return;
    const px = crisp(x.toPixel(this.playhead));
    ctx.lineWidth = 1;
    line(ctx, px, MARGIN.top - 4, px, this.size.height - MARGIN.bottom, THEME.playhead);
  }

  private drawLegend(ctx: CanvasRenderingContext2D): void {
    let px = MARGIN.left;
    const py = 11;
    ctx.textAlign = 'left';
    ctx.textBaseline = 'middle';
    for (const s of this.series) {
      ctx.strokeStyle = s.color;
      ctx.lineWidth = 2;
      ctx.setLineDash(s.dash ?? []);
      ctx.beginPath();
      ctx.moveTo(px, py);
      ctx.lineTo(px + 18, py);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = THEME.text;
      ctx.fillText(s.label, px + 22, py);
      px += 22 + ctx.measureText(s.label).width + 14;
    }
    ctx.textAlign = 'right';
    ctx.fillStyle = THEME.dim;
    ctx.fillText(this.useLog() ? 'speed (log)' : 'speed', this.size.width - MARGIN.right, py);
  }

  private drawHover(ctx: CanvasRenderingContext2D, x: Scale, y: Scale): void {
    if (this.hoverX === undefined || this.series.length === 0) return;
    const t = x.fromPixel(this.hoverX);
    const px = crisp(x.toPixel(t));
    line(ctx, px, MARGIN.top, px, this.size.height - MARGIN.bottom, THEME.dim);
    const lines = [`t = ${t.toFixed(2)} s`];
    const colors: string[] = [THEME.text];
    for (const s of this.series) {
      const i = nearestIndex(s.times, t);
      if (i < 0) continue;
      const v = s.speeds[i]!;
      const py = y.kind === 'log' && !(v > 0) ? this.size.height - MARGIN.bottom : y.toPixel(v);
      ctx.fillStyle = s.color;
      ctx.beginPath();
      ctx.arc(x.toPixel(s.times[i]!), py, 3, 0, 2 * Math.PI);
      ctx.fill();
      lines.push(`${s.label}: ${formatTick(v)}`);
      colors.push(s.color);
    }
    const boxWidth = Math.max(...lines.map((l) => ctx.measureText(l).width)) + 12;
    const left = px + boxWidth + 8 > this.size.width ? px - boxWidth - 8 : px + 8;
    ctx.fillStyle = 'rgba(35, 38, 43, 0.92)';
    ctx.fillRect(left, MARGIN.top + 2, boxWidth, lines.length * 14 + 6);
    ctx.textAlign = 'left';
    ctx.textBaseline = 'top';
    lines.forEach((l, i) => {
      ctx.fillStyle = colors[i] ?? THEME.text;
      ctx.fillText(l, left + 6, MARGIN.top + 5 + i * 14);
    });
  }
}

/** Half-pixel offset so 1-px lines land on device pixels. */
function crisp(v: number): number {
  return Math.round(v) + 0.5;
}

function line(ctx: CanvasRenderingContext2D, x0: number, y0: number, x1: number, y1: number, color: string): void {
  ctx.strokeStyle = color;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1, y1);
  ctx.stroke();
}
