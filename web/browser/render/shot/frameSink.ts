/** Where rendered frames go: a video encoder and muxer, or a ZIP of PNGs. */

/** Size and timing every sink is created for. */
export interface SinkSpec {
  width: number;
  height: number;
  fps: number;
  /** Frames that will be added. */
  frameCount: number;
}

export interface FrameSink {
  /**
   * Takes the next frame: RGBA pixels, top row first, the sink's size (copied before this
   * returns, so the caller may reuse the buffer), and its frame number in the document.
   * Resolves when the sink can take another frame (backpressure); rejects when it failed.
   */
  add(pixels: Uint8Array, frameNumber: number): Promise<void>;
  /** Finishes the file after the last frame. */
  finish(): Promise<Blob>;
  /** Stops and drops everything written so far; safe to call at any time, more than once. */
  cancel(): Promise<void>;
}
