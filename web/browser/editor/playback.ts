/**
 * Real-time playback with requestAnimationFrame: the playhead advances by the
 * wall-clock time between frames over [first, last] keyframe time, looping or
 * stopping at the end. Frame stepping is fps-exact (web/headless/model/time).
 */

import { stepFrame } from '../../headless/model/time';
import type { Editor } from './editor';

/** The longest wall-clock step of one frame (a stalled tab resumes where it was, not 10 s later). */
const MAX_FRAME_STEP_MS = 250;

export class Playback {
  private frame = 0;
  private last = 0;

  constructor(private readonly editor: Editor, private readonly onFrame: () => void) {}

  get canPlay(): boolean {
    const [t0, t1] = this.editor.playbackRange;
    return this.editor.samples !== null && t1 > t0;
  }

  toggle(): void {
    if (this.editor.state.playing) this.pause();
    else this.play();
  }

  play(): void {
    if (!this.canPlay || this.editor.state.playing) return;
    const [t0, t1] = this.editor.playbackRange;
    const start = this.editor.state.playhead >= t1 - 1e-9 || this.editor.state.playhead < t0 ? t0 : this.editor.state.playhead;
    this.editor.setState({ playing: true, playhead: start });
    this.last = performance.now();
    this.frame = requestAnimationFrame(this.tick);
  }

  pause(): void {
    cancelAnimationFrame(this.frame);
    if (this.editor.state.playing) this.editor.setState({ playing: false });
  }

  /** Moves the playhead by whole frames at the document's fps, within [0, last key]. */
  step(frames: number): void {
    this.pause();
    const [, t1] = this.editor.playbackRange;
    const { fps } = this.editor.doc.settings;
    this.editor.setState({ playhead: stepFrame(this.editor.state.playhead, fps, frames, [0, Math.max(t1, 0)]) });
    this.onFrame();
  }

  private readonly tick = (now: number): void => {
    const { editor } = this;
    if (!editor.state.playing) return;
    const [t0, t1] = editor.playbackRange;
    if (!(t1 > t0)) return this.pause();
    // A frame's timestamp is when the frame began, which can precede play(): never step back.
    let t = editor.state.playhead + Math.min(Math.max(now - this.last, 0), MAX_FRAME_STEP_MS) / 1000;
    this.last = Math.max(now, this.last);
    if (t >= t1) {
      if (editor.prefs.loop) {
        t = t0 + ((t - t0) % (t1 - t0));
      } else {
        editor.setState({ playhead: t1, playing: false });
        this.onFrame();
        return;
      }
    }
    editor.setState({ playhead: t });
    this.onFrame();
    this.frame = requestAnimationFrame(this.tick);
  };
}
