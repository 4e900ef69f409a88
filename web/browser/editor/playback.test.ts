/**
 * Playback's clock: the playhead only moves forward, even when the first
 * animation frame's timestamp is earlier than the moment Play was pressed
 * (requestAnimationFrame passes the frame's start time, which may precede it).
 */
import { afterEach, describe, expect, it, vi } from 'vitest';
import type { Editor } from './editor';
import { Playback } from './playback';

interface FakeState { playhead: number; playing: boolean }

/** The part of the Editor that Playback reads and writes, over a path from 0 s to 10 s. */
function fakeEditor(state: FakeState): Editor {
  return {
    playbackRange: [0, 10],
    samples: new Float64Array(1),
    state,
    prefs: { loop: true },
    doc: { settings: { fps: 30 } },
    setState: (patch: Partial<FakeState>) => Object.assign(state, patch),
  } as unknown as Editor;
}

describe('Playback', () => {
  afterEach(() => vi.unstubAllGlobals());

  it('never moves the playhead backwards when a frame is stamped before Play was pressed', () => {
    const frames: FrameRequestCallback[] = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
    vi.stubGlobal('cancelAnimationFrame', () => {});
    vi.spyOn(performance, 'now').mockReturnValue(1000);
    const state: FakeState = { playhead: 0, playing: false };
    const playback = new Playback(fakeEditor(state), () => {});
    playback.play();
    // The first frame began 12 ms before play() read the clock.
    frames.shift()!(988);
    expect(state.playhead, 'playhead after a frame stamped 12 ms before Play').toBe(0);
    frames.shift()!(1100);
    expect(state.playhead, 'playhead 100 ms after Play').toBeCloseTo(0.1, 12);
  });
});
