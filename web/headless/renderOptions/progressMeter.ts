/** Frames done, the recent frame rate and the time left of a render, for its progress bar. */

export interface RenderProgress {
  done: number;
  total: number;
  /** Frames per second over the last few frames; 0 before the first. */
  fps: number;
  /** Seconds left at that rate; null until it is known. */
  secondsLeft: number | null;
}

/** Frames the rate is averaged over (recent enough to follow a slow part of the path). */
const RATE_WINDOW = 15;

export class ProgressMeter {
  private readonly stamps: number[];

  /** `now` in milliseconds (performance.now()). */
  constructor(
    readonly total: number,
    now: number,
  ) {
    this.stamps = [now];
  }

  private done = 0;

  /** One more frame finished at `now` (ms). */
  tick(now: number): RenderProgress {
    this.done++;
    this.stamps.push(now);
    if (this.stamps.length > RATE_WINDOW + 1) this.stamps.shift();
    return this.progress();
  }

  progress(): RenderProgress {
    const first = this.stamps[0]!;
    const last = this.stamps[this.stamps.length - 1]!;
    const frames = this.stamps.length - 1;
    const fps = frames > 0 && last > first ? (1000 * frames) / (last - first) : 0;
    const secondsLeft = fps > 0 ? (this.total - this.done) / fps : null;
    return { done: this.done, total: this.total, fps, secondsLeft };
  }
}

/** "37 / 101 frames · 12.3 fps · 6 s left" */
export function describeProgress({ done, total, fps, secondsLeft }: RenderProgress): string {
  const parts = [`${done} / ${total} frames`];
  if (fps > 0) parts.push(`${fps >= 10 ? fps.toFixed(0) : fps.toFixed(1)} fps`);
  if (secondsLeft !== null) parts.push(`${formatDuration(secondsLeft)} left`);
  return parts.join(' · ');
}

/** "45 s", "3 min 05 s", "1 h 02 min" */
export function formatDuration(seconds: number): string {
  const s = Math.max(0, Math.round(seconds));
  if (s < 60) return `${s} s`;
  if (s < 3600) return `${Math.floor(s / 60)} min ${String(s % 60).padStart(2, '0')} s`;
  return `${Math.floor(s / 3600)} h ${String(Math.floor((s % 3600) / 60)).padStart(2, '0')} min`;
}
