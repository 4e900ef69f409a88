/**
 * The editor's state, split by lifetime (ARCHITECTURE.md):
 * - the document lives in `history` (undoable, autosaved);
 * - preferences in `prefs` (saved, not undoable);
 * - ephemeral state in `state` (playhead, selection, modes).
 *
 * Every document change goes through `history`. After each change the path is
 * re-sampled synchronously (so a drag's pointer move updates the path in the
 * same task) and `sampled` listeners run at once; UI panels are refreshed once
 * per animation frame via `onRefresh`. The path lives in the core as one
 * CorePath per document (displayPath.ts): moving one keyframe edits it in
 * place and re-samples only the display samples around that keyframe
 * (`samplesChange`), so a drag costs the same on 20 keyframes as on 1000.
 *
 * Timing: the playhead is *playback* time. One TimeWarp per document change
 * (web/headless/analysis/timing.ts, from `settings.timing`) maps it to path time for
 * every consumer: display samples, `sampleAt` (camera view, playhead glyph),
 * keyframe markers and exports. Keyframe timing without easing is the exact
 * identity (the samples come straight from `sampleUniform`).
 */

import { keyframeLabels, sortedByTime, type CameraDocument, type Keyframe } from '../../headless/model/document';
import { History, type HistoryReason } from '../../headless/model/history';
import { duration, timeRange } from '../../headless/model/time';
import type { Preferences } from '../../headless/model/preferences';
import { CoreError, type Core, type CorePath, type Gap } from '../../headless/core/index';
import { checkFiniteSamples } from '../../headless/core/finiteSamples';
import { firstNonFiniteSample, SAMPLE_STRIDE } from '../../headless/core/layout';
import type { TimeWarp } from '../../headless/analysis/timing';
import { DisplayPath, type SamplesChange } from './displayPath';
import { asSentence, errorMessage } from '../../headless/model/errors';
import type { PathCollision } from './viewport/collisions';

export type GizmoHandle = 'eye' | 'poi';
export type StatusTone = 'info' | 'success' | 'warning' | 'error';

/** State that is neither saved nor undoable. */
export interface EphemeralState {
  /** Playhead time in seconds. */
  playhead: number;
  playing: boolean;
  selectedId: string | null;
  /** Which point of the selected keyframe the gizmo moves. */
  gizmoHandle: GizmoHandle;
  /** True while the user is asked to click a surface for the POI. */
  pickingPoi: boolean;
  helpOpen: boolean;
  /** Keyframes inserted by "Fix gaps" and not yet kept or removed by the user, with the core's reason. */
  insertionReview: Readonly<Record<string, string>>;
}

/** A button shown with a status message (e.g. "Export JSON" when autosave fails). */
export interface StatusAction {
  label: string;
  run(): void;
}

export interface StatusMessage {
  text: string;
  tone: StatusTone;
  actions?: readonly StatusAction[];
}

/** Samples per second of path, and the bounds of the sample count. */
export const SAMPLES_PER_SECOND = 60;
export const MIN_SAMPLES = 200;
export const MAX_SAMPLES = 20000;
/** The latest a requested refresh of the panels runs when no animation frame comes first, ms. */
export const REFRESH_LATEST_MS = 100;

/** Number of uniform samples drawn for a path of `seconds` length. */
export function sampleCountFor(seconds: number): number {
  return Math.min(MAX_SAMPLES, Math.max(MIN_SAMPLES, Math.ceil(SAMPLES_PER_SECOND * seconds)));
}

export class Editor {
  readonly history: History;
  state: EphemeralState = {
    playhead: 0,
    playing: false,
    selectedId: null,
    gizmoHandle: 'eye',
    pickingPoi: false,
    helpOpen: false,
    insertionReview: {},
  };
  /** Why the last sampling failed (bad keyframe), or null. */
  sampleError: string | null = null;
  /** Where the eye path passes through scene geometry (computed by the viewport after each committed change). */
  collisions: PathCollision[] = [];
  status: StatusMessage = { text: 'Ready.', tone: 'info' };
  /** Sample count override used by benchmarks (null: derived from the duration). */
  sampleCountOverride: number | null = null;

  private readonly sampledListeners = new Set<(reason: HistoryReason | 'settings') => void>();
  private readonly refreshListeners = new Set<() => void>();
  private refreshScheduled = false;

  /** The path in the core, its warp, display samples and gaps (null without a core). */
  private readonly display: DisplayPath | null;

  constructor(
    initial: CameraDocument,
    readonly core: Core | null,
    readonly coreError: string | null,
    public prefs: Preferences,
  ) {
    this.history = new History(initial, { limit: 500 });
    this.display = core ? new DisplayPath(core) : null;
    this.resample('replace');
    this.history.subscribe((_doc, reason) => {
      this.resample(reason);
      this.keepSelectionValid();
      for (const listener of this.sampledListeners) listener(reason);
      this.requestRefresh();
    });
  }

  get doc(): CameraDocument {
    return this.history.document;
  }

  /**
   * Display samples (stride SAMPLE_STRIDE) at equal *playback* steps, time field =
   * playback time, so their spacing shows perceived speed; null when there is no path.
   * A one-keyframe change rewrites part of the same array: see `samplesChange`, `samplesVersion`.
   */
  get samples(): Float64Array | null {
    return this.display?.samples ?? null;
  }

  /** Which display samples the last change rewrote in place (inclusive indices), or null: all (possibly a new array). */
  get samplesChange(): SamplesChange | null {
    return this.display?.changed ?? null;
  }

  /** Increases with every change of `samples`, in place or not (cache keys). */
  get samplesVersion(): number {
    return this.display?.version ?? 0;
  }

  /** Playback time → path time for the current document; null when there is no path. */
  get warp(): TimeWarp | null {
    return this.display?.warp ?? null;
  }

  /** The gaps of the path (searched again after every change except a live drag's moves). */
  get gaps(): Gap[] {
    return this.display?.gaps ?? [];
  }

  /** The path held by the core for the current document (null without one); valid until the next change. */
  get corePath(): CorePath | null {
    return this.display?.corePath ?? null;
  }

  /** The selected keyframe, if any. */
  get selected(): Keyframe | undefined {
    const id = this.state.selectedId;
    return id === null ? undefined : this.doc.keyframes.find((k) => k.id === id);
  }

  /** [first keyframe time, last keyframe time or a loop's end], or [0, 0] without keyframes. */
  get pathRange(): [number, number] {
    return timeRange(this.doc);
  }

  setState(patch: Partial<EphemeralState>): void {
    this.state = { ...this.state, ...patch };
    this.requestRefresh();
  }

  setCollisions(collisions: PathCollision[]): void {
    this.collisions = collisions;
    this.requestRefresh();
  }

  /**
   * Shows a status line. While the path cannot be computed, a success or info
   * message (e.g. "Imported …") says so too, so the reason is never hidden by
   * the message of the change that caused it.
   */
  setStatus(text: string, tone: StatusTone = 'info', actions: readonly StatusAction[] = []): void {
    const problem = this.sampleError;
    const status: StatusMessage = problem && (tone === 'success' || tone === 'info') && !text.includes(problem)
      ? { text: `${asSentence(text)} The path cannot be computed: ${problem}`, tone: 'warning' }
      : { text, tone };
    this.status = actions.length > 0 ? { ...status, actions } : status;
    this.requestRefresh();
  }

  /** Listeners run synchronously after every document change, once samples are fresh. */
  onSampled(listener: (reason: HistoryReason | 'settings') => void): () => void {
    this.sampledListeners.add(listener);
    return () => this.sampledListeners.delete(listener);
  }

  /**
   * Listeners run once after any change: at the next animation frame, or after
   * {@link REFRESH_LATEST_MS} if no frame comes first (a busy or software GPU can hold frames
   * back for seconds, and the panels must not wait for the canvas).
   */
  onRefresh(listener: () => void): () => void {
    this.refreshListeners.add(listener);
    return () => this.refreshListeners.delete(listener);
  }

  requestRefresh(): void {
    if (this.refreshScheduled) return;
    this.refreshScheduled = true;
    let timer: ReturnType<typeof setTimeout> | undefined;
    const run = () => {
      if (!this.refreshScheduled) return;
      this.refreshScheduled = false;
      clearTimeout(timer);
      for (const listener of this.refreshListeners) listener();
    };
    requestAnimationFrame(run);
    timer = setTimeout(run, REFRESH_LATEST_MS);
  }

  /** Brings the path, warp, display samples and (unless mid-drag) gaps to the current document. */
  private resample(reason: HistoryReason): void {
    const doc = this.doc;
    this.sampleError = null;
    if (!this.display) return;
    try {
      this.display.update(doc, reason, this.sampleCountOverride ?? sampleCountFor(duration(doc)));
      this.checkDisplaySamples(doc);
    } catch (error) {
      this.sampleError = this.describePathError(error);
    }
  }

  /**
   * Never draw a non-finite camera, whatever the core returned: the samples the
   * last update wrote (only the changed range during a drag) are checked, and a
   * bad one drops the path so the path panel and the status line say why instead.
   */
  private checkDisplaySamples(doc: CameraDocument): void {
    const display = this.display!;
    const { samples, changed, warp } = display;
    if (!samples || !warp) return;
    const part = changed ? samples.subarray(changed.first * SAMPLE_STRIDE, (changed.last + 1) * SAMPLE_STRIDE) : samples;
    try {
      checkFiniteSamples(part, doc.keyframes, (u) => (warp.identity ? u : warp.pathTime(u)));
    } catch (error) {
      display.clear();
      throw error;
    }
  }

  /**
   * A core failure as the user reads it: keyframes the core names by index
   * (CoreError.keyframes, time order) get their labels (A, B, … / a, b, …).
   */
  describePathError(error: unknown): string {
    if (!(error instanceof CoreError)) return errorMessage(error);
    const keys = sortedByTime(this.doc.keyframes);
    const labels = keyframeLabels(keys);
    return error.labelled((i) => labels.get(keys[i]?.id ?? '') ?? String(i + 1));
  }

  /**
   * The exact sample (stride SAMPLE_STRIDE) at playback time `t` — what the
   * exporters write for that time, time field = playback time — clamped to the
   * path's range; null without a path.
   */
  sampleAt(t: number): Float64Array | null {
    const { display, warp } = this;
    if (!display || !this.samples || !warp) return null;
    const time = Math.min(warp.end, Math.max(warp.start, t));
    const cache = this.sampleCache;
    if (cache && cache.version === this.samplesVersion && cache.time === time) return cache.sample;
    try {
      const sample = display.sampleAt(this.doc, time);
      if (!sample || firstNonFiniteSample(sample) >= 0) return null;
      this.sampleCache = { version: this.samplesVersion, time, sample };
      return sample;
    } catch {
      return null;
    }
  }

  private sampleCache: { version: number; time: number; sample: Float64Array } | null = null;

  /** Playback time (s) at which the camera is at keyframe `id`; its keyframe time without a path. */
  playbackTimeOfKey(id: string): number | undefined {
    const keys = this.doc.keyframes;
    const i = keys.findIndex((k) => k.id === id);
    if (i < 0) return undefined;
    return this.warp ? this.warp.playbackTimeOfKey(i) : keys[i]!.time;
  }

  /** Path time (keyframe time scale) of playback time `u`; `u` itself without re-timing. */
  pathTimeOfPlayback(u: number): number {
    const warp = this.warp;
    return !warp || warp.identity ? u : warp.pathTime(u);
  }

  /** Playback time (s) at which the camera passes path time `t` (e.g. a gap's time); `t` itself for the identity. */
  playbackTimeOfPathTime(t: number): number {
    const warp = this.warp;
    if (!warp || warp.identity) return t;
    // pathTime is continuous and nondecreasing on [start, end]: bisect.
    let lo = warp.start;
    let hi = warp.end;
    if (t <= lo) return lo;
    if (t >= hi) return hi;
    for (let i = 0; i < 60 && hi - lo > 1e-12 * (warp.end - warp.start); i++) {
      const mid = 0.5 * (lo + hi);
      if (warp.pathTime(mid) < t) lo = mid;
      else hi = mid;
    }
    return 0.5 * (lo + hi);
  }

  private keepSelectionValid(): void {
    const id = this.state.selectedId;
    if (id !== null && !this.doc.keyframes.some((k) => k.id === id)) {
      this.state = { ...this.state, selectedId: null };
    }
  }
}
