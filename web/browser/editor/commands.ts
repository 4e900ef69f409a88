/**
 * Editor commands: every user operation, each a small method that edits the
 * document through `history` (one undo entry per operation; drags are one
 * transaction) or changes ephemeral state. The action registry, panels and
 * viewport call these; none of them touches the DOM.
 */

import { keyframeLabels, validateKeyframe, withEye, withPoi, type Keyframe, type Vec3, type Issue } from '../../headless/model/document';
import { addKeyframe, deleteKeyframe, duplicateKeyframe, insertionTime, retimeKeyframe, updateKeyframe } from '../../headless/model/edit';
import { DEFAULT_KEY_SPACING } from '../../headless/model/schema';
import { savePreferences, type Preferences } from '../../headless/model/preferences';
import type { Editor, GizmoHandle } from './editor';
import type { Viewport } from './viewport/viewport';
import { formatSeconds } from '../ui/dom';

/** Something that can be cancelled with Escape (a drag in progress). */
export interface CancellableDrag {
  cancel(): void;
}

export class Commands {
  /** The drag in progress (gizmo or timeline marker), if any. */
  activeDrag: CancellableDrag | null = null;

  constructor(
    readonly editor: Editor,
    readonly viewport: Viewport,
    private readonly storage: Storage,
  ) {}

  private label(id: string): string {
    return keyframeLabels(this.editor.doc.keyframes).get(id) ?? '?';
  }

  private reportIssues(issues: Issue[]): void {
    this.editor.setStatus(issues.map((i) => i.message).join(' '), 'error');
  }

  /** Where the playhead goes for keyframe `id`: its playback time (differs from its time when re-timed). */
  private playheadAt(id: string, fallback: number): number {
    return this.editor.playbackTimeOfKey(id) ?? fallback;
  }

  /** Selects a keyframe and moves the playhead to it (the camera view shows it). */
  select(id: string | null): void {
    const k = id === null ? undefined : this.editor.doc.keyframes.find((x) => x.id === id);
    this.editor.setState(k ? { selectedId: k.id, playhead: this.playheadAt(k.id, k.time) } : { selectedId: null });
    if (k) this.editor.setStatus(`Keyframe ${this.label(k.id)} selected.`);
  }

  /** Adds a keyframe from the current view at the playhead (or after the last key). */
  addKeyframe(): void {
    const { editor } = this;
    const view = this.viewport.captureView();
    const doc = editor.doc;
    // The playhead is playback time; keyframes live on the path's time scale.
    const time = insertionTime(doc, editor.pathTimeOfPlayback(editor.state.playhead));
    const result = addKeyframe(doc, { time, ...view, origin: 'user' });
    if (result.issues.length > 0) return this.reportIssues(result.issues);
    const gapsBefore = editor.gaps.length;
    editor.history.apply('Add keyframe', () => result.document);
    editor.setState({ selectedId: result.id, playhead: this.playheadAt(result.id, time) });
    const added = `Added keyframe ${this.label(result.id)} at ${formatSeconds(time)}.`;
    const newGaps = editor.gaps.length - gapsBefore;
    if (newGaps > 0) {
      // A new view far from its neighbours can make the path flip: say so where the user looks.
      const which = newGaps === 1 ? 'a gap (a sudden flip of the view)' : `${newGaps} gaps (sudden flips of the view)`;
      editor.setStatus(`${added} It makes ${which}: Fix gaps repairs ${newGaps === 1 ? 'it' : 'them'}, or Undo.`, 'warning');
    } else {
      editor.setStatus(added, 'success');
    }
  }

  deleteSelected(): void {
    const k = this.editor.selected;
    if (!k) return;
    const label = this.label(k.id);
    this.editor.history.apply(`Delete keyframe ${label}`, (d) => deleteKeyframe(d, k.id));
    this.editor.setStatus(`Deleted keyframe ${label}. Undo restores it.`);
  }

  duplicateSelected(): void {
    const { editor } = this;
    const k = editor.selected;
    if (!k) return;
    const keys = editor.doc.keyframes;
    const next = keys[keys.indexOf(k) + 1];
    const time = next ? (k.time + next.time) / 2 : k.time + DEFAULT_KEY_SPACING;
    const result = duplicateKeyframe(editor.doc, k.id, time);
    if (result.issues.length > 0) return this.reportIssues(result.issues);
    editor.history.apply(`Duplicate keyframe ${this.label(k.id)}`, () => result.document);
    const placed = result.document.keyframes.find((x) => x.id === result.id);
    editor.setState({ selectedId: result.id, playhead: this.playheadAt(result.id, placed?.time ?? time) });
    editor.setStatus(`Duplicated as keyframe ${this.label(result.id)} at ${formatSeconds(placed?.time ?? time)}.`, 'success');
  }

  /** Moves the navigation camera to the selected keyframe's view and the playhead to its time. */
  goToSelected(): void {
    const k = this.editor.selected;
    if (!k) return;
    this.viewport.goToKeyframe(k);
    this.editor.setState({ playhead: this.playheadAt(k.id, k.time) });
  }

  /** Replaces the selected keyframe's POI, eye offset, up and FOV with the current view. */
  setSelectedToView(): void {
    const k = this.editor.selected;
    if (!k) return;
    this.editKeyframe(k.id, this.viewport.captureView(), `Set keyframe ${this.label(k.id)} to view`);
  }

  /** Validated edit of one keyframe; returns the issues (empty on success). */
  editKeyframe(id: string, patch: Partial<Omit<Keyframe, 'id'>>, label = `Edit keyframe ${this.label(id)}`): Issue[] {
    const doc = this.editor.doc;
    const k = doc.keyframes.find((x) => x.id === id);
    if (!k) return [];
    const issues = validateKeyframe(doc, { ...k, ...patch });
    if (issues.length > 0) return issues;
    this.editor.history.apply(label, (d) => updateKeyframe(d, id, patch));
    return [];
  }

  /** Selects the previous (-1) or next (+1) keyframe relative to the selection or playhead. */
  stepKeyframe(direction: -1 | 1): void {
    const { editor } = this;
    const keys = editor.doc.keyframes;
    if (keys.length === 0) return;
    const ref = editor.selected?.time ?? editor.pathTimeOfPlayback(editor.state.playhead);
    const target = direction > 0 ? keys.find((k) => k.time > ref + 1e-9) : [...keys].reverse().find((k) => k.time < ref - 1e-9);
    const k = target ?? (direction > 0 ? keys[keys.length - 1] : keys[0]);
    if (!k) return;
    editor.setState({ selectedId: k.id, playhead: this.playheadAt(k.id, k.time) });
  }

  startPickPoi(): void {
    if (!this.editor.selected) return;
    this.editor.setState({ pickingPoi: true });
    this.editor.setStatus('Click a surface to set the POI of the selected keyframe. Escape cancels.', 'info');
  }

  pickPoi(point: Vec3): void {
    const k = this.editor.selected;
    this.editor.setState({ pickingPoi: false });
    if (!k) return;
    // The eye stays where it is; only what it looks at changes.
    const issues = this.editKeyframe(k.id, withPoi(k, point), `Pick POI of ${this.label(k.id)}`);
    if (issues.length > 0) this.reportIssues(issues);
    else this.editor.setStatus(`POI of keyframe ${this.label(k.id)} set to the picked surface point.`, 'success');
  }

  undo(): void {
    const label = this.editor.history.undoLabel();
    if (this.editor.history.undo()) this.editor.setStatus(`Undid: ${label ?? 'change'}.`);
  }

  redo(): void {
    const label = this.editor.history.redoLabel();
    if (this.editor.history.redo()) this.editor.setStatus(`Redid: ${label ?? 'change'}.`);
  }

  // --- Gizmo drag: one transaction per drag ---------------------------------

  gizmoBegin(handle: GizmoHandle): void {
    const k = this.editor.selected;
    if (!k) return;
    this.dragLabel = `Moved the ${handle === 'eye' ? 'eye' : 'POI'} of keyframe ${this.label(k.id)}`;
    this.editor.history.begin(this.dragLabel);
    this.activeDrag = { cancel: () => this.viewport.gizmo.cancel() };
  }

  /**
   * One live edit of the dragged point (history.update → re-sample → path buffers).
   * Dragging the eye changes the eye offset; dragging the POI keeps the eye where it is.
   */
  gizmoMove(handle: GizmoHandle, position: Vec3): void {
    const k = this.editor.selected;
    if (!k || !this.editor.history.inTransaction) return;
    this.editor.history.update((d) => updateKeyframe(d, k.id, handle === 'eye' ? withEye(k, position) : withPoi(k, position)));
  }

  gizmoCommit(): void {
    this.activeDrag = null;
    if (!this.editor.history.inTransaction) return;
    this.editor.history.commit();
    this.editor.setStatus(`${this.dragLabel}. Undo reverts it.`, 'success');
  }

  private dragLabel = '';

  gizmoCancel(): void {
    this.activeDrag = null;
    if (this.editor.history.inTransaction) this.editor.history.cancel();
    this.editor.setStatus('Drag cancelled.');
  }

  // --- Timeline marker drag (retime) -----------------------------------------

  retimeBegin(id: string): void {
    this.editor.history.begin(`Retime keyframe ${this.label(id)}`);
    this.editor.setState({ selectedId: id });
    this.activeDrag = { cancel: () => this.retimeCancel() };
  }

  /** Live retime; a time another keyframe holds is skipped (the edit refuses it). */
  retimeMove(id: string, time: number): void {
    if (!this.editor.history.inTransaction) return;
    this.editor.history.update((d) => retimeKeyframe(d, id, time));
  }

  retimeCommit(): void {
    this.activeDrag = null;
    if (!this.editor.history.inTransaction) return;
    this.editor.history.commit();
    const k = this.editor.selected;
    if (k) this.editor.setStatus(`Keyframe ${this.label(k.id)} retimed to ${formatSeconds(k.time)}. Undo reverts it.`, 'success');
  }

  retimeCancel(): void {
    this.activeDrag = null;
    if (this.editor.history.inTransaction) this.editor.history.cancel();
    this.editor.setStatus('Retime cancelled.');
  }

  // --- Timeline hold-bar drag ------------------------------------------------

  holdBegin(id: string): void {
    this.editor.history.begin(`Hold at keyframe ${this.label(id)}`);
    this.editor.setState({ selectedId: id });
    this.activeDrag = { cancel: () => this.holdCancel() };
  }

  /** Live hold change (seconds, clamped at 0). */
  holdMove(id: string, seconds: number): void {
    if (!this.editor.history.inTransaction) return;
    this.editor.history.update((d) => updateKeyframe(d, id, { hold: Math.max(0, seconds) }));
  }

  holdCommit(): void {
    this.activeDrag = null;
    if (!this.editor.history.inTransaction) return;
    this.editor.history.commit();
    const k = this.editor.selected;
    if (k) this.editor.setStatus(`Keyframe ${this.label(k.id)} holds for ${formatSeconds(k.hold ?? 0)}. Undo reverts it.`, 'success');
  }

  holdCancel(): void {
    this.activeDrag = null;
    if (this.editor.history.inTransaction) this.editor.history.cancel();
    this.editor.setStatus('Hold change cancelled.');
  }

  /** Escape: cancels a drag, else the POI pick mode, else closes help, else clears the selection. */
  escape(): void {
    const { editor } = this;
    if (this.activeDrag) return this.activeDrag.cancel();
    if (editor.state.pickingPoi) {
      editor.setState({ pickingPoi: false });
      return editor.setStatus('POI pick cancelled.');
    }
    if (editor.state.helpOpen) return editor.setState({ helpOpen: false });
    if (editor.state.selectedId) editor.setState({ selectedId: null });
  }

  setPreference<K extends keyof Preferences>(key: K, value: Preferences[K]): void {
    this.editor.prefs = { ...this.editor.prefs, [key]: value };
    savePreferences(this.storage, this.editor.prefs);
    this.editor.requestRefresh();
    this.viewport.requestRender();
  }
}
