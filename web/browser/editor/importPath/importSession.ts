/**
 * One "Import camera path…" from an opened file to the imported document: which recording
 * (camera) of the file, the .gsc assumptions (FOV, units), the POI rule with the scene on
 * screen, and the fit at the chosen tolerance — previewed live in the editor as a history
 * transaction (the fitted path is the document while the dialog is open), committed by
 * Import as one undo step, cancelled by Cancel or Escape.
 */
import { DEFAULT_FIT_TOLERANCE, type KeyframeFit } from '../../../headless/core/fit';
import { DEFAULT_FOV, LIMITS } from '../../../headless/model/document';
import { errorMessage } from '../../../headless/model/errors';
import { METRES_TO_GAIA_IU } from '../../../headless/export/gsc';
import { fitRecording, packRecording, type FittedRecording } from '../../../headless/import/fitRecording';
import { fitCapture } from '../../../headless/import/captureFit';
import type { RecordingSource } from '../../../headless/import/openRecording';
import { choosePoi, type PoiChoice } from '../../../headless/import/poi';
import type { Recording } from '../../../headless/import/recording';
import { CAPTURE_FIT_TOLERANCE, DEFAULT_CAPTURE_FPS } from '../../../headless/import/captureRecording';
import type { Commands } from '../commands';
import { sceneContext } from './sceneSurface';
import type { RecordedGhost } from './recordedGhost';

/** What the dialog shows after each change. */
export interface SessionView {
  recording: Recording | null;
  poi: PoiChoice | null;
  fit: KeyframeFit | null;
  /** The file's precision limit, when it is coarser than the tolerance (fitRecording). */
  precision: FittedRecording['precision'];
  /** Why there is nothing to import (an unreadable recording, cameras the core rejects). */
  problem: string | null;
  /** σ (frames) of the smoothing the capture fit used; 0: none. */
  smoothing: number;
}

export interface SessionSettings {
  choice: number;
  /** .gsc: assumed vertical FOV, degrees; scene units per Gaia Sky internal unit. */
  fovDeg: number;
  unitsPerIu: number;
  tolerance: number;
  maxKeys: number;
  /** Captures: image i at i / fps. */
  fps: number;
}

export const DEFAULT_SESSION: Readonly<SessionSettings> = Object.freeze({
  choice: 0,
  fovDeg: DEFAULT_FOV,
  unitsPerIu: 1 / METRES_TO_GAIA_IU,
  tolerance: DEFAULT_FIT_TOLERANCE,
  maxKeys: LIMITS.maxKeyframes,
  fps: DEFAULT_CAPTURE_FPS,
});

export class ImportSession {
  settings: SessionSettings = { ...DEFAULT_SESSION };
  private recording: Recording | null = null;
  private poi: PoiChoice | null = null;
  private packed: Float64Array | null = null;
  private fit: KeyframeFit | null = null;
  private precision: FittedRecording['precision'] = null;
  private problem: string | null = null;
  private smoothing = 0;
  private readonly scene;
  private readonly aspect: number;
  private open = true;

  constructor(
    private readonly commands: Commands,
    readonly source: RecordingSource,
    readonly fileName: string,
    private readonly ghost: RecordedGhost,
  ) {
    const { editor } = commands;
    // A hand-held capture jitters: its default tolerance smooths that (captureRecording.ts).
    if (source.capture) this.settings.tolerance = CAPTURE_FIT_TOLERANCE;
    this.scene = editor.doc.scene;
    this.aspect = editor.doc.settings.aspect;
    editor.setState({ playing: false, selectedId: null });
    editor.history.begin(`Import camera path ${fileName}`);
    commands.activeDrag = { cancel: () => this.cancel() };
  }

  get view(): SessionView {
    return { recording: this.recording, poi: this.poi, fit: this.fit, precision: this.precision, problem: this.problem, smoothing: this.smoothing };
  }

  /** Reads the chosen recording and its POIs (after a change of camera or .gsc assumptions), then fits. */
  prepare(): SessionView {
    const s = this.settings;
    try {
      this.recording = this.source.record(s.choice, { gscFovDeg: s.fovDeg, gscUnitScale: 1 / s.unitsPerIu, fps: s.fps });
      this.poi = choosePoi(this.recording, sceneContext(this.commands.viewport.content, this.recording));
      this.packed = packRecording(this.recording, this.poi);
      this.problem = null;
    } catch (error) {
      this.recording = this.poi = this.packed = this.fit = this.precision = null;
      this.problem = errorMessage(error);
    }
    this.ghost.show(this.recording);
    return this.refit();
  }

  /** Fits at the current tolerance and previews the result as the document. */
  refit(): SessionView {
    const { editor } = this.commands;
    if (!this.recording || !this.poi || !this.packed || !editor.core) return this.view;
    try {
      const options = { tolerance: this.settings.tolerance, maxKeys: this.settings.maxKeys, scene: this.scene, aspect: this.aspect };
      // A capture's cameras jitter: fitCapture also tries them smoothed (captureFit.ts).
      const fitted = this.source.capture
        ? fitCapture(editor.core, this.recording, this.poi, options)
        : { ...fitRecording(editor.core, this.recording, this.poi, options, this.packed), smoothing: 0 };
      this.smoothing = fitted.smoothing;
      this.fit = fitted.fit;
      this.precision = fitted.precision;
      this.problem = null;
      editor.history.update(() => fitted.document);
      editor.setState({ playhead: fitted.document.keyframes[0]!.time });
    } catch (error) {
      this.fit = null;
      this.problem = errorMessage(error);
    }
    return this.view;
  }

  /** Keeps the fitted document (one undo step). */
  commit(): boolean {
    if (!this.open || !this.fit) return false;
    const { editor } = this.commands;
    this.finish();
    editor.history.commit();
    const rec = this.recording!;
    const last = rec.frames[rec.frames.length - 1]!.time;
    editor.setStatus(
      `Imported the camera path of "${this.fileName}": ${this.fit.keys.length} keyframes from ${rec.frames.length} frames ` +
      `(${rec.frames[0]!.time.toFixed(2)}–${last.toFixed(2)} s at ${Number(rec.fps.toFixed(3))} fps), worst deviation ${this.fit.worst.toExponential(2)}. Undo restores the previous document.`,
      'success',
    );
    return true;
  }

  /** Leaves the document as it was. */
  cancel(): void {
    if (!this.open) return;
    this.finish();
    this.commands.editor.history.cancel();
    this.commands.editor.setStatus(`Import of "${this.fileName}" cancelled; the document is unchanged.`);
  }

  private finish(): void {
    this.open = false;
    this.commands.activeDrag = null;
    this.ghost.show(null);
    this.onClose();
  }

  /** Set by the dialog: removes it. */
  onClose: () => void = () => undefined;
}
