/**
 * The editor's speed analysis: perceived (image-flow) speed of the current
 * path and, while "Compare" is on, the same keyframes under every method.
 *
 * Speeds are the core's image-flow speed (paper Eq. 22) in metric units per
 * second of *playback* time, so they show what the viewer sees with the
 * document's timing. The current curve comes from the editor's display samples
 * (equal playback steps) and follows a drag live; the comparison is computed
 * only when Compare is on, once per committed document (never per drag move).
 */
import type { CameraDocument, Method } from '../../../headless/model/document';
import { sampleCount } from '../../../headless/core/layout';
import { compareWithTiming, speedCurveOf, type MethodCurve, type SpeedCurve } from '../../../headless/analysis/compare';
import type { Editor } from '../editor';
import { errorMessage } from '../../../headless/model/errors';

export class SpeedAnalysis {
  /** The comparison for `comparedDoc` (empty while Compare is off or without a path). */
  curves: MethodCurve[] = [];
  /** Why the comparison failed, or null. */
  compareError: string | null = null;
  /** Increases whenever `curves` change (ghost paths and the plot redraw on change). */
  version = 0;
  private comparedDoc: CameraDocument | null = null;
  private current: { samples: Float64Array; version: number; curve: SpeedCurve } | null = null;

  constructor(private readonly editor: Editor) {}

  /** The current path's speed over the display samples; null without a path. Cached per sample array and version (a drag rewrites samples in place). */
  currentCurve(): SpeedCurve | null {
    const { core, samples, samplesVersion: version } = this.editor;
    if (!core || !samples || sampleCount(samples) < 2) return null;
    if (this.current?.samples === samples && this.current.version === version) return this.current.curve;
    const curve = speedCurveOf(core, samples);
    this.current = { samples, version, curve };
    return curve;
  }

  /** The comparison curve of `method`, if computed. */
  curveOf(method: Method): MethodCurve | undefined {
    return this.curves.find((c) => c.method === method);
  }

  /**
   * Brings the comparison up to date: computes it when Compare is on, no drag is in
   * progress and the document changed since; clears it when Compare is off.
   * Returns true when `curves` changed.
   */
  update(): boolean {
    const { editor } = this;
    if (!editor.prefs.compare) {
      if (this.curves.length === 0 && this.comparedDoc === null) return false;
      return this.set([], null, null);
    }
    if (editor.history.inTransaction || editor.doc === this.comparedDoc) return false;
    const { core, doc } = editor;
    if (!core || doc.keyframes.length < 2) return this.set([], null, doc);
    try {
      return this.set(compareWithTiming(core, doc.keyframes, doc.settings), null, doc);
    } catch (error) {
      return this.set([], errorMessage(error), doc);
    }
  }

  private set(curves: MethodCurve[], error: string | null, doc: CameraDocument | null): true {
    this.curves = curves;
    this.compareError = error;
    this.comparedDoc = doc;
    this.version++;
    return true;
  }
}
