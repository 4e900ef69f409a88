/**
 * Commands on the whole path: interpolation settings, "Redistribute times",
 * duration, and gap repair ("Fix gaps"). Each is one undo entry.
 */

import { keyframeLabels, validateSettings, type Parametrization, type Timing } from '../../headless/model/document';
import { addKeyframe, patchedTiming, scaleDuration, updateSettings, deleteKeyframe, type SettingsPatch } from '../../headless/model/edit';
import type { CameraDocument, Issue } from '../../headless/model/document';
import { closingFromSpacing, keepLoopEnd, setLoop, setTimesKeepingLoop } from '../../headless/model/loop';
import type { Editor } from './editor';
import { formatSeconds } from '../ui/dom';

const SETTING_NAMES: Record<keyof SettingsPatch, string> = {
  method: 'interpolation',
  parametrization: 'knot spacing',
  rho: 'ρ',
  fps: 'frames per second',
  aspect: 'aspect',
  timing: 'playback timing',
  loop: 'loop',
};

/** E.g. "constant perceived speed, at most 0.5 per second". */
function describeTiming(timing: Timing): string {
  const mode = timing.mode === 'constant-speed' ? 'constant perceived speed' : 'keyframe times';
  return timing.maxSpeed === undefined ? mode : `${mode}, at most ${timing.maxSpeed} per second`;
}

export class PathCommands {
  constructor(private readonly editor: Editor) {}

  /** Validated settings change (`timing` may be partial); returns the issues (empty on success). */
  changeSettings(patch: SettingsPatch): Issue[] {
    const doc = this.editor.doc;
    const timing = patchedTiming(doc.settings.timing, patch.timing);
    const issues = validateSettings({ ...doc.settings, ...patch, timing });
    if (issues.length > 0) return issues;
    const names = (Object.keys(patch) as (keyof SettingsPatch)[]).map((k) => SETTING_NAMES[k]).join(', ');
    this.editor.history.apply(`Change ${names}`, (d) => updateSettings(d, patch));
    this.editor.setStatus(patch.timing ? `Playback timing: ${describeTiming(timing)}. Undo reverts it.` : `Changed ${names}. Undo reverts it.`, 'success');
    return [];
  }

  /** Scales keyframe times about the first key so the path lasts `seconds`. */
  changeDuration(seconds: number): Issue[] {
    const doc = this.editor.doc;
    if (doc.keyframes.length < 2) return [{ path: 'duration', message: 'Add at least two keyframes before setting a duration.' }];
    if (!Number.isFinite(seconds) || seconds <= 0) return [{ path: 'duration', message: 'Duration must be a positive number of seconds.' }];
    const next = scaleDuration(doc, seconds);
    if (next === doc) return [{ path: 'duration', message: `A duration of ${seconds} s would make keyframe times collide.` }];
    this.editor.history.apply('Change duration', () => next);
    this.editor.setStatus(`Duration set to ${formatSeconds(seconds)}; keyframe times scaled about the first.`, 'success');
    return [];
  }

  /** New keyframe times from the core's geodesic distances (first and last kept). */
  redistributeTimes(parametrization: Parametrization): void {
    const { editor } = this;
    const { core, doc } = editor;
    if (!core) return editor.setStatus('The interpolation core is not loaded; times cannot be redistributed.', 'error');
    if (doc.keyframes.length < 3) return editor.setStatus('Redistributing times needs at least three keyframes.', 'warning');
    try {
      const times = core.redistributeTimes(doc.keyframes, doc.settings, parametrization);
      const next = setTimesKeepingLoop(doc, times);
      if (next === doc) return editor.setStatus('The redistributed times would not strictly increase; nothing changed.', 'warning');
      editor.history.apply(`Redistribute times (${parametrization})`, () => next);
      editor.setStatus(`Keyframe times redistributed (${parametrization}). Undo restores the previous times.`, 'success');
    } catch (error) {
      editor.setStatus(`Redistribute times failed: ${editor.describePathError(error)}`, 'error');
    }
  }

  /**
   * "Loop path": closes the path (the last keyframe joined back to the first, the
   * closing duration from the knot spacing, model/loop.ts) or opens it again. One undo entry.
   */
  setLoop(on: boolean): void {
    const { editor } = this;
    const { core, doc } = editor;
    if (on === (doc.settings.loop !== undefined)) return;
    if (!on) {
      editor.history.apply('Open the loop', (d) => setLoop(d, null));
      return editor.setStatus('The path is open again: it ends at its last keyframe. Undo closes it.', 'success');
    }
    if (doc.keyframes.length < 2) return editor.setStatus('A loop needs at least two keyframes.', 'warning');
    let spaced: number[] | null = null;
    try {
      // The closed path's spacing by the document's parametrization (any provisional closing: only ratios count).
      const provisional = setLoop(doc, 1);
      spaced = core ? core.redistributeTimes(provisional.keyframes, provisional.settings, doc.settings.parametrization) : null;
    } catch {
      spaced = null; // identical neighbours: the mean segment duration
    }
    const closing = closingFromSpacing(doc.keyframes, spaced, doc.settings.fps);
    editor.history.apply('Loop path', (d) => setLoop(d, closing));
    editor.setStatus(`The path loops: the last keyframe joins back to the first in ${formatSeconds(closing)}. Undo opens it.`, 'success');
  }

  /** Inserts the core's repair keyframes as one undo entry and reports where. */
  fixGaps(): void {
    const { editor } = this;
    const { core, doc } = editor;
    if (!core) return editor.setStatus('The interpolation core is not loaded; gaps cannot be fixed.', 'error');
    try {
      const fix = core.fixGaps(doc.keyframes, doc.settings);
      if (fix.inserted.length === 0) return editor.setStatus('No gaps to fix.', 'info');
      let next: CameraDocument = doc;
      const ids: string[] = [];
      for (const k of fix.inserted) {
        const result = addKeyframe(next, { time: k.time, poi: k.poi, eyeOffset: k.eyeOffset, up: k.up, fov: k.fov, origin: 'inserted' });
        if (result.issues.length > 0) throw new Error(result.issues.map((i) => i.message).join(' '));
        next = result.document;
        ids.push(result.id);
      }
      // A keyframe inserted into a loop's closing segment keeps the loop's end.
      next = keepLoopEnd(doc, next);
      const count = ids.length;
      editor.history.apply(`Fix gaps (${count} keyframe${count === 1 ? '' : 's'})`, () => next);
      const review = { ...editor.state.insertionReview };
      ids.forEach((id, i) => (review[id] = fix.inserted[i]!.reason));
      editor.setState({ insertionReview: review });
      const labels = keyframeLabels(next.keyframes);
      const where = ids.map((id) => `${labels.get(id)} at ${formatSeconds(next.keyframes.find((k) => k.id === id)!.time)}`).join(', ');
      const remaining = fix.remaining.length > 0 ? ` ${fix.remaining.length} gap(s) remain.` : '';
      editor.setStatus(`Fix gaps inserted ${count} keyframe${count === 1 ? '' : 's'}: ${where}.${remaining} Undo removes ${count === 1 ? 'it' : 'them'}.`, 'success');
    } catch (error) {
      editor.setStatus(`Fix gaps failed: ${editor.describePathError(error)}`, 'error');
    }
  }

  /** Accepts a keyframe inserted by "Fix gaps": it stays, and leaves the review list. */
  keepInserted(id: string): void {
    const { [id]: _kept, ...rest } = this.editor.state.insertionReview;
    this.editor.setState({ insertionReview: rest });
    const label = keyframeLabels(this.editor.doc.keyframes).get(id);
    if (label) this.editor.setStatus(`Kept inserted keyframe ${label}.`, 'success');
  }

  /** Rejects a keyframe inserted by "Fix gaps" (one undo entry); its gap comes back. */
  removeInserted(id: string): void {
    const { editor } = this;
    const label = keyframeLabels(editor.doc.keyframes).get(id);
    if (!label) return;
    const { [id]: _removed, ...rest } = editor.state.insertionReview;
    editor.history.apply(`Remove inserted keyframe ${label}`, (d) => deleteKeyframe(d, id));
    editor.setState({ insertionReview: rest, selectedId: editor.state.selectedId === id ? null : editor.state.selectedId });
    editor.setStatus(`Removed inserted keyframe ${label}. Undo brings it back.`, 'success');
  }
}
