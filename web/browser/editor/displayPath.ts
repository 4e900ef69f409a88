/**
 * The editor's path: one CorePath (a path held by the core) that mirrors the
 * document, the time warp, the display samples and the gaps — kept up to date
 * at the cost of what each change touches.
 *
 * - A change of one keyframe (a gizmo drag's moves, an inspector edit, undo of
 *   it) edits the CorePath in place (`replaceKey`; `insertKey`/`removeKey` for
 *   one added or deleted keyframe): the core sets up again only the four
 *   segments that use it and says which path times changed. When the warp stays
 *   the same, only the display samples at those times are sampled again and
 *   written into the same array (`changed` says which); gaps are searched again
 *   only in those segments.
 * - Anything else (another scene, settings, several keyframes, a new order)
 *   builds a new CorePath and frees the old one.
 *
 * Timing (web/headless/analysis/timing.ts): one TimeWarp per document change; a live
 * drag (history `update`) keeps a measured warp (constant speed, a speed limit)
 * while the keyframe times, holds and eases stay (the arc length is measured
 * again when the drag commits, on the same CorePath). Other warps depend on
 * the keyframe times, holds and eases only, so they are kept whenever those are.
 */
import type { CameraDocument, Keyframe } from '../../headless/model/document';
import type { HistoryReason } from '../../headless/model/history';
import type { Core, CorePath, Gap, PathChange } from '../../headless/core/index';
import { sampleTime, SAMPLE_STRIDE } from '../../headless/core/layout';
import { buildTimeWarp, evenTimes, samplePlayback, type TimeWarp } from '../../headless/analysis/timing';
import { pathEnd } from '../../headless/model/time';

/** Display samples `first..last` (inclusive) were rewritten in place; null: the array is new. */
export interface SamplesChange {
  first: number;
  last: number;
}

/** A time warp, the timing it was built for, and its display samples' path times. */
interface BuiltWarp {
  warp: TimeWarp;
  /**
   * What it was built for (timingSignature: the document's timing, which may differ from the
   * warp's own fallback, and each keyframe's time, hold and eases).
   */
  signature: readonly number[];
  count: number;
  /** Path time of each display sample (not kept for the identity, whose times are the core's uniform grid). */
  pathTimes: Float64Array | null;
}

export class DisplayPath {
  /** Display samples (SAMPLE_STRIDE each) at equal playback steps, time field = playback time; null without a path. */
  samples: Float64Array | null = null;
  /** What the last update changed in `samples` (null: everything, or a new array). */
  changed: SamplesChange | null = null;
  /** Increases whenever `samples` change, also in place. */
  version = 0;
  warp: TimeWarp | null = null;
  gaps: Gap[] = [];
  private path: CorePath | null = null;
  /** The document `path` mirrors. */
  private mirrored: CameraDocument | null = null;
  private built: BuiltWarp | null = null;
  /** The kept constant-speed warp was measured on an earlier path (a drag in progress). */
  private warpStale = false;

  constructor(private readonly core: Core) {}

  /** The CorePath of the current document (null without a path); valid until the next update. */
  get corePath(): CorePath | null {
    return this.path;
  }

  /**
   * Brings path, warp, samples and gaps to `doc` (`count` display samples).
   * Throws the core's CoreError (the path is then dropped).
   */
  update(doc: CameraDocument, reason: HistoryReason, count: number): void {
    this.version++;
    if (doc.keyframes.length < 2) return this.clear();
    try {
      const change = this.sync(doc);
      const previous = this.built;
      const warp = this.warpFor(doc, reason, count, change);
      const kept = warp === previous && this.samples !== null && this.samples.length === warp.count * SAMPLE_STRIDE;
      if (kept && change === undefined) this.changed = { first: 0, last: -1 };
      else if (kept && change && !change.everything) this.resampleRange(change);
      else this.resampleAll(doc, warp);
      // Gap search waits for the end of a live drag.
      if (reason !== 'update') this.gaps = this.path!.gaps();
    } catch (error) {
      this.clear();
      throw error;
    }
  }

  /** The sample (SAMPLE_STRIDE) at playback time `t` (clamped to the path), time field = `t`; null without a path. */
  sampleAt(doc: CameraDocument, t: number): Float64Array | null {
    const { path, warp } = this;
    if (!path || !warp) return null;
    const time = Math.min(warp.end, Math.max(warp.start, t));
    return samplePlayback(path, doc.keyframes, doc.settings, warp, Float64Array.of(time));
  }

  /** Drops the path (freeing the core's memory) and everything derived from it. */
  clear(): void {
    this.path?.free();
    this.path = null;
    this.mirrored = null;
    this.built = null;
    this.samples = null;
    this.changed = null;
    this.warp = null;
    this.gaps = [];
  }

  /**
   * Makes the CorePath mirror `doc`: in place when one keyframe changed, was
   * added or was removed (returns the core's change, or undefined when no
   * keyframe changed); otherwise a new path (returns null: everything changed).
   */
  private sync(doc: CameraDocument): PathChange | null | undefined {
    const before = this.mirrored;
    this.mirrored = doc;
    if (this.path && before && sameSettings(before, doc)) {
      const edit = oneKeyframeEdit(before.keyframes, doc.keyframes);
      if (edit === 'none') return undefined;
      if (edit) {
        try {
          const { path } = this;
          if (edit.kind === 'replace') return path.replaceKey(edit.index, doc.keyframes[edit.index]!);
          if (edit.kind === 'insert') return path.insertKey(edit.index, doc.keyframes[edit.index]!);
          return path.removeKey(edit.index);
        } catch {
          // The full build below reports the problem (with the document's numbering).
        }
      }
    }
    this.path?.free();
    this.path = null;
    this.path = this.core.path(doc.keyframes, doc.settings);
    return null;
  }

  /**
   * The warp for `doc`: the current one where it still holds (module docs), else
   * a new one. A constant-speed warp is kept during a drag (marked stale), for its
   * cancel (the path is back to what it was measured on), and while nothing moved.
   */
  private warpFor(doc: CameraDocument, reason: HistoryReason, count: number, change: PathChange | null | undefined): BuiltWarp {
    const built = this.built;
    const signature = timingSignature(doc);
    if (built && built.count === count && sameNumbers(built.signature, signature)) {
      if (!built.warp.measured) return built;
      if (reason === 'update') {
        this.warpStale ||= change !== undefined;
        return built;
      }
      if (reason === 'cancel' || (change === undefined && !this.warpStale)) {
        this.warpStale = false;
        return built;
      }
    }
    const warp = buildTimeWarp(this.path!, doc.keyframes, doc.settings);
    const pathTimes = warp.identity ? null : warp.pathTimes(evenTimes(warp.start, warp.end, count));
    this.built = { warp, signature, count, pathTimes };
    this.warpStale = false;
    return this.built;
  }

  private resampleAll(doc: CameraDocument, built: BuiltWarp): void {
    const { warp, count } = built;
    const path = this.path!;
    this.samples = warp.identity ? path.sampleUniform(count) : samplePlayback(path, doc.keyframes, doc.settings, warp, evenTimes(warp.start, warp.end, count));
    this.warp = warp;
    this.changed = null;
  }

  /** Samples again only the display samples whose path time lies in `change`, in place. */
  private resampleRange(change: PathChange): void {
    const samples = this.samples!;
    const { warp, count, pathTimes } = this.built!;
    const path = this.path!;
    const timeOf = pathTimes ? (i: number) => pathTimes[i]! : (i: number) => sampleTime(samples, i);
    const first = firstAtOrAbove(count, timeOf, change.start);
    const last = lastAtOrBelow(count, timeOf, change.end);
    if (last < first) {
      this.changed = { first, last: first - 1 };
      return;
    }
    let part: Float64Array;
    if (pathTimes) {
      part = path.sampleAt(pathTimes.subarray(first, last + 1));
      const playback = evenTimes(warp.start, warp.end, count);
      for (let i = first; i <= last; i++) part[(i - first) * SAMPLE_STRIDE] = playback[i]!;
    } else {
      part = path.sampleUniform(count, first, last);
    }
    samples.set(part, first * SAMPLE_STRIDE);
    this.changed = { first, last };
  }
}

/** Whether the path settings (what a CorePath is built for) are the same. */
function sameSettings(a: CameraDocument, b: CameraDocument): boolean {
  const [x, y] = [a.settings, b.settings];
  return x.method === y.method && x.rho === y.rho && x.aspect === y.aspect && x.loop?.closing === y.loop?.closing;
}

/** Everything but the path's shape that a warp depends on: timing mode, speed limit, the path's end, and per keyframe its time, hold and eases. */
function timingSignature(doc: CameraDocument): number[] {
  const { mode, maxSpeed } = doc.settings.timing;
  // The path's end too: a loop's end moves with its closing segment.
  const out = [mode === 'constant-speed' ? 1 : 0, maxSpeed ?? -1, pathEnd(doc.keyframes, doc.settings)];
  for (const k of doc.keyframes) out.push(k.time, k.hold ?? 0, k.easeIn ?? 0, k.easeOut ?? 0);
  return out;
}

function sameNumbers(a: readonly number[], b: readonly number[]): boolean {
  return a.length === b.length && a.every((t, i) => t === b[i]);
}

type KeyframeEdit = { kind: 'replace' | 'insert' | 'remove'; index: number } | 'none' | null;

/**
 * How `after` differs from `before` (both sorted by time; document edits keep
 * untouched keyframes' identity): one keyframe replaced, inserted or removed,
 * nothing, or more (null).
 */
function oneKeyframeEdit(before: readonly Keyframe[], after: readonly Keyframe[]): KeyframeEdit {
  const n = Math.min(before.length, after.length);
  let head = 0;
  while (head < n && before[head] === after[head]) head++;
  if (head === before.length && head === after.length) return 'none';
  let tail = 0;
  while (tail < n - head && before[before.length - 1 - tail] === after[after.length - 1 - tail]) tail++;
  const removed = before.length - head - tail;
  const added = after.length - head - tail;
  if (removed === 1 && added === 1) return before[head]!.id === after[head]!.id ? { kind: 'replace', index: head } : null;
  if (removed === 0 && added === 1) return { kind: 'insert', index: head };
  if (removed === 1 && added === 0) return { kind: 'remove', index: head };
  return null;
}

/** Smallest i in [0, count) with time(i) ≥ t (count when none); time nondecreasing. */
function firstAtOrAbove(count: number, time: (i: number) => number, t: number): number {
  let lo = 0;
  let hi = count;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (time(mid) < t) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

/** Largest i in [0, count) with time(i) ≤ t (−1 when none); time nondecreasing. */
function lastAtOrBelow(count: number, time: (i: number) => number, t: number): number {
  let lo = -1;
  let hi = count - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (time(mid) <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}
