/**
 * A camera path held by the core (a wasm `PathHandle`, in the spirit of
 * rapier.js's handles): built once per document change — keyframes validated
 * once, knots, the spline's level-1 geodesics — then queried (samples, speed,
 * arc length, gaps) and edited in place. An edit of one keyframe sets up again
 * only the segments that use it and returns the time range where the path
 * changed, so callers re-sample only there.
 *
 * Lifecycle: `core.path(keys, settings)` builds it; `free()` releases the wasm
 * memory when the path is replaced. A path that is dropped without `free()` is
 * released by a FinalizationRegistry (a safety net: garbage collection may come
 * late). Every call after `free()` throws a CoreError.
 */
import * as wasm from './pkg/optflowcam_core.js';
import type { Keyframe, Parametrization, Settings } from '../model/document';
import { call, CoreError } from './coreError';
import { ALPHA, METHOD_CODE, packKey, packKeys, unpackFix, unpackGaps, type Gap, type GapFix } from './records';

/** Where an edit changed the path: path times `[start, end]` (seconds), or everything. */
export interface PathChange {
  start: number;
  end: number;
  everything: boolean;
}

/**
 * Metric arc length S(t) of a path (core-rs/src/arc_length.rs): nodes include
 * every keyframe time; per interval the chord speed and the speeds at its ends.
 */
export interface ArcLengthTable {
  /** Path times of the nodes, seconds, strictly increasing; every keyframe time is one of them. */
  readonly times: Float64Array;
  /** S at each node, metric units: 0 at the first, nondecreasing, `total` at the last. */
  readonly lengths: Float64Array;
  /** Metric length of the whole path. */
  readonly total: number;
  /** Per interval (nodes j, j + 1), metric units per second: chord length / duration. */
  readonly chordSpeeds: Float64Array;
  /** Per interval: the speed at its start and its end (one-sided at keyframes), metric units per second. */
  readonly startSpeeds: Float64Array;
  readonly endSpeeds: Float64Array;
}

/** The `closing` argument of the core's PathHandle: a loop's closing duration (settings.loop, two keyframes or more), 0 for an open path. */
export function closingOf(keys: readonly Keyframe[], settings: Pick<Settings, 'loop'>): number {
  return keys.length >= 2 ? (settings.loop?.closing ?? 0) : 0;
}

const registry = new FinalizationRegistry<wasm.PathHandle>((handle) => handle.free());

export class CorePath {
  private handle: wasm.PathHandle | null;

  /**
   * Validates `keys` (sorted by time) and builds the path, closed when
   * `settings.loop` is set (the last keyframe joined back to the first over
   * `loop.closing` seconds; samples, arc length, gaps and their repair then
   * cover the closing segment, to the loop end). Throws CoreError on bad input.
   */
  constructor(keys: readonly Keyframe[], readonly settings: Readonly<Pick<Settings, 'method' | 'rho' | 'aspect' | 'loop'>>) {
    const handle = call('Sampling the path', () => new wasm.PathHandle(packKeys(keys), METHOD_CODE[settings.method], settings.rho, settings.aspect, closingOf(keys, settings)));
    this.handle = handle;
    registry.register(this, handle, this);
  }

  /** Number of keyframes. */
  get keyCount(): number {
    return this.live().key_count;
  }

  /** True after `free()`. */
  get freed(): boolean {
    return this.handle === null;
  }

  /** Samples at `times` (seconds; sorted times are fastest), SAMPLE_STRIDE each. */
  sampleAt(times: Float64Array): Float64Array {
    return call('Sampling the path', () => this.live().sample_at(times));
  }

  /** Samples `first..last` (inclusive) of `count` equally spaced from the first to the last keyframe time (a loop: to the loop end) — the times of `core.sampleUniform`. */
  sampleUniform(count: number, first = 0, last = count - 1): Float64Array {
    return call('Sampling the path', () => this.live().sample_uniform(count, first, last));
  }

  /** Image-flow speed (Eq. 22) of the path at `times` (sorted), metric units per second: `imageFlowSpeed(sampleAt(times))`. */
  speedsAt(times: Float64Array): Float64Array {
    return call('Measuring speed', () => this.live().speeds_at(times));
  }

  /** The metric arc-length table, measured in one core call. */
  arcLengthTable(): ArcLengthTable {
    const a = call('Measuring the path', () => this.live().arc_length());
    const n = a[0]!;
    const part = (start: number, length: number) => a.subarray(start, start + length);
    const lengths = part(1 + n, n);
    return { times: part(1, n), lengths, total: lengths[n - 1]!, chordSpeeds: part(1 + 2 * n, n - 1), startSpeeds: part(3 * n, n - 1), endSpeeds: part(4 * n - 1, n - 1) };
  }

  /** The gaps of an OptFlowCam path (none for the other methods); only segments changed since the last call are searched. */
  gaps(): Gap[] {
    return call('Finding gaps', () => unpackGaps(this.live().gaps()));
  }

  /** The keyframes that repair the gaps (the path itself is unchanged). */
  fixGaps(): GapFix {
    return call('Fixing gaps', () => unpackFix(this.live().fix_gaps()));
  }

  /**
   * Keyframe times spaced by geodesic distance; first and last kept. A loop
   * spaces its closing segment too and keeps the loop end: one more time, the
   * loop end (the new closing duration is it minus the last keyframe's time).
   */
  redistributeTimes(p: Parametrization): number[] {
    return call('Redistributing times', () => Array.from(this.live().redistribute_times(ALPHA[p])));
  }

  /** Replaces keyframe `index` (its time strictly between its neighbours'). */
  replaceKey(index: number, key: Keyframe): PathChange {
    return change(call('Editing the path', () => this.live().replace_key(index, packKey(key))));
  }

  /** Inserts `key` as keyframe `index` (its time strictly between keyframes index − 1 and index). */
  insertKey(index: number, key: Keyframe): PathChange {
    return change(call('Editing the path', () => this.live().insert_key(index, packKey(key))));
  }

  /** Removes keyframe `index` (a path keeps at least 2). */
  removeKey(index: number): PathChange {
    return change(call('Editing the path', () => this.live().remove_key(index)));
  }

  /** Releases the core's memory; the path is unusable afterwards. Safe to call twice. */
  free(): void {
    const handle = this.handle;
    if (!handle) return;
    this.handle = null;
    registry.unregister(this);
    handle.free();
  }

  private live(): wasm.PathHandle {
    if (!this.handle) throw new CoreError('This path was freed (its document was replaced); build a new one with core.path().');
    return this.handle;
  }
}

function change(a: Float64Array): PathChange {
  return { start: a[0]!, end: a[1]!, everything: a[2] === 1 };
}
