/**
 * Commands on playback timing — *when* the camera is where, never the path's shape: a
 * keyframe's hold, its ease in / ease out, the time to the next keyframe, "Seconds per
 * transition", the global "Ease in/out" (the first keyframe's ease out and the last
 * one's ease in; a loop's arrival at its end is the first keyframe's ease in) and the speed limit ("Max perceived speed"). Each is validated and is
 * one undo entry; a refused value returns its issues and changes nothing.
 */
import { keyframeLabels, LIMITS, type Issue, type Keyframe } from '../../headless/model/document';
import { setSegmentDuration, spaceEvenly, updateKeyframe, updateSettings } from '../../headless/model/edit';
import { loopClosing } from '../../headless/model/time';
import { formatSeconds } from '../ui/dom';
import type { Editor } from './editor';

export type EaseSide = 'in' | 'out';
const EASE_FIELD = { in: 'easeIn', out: 'easeOut' } as const;

export class TimingCommands {
  constructor(private readonly editor: Editor) {}

  private label(id: string): string {
    return keyframeLabels(this.editor.doc.keyframes).get(id) ?? '?';
  }

  private key(id: string): Keyframe | undefined {
    return this.editor.doc.keyframes.find((k) => k.id === id);
  }

  /** Sets keyframe `id`'s hold to `seconds` (0 removes it). */
  setHold(id: string, seconds: number): Issue[] {
    const k = this.key(id);
    if (!k) return [];
    if (!Number.isFinite(seconds) || seconds < 0 || seconds > LIMITS.maxTime) {
      return [{ path: 'hold', message: `The hold must be a number of seconds from 0 to ${LIMITS.maxTime}; got ${Number.isNaN(seconds) ? 'no number' : seconds}.` }];
    }
    if ((k.hold ?? 0) === seconds) return [];
    const label = this.label(id);
    this.editor.history.apply(`Hold at keyframe ${label}`, (d) => updateKeyframe(d, id, { hold: seconds }));
    this.editor.setStatus(seconds > 0 ? `Keyframe ${label} holds for ${formatSeconds(seconds)}; later keyframes play ${formatSeconds(seconds)} later. Undo reverts it.` : `Keyframe ${label} no longer holds. Undo reverts it.`, 'success');
    return [];
  }

  /** Turns keyframe `id`'s ease in or out on with `strength` (0–1; 0 turns it off). */
  setEase(id: string, side: EaseSide, strength: number): Issue[] {
    const k = this.key(id);
    if (!k) return [];
    if (!Number.isFinite(strength) || strength < 0 || strength > 1) {
      return [{ path: EASE_FIELD[side], message: `The ease strength must be from 0 to 100 %; got ${Number.isNaN(strength) ? 'no number' : `${Math.round(strength * 1000) / 10} %`}.` }];
    }
    const field = EASE_FIELD[side];
    if ((k[field] ?? 0) === strength) return [];
    const label = this.label(id);
    const what = side === 'in' ? 'Ease in' : 'Ease out';
    this.editor.history.apply(`${what} at keyframe ${label}`, (d) => updateKeyframe(d, id, { [field]: strength }));
    const meaning = side === 'in' ? 'arrives at rest' : 'leaves from rest';
    this.editor.setStatus(strength > 0 ? `${what} at keyframe ${label} (${Math.round(strength * 100)} %): the camera ${meaning}. Undo reverts it.` : `${what} at keyframe ${label} turned off. Undo reverts it.`, 'success');
    return [];
  }

  /** The time from keyframe `id` to the next one becomes `seconds`; later keyframes move with it. */
  setSegmentDuration(id: string, seconds: number): Issue[] {
    const { editor } = this;
    const doc = editor.doc;
    const i = doc.keyframes.findIndex((k) => k.id === id);
    if (i < 0) return [];
    const closing = i === doc.keyframes.length - 1;
    if (closing && loopClosing(doc.keyframes, doc.settings) === null) return [{ path: 'segment', message: 'The last keyframe has no next keyframe.' }];
    if (!Number.isFinite(seconds) || seconds <= 0) return [{ path: 'segment', message: 'The time to the next keyframe must be a positive number of seconds.' }];
    if (closing && doc.settings.loop?.closing === seconds) return [];
    const next = setSegmentDuration(doc, id, seconds);
    if (next === doc) return [{ path: 'segment', message: `With ${formatSeconds(seconds)} to the next keyframe the later keyframes would leave the allowed times (0 to ${LIMITS.maxTime} s).` }];
    const labels = keyframeLabels(doc.keyframes);
    // A loop's last keyframe: its segment is the closing one, back to the first keyframe.
    const to = labels.get(doc.keyframes[closing ? 0 : i + 1]!.id);
    editor.history.apply(`Segment ${labels.get(id)}–${to} duration`, () => next);
    editor.setStatus(`${labels.get(id)} to ${to} now takes ${formatSeconds(seconds)}; ${closing ? 'the loop ends there' : 'later keyframes moved with it'}. Undo reverts it.`, 'success');
    return [];
  }

  /** Every segment takes `seconds` (nerfstudio's "seconds per transition"), from the first keyframe's time. */
  spaceEvenly(seconds: number): Issue[] {
    const { editor } = this;
    const doc = editor.doc;
    if (doc.keyframes.length < 2) return [{ path: 'secondsPerTransition', message: 'Add at least two keyframes first.' }];
    if (!Number.isFinite(seconds) || seconds <= 0) return [{ path: 'secondsPerTransition', message: 'Seconds per transition must be a positive number.' }];
    const next = spaceEvenly(doc, seconds);
    if (next === doc) return [{ path: 'secondsPerTransition', message: `${formatSeconds(seconds)} per transition would put the last keyframe beyond ${LIMITS.maxTime} s.` }];
    editor.history.apply(`Redistribute times (${formatSeconds(seconds)} per transition)`, () => next);
    editor.setStatus(`Keyframe times redistributed: ${formatSeconds(seconds)} per transition. Undo restores the previous times.`, 'success');
    return [];
  }

  /**
   * The keyframe whose ease-in is the arrival at the end of playback: the last one, or for a
   * loop the first (the loop ends at keyframe 0 again, analysis/timing.ts).
   */
  private arrivalKey(): Keyframe {
    const keys = this.editor.doc.keyframes;
    return loopClosing(keys, this.editor.doc.settings) === null ? keys[keys.length - 1]! : keys[0]!;
  }

  /** Whether the first keyframe eases out and the end is reached eased in (the global "Ease in/out"). */
  get endsEased(): boolean {
    const keys = this.editor.doc.keyframes;
    return keys.length >= 2 && (keys[0]!.easeOut ?? 0) > 0 && (this.arrivalKey().easeIn ?? 0) > 0;
  }

  /** "Ease in/out": eases the first keyframe out and the arrival at the end in (full strength), or removes both. */
  toggleEndEases(): void {
    const { editor } = this;
    const keys = editor.doc.keyframes;
    if (keys.length < 2) return editor.setStatus('Ease in/out needs at least two keyframes.', 'warning');
    const on = !this.endsEased;
    const [first, last] = [keys[0]!, this.arrivalKey()];
    const strength = on ? 1 : 0;
    const into = last === first ? `the loop's end (${this.label(first.id)} again)` : this.label(last.id);
    editor.history.apply(on ? 'Ease in/out' : 'No ease in/out', (d) => updateKeyframe(updateKeyframe(d, first.id, { easeOut: strength }), last.id, { easeIn: strength }));
    editor.setStatus(on ? `Playback eases out of ${this.label(first.id)} and into ${into}. Undo reverts it.` : 'Playback no longer eases at the start and end. Undo reverts it.', 'success');
  }

  /** Sets the max perceived speed (metric units per second), or removes the limit (null). */
  setMaxSpeed(speed: number | null): Issue[] {
    const { editor } = this;
    if (speed !== null && !(Number.isFinite(speed) && speed >= LIMITS.maxSpeedMin && speed <= LIMITS.maxSpeedMax)) {
      return [{ path: 'settings.timing.maxSpeed', message: `The max perceived speed must be from ${LIMITS.maxSpeedMin} to ${LIMITS.maxSpeedMax} metric units per second (or empty for no limit).` }];
    }
    if ((editor.doc.settings.timing.maxSpeed ?? null) === speed) return [];
    editor.history.apply(speed === null ? 'No speed limit' : 'Max perceived speed', (d) => updateSettings(d, { timing: { maxSpeed: speed } }));
    const warp = editor.warp;
    const longer = warp?.limit && warp.limit.extension > 0 ? ` The shot is ${formatSeconds(warp.limit.extension)} longer.` : '';
    editor.setStatus(speed === null ? 'Speed limit removed. Undo reverts it.' : `Max perceived speed ${speed} per second.${longer} Undo reverts it.`, 'success');
    return [];
  }
}
