/**
 * The offscreen frame renderer: draws one frame of a shot at an exact output
 * size and reads its pixels back. The editor's "Render video" / "Render frame"
 * and the command-line renderer page all go through it.
 *
 * It owns a second WebGL canvas (an OffscreenCanvas where the browser has one)
 * with the editor's renderer settings (createRenderer: antialiasing,
 * scale-invariant log depth, sRGB output, ACES tone mapping), so the editor's
 * canvas, its size and its navigation view never change. Each frame uses the
 * sampled camera exactly (shotCamera.ts: eye, quaternion, vertical FOV, the
 * picture's aspect) with near/far chosen for that frame (clipPlanes.ts), the
 * same as the camera-view inset.
 *
 * Sizes on screen: glyph sizes, dots and star points are given in CSS pixels.
 * A frame counts REFERENCE_HEIGHT_PX CSS pixels from top to bottom whatever
 * its resolution (the pixel ratio is height / REFERENCE_HEIGHT_PX), so a
 * 4K video looks like the 720p one, only sharper.
 */
import * as THREE from 'three';
import type { ClipScene } from './clipPlanes';
import { updateClipPlanes } from './clipPlanes';
import { createRenderer } from './renderer';
import { applyPose, poseFromSample } from './shotCamera';

/** Height of every frame in CSS pixels (see the module comment). */
export const REFERENCE_HEIGHT_PX = 720;

/** Objects drawn only in the shot (the making-of paths and keyframes), updated for each frame's camera. */
export interface ShotOverlay {
  readonly object: THREE.Object3D;
  /** Per frame, before drawing: `widthPx`/`heightPx` are the frame's size in CSS pixels. */
  update(camera: THREE.PerspectiveCamera, widthPx: number, heightPx: number): void;
}

/** What a frame shows. */
export interface ShotStage {
  /** The scene, with its background. */
  scene: THREE.Scene;
  /** Scene facts for the near and far planes. */
  clip: ClipScene;
  /** Added to `scene` while a frame is drawn. */
  overlay?: ShotOverlay | null;
  /** Wraps every draw, e.g. to hide the editor's own overlays and gizmo, and restores them. */
  isolate?: (draw: () => void) => void;
}

/** Thrown when the renderer's WebGL context is gone (GPU reset, out of memory); the renderer is then unusable. */
export class ContextLostError extends Error {
  constructor() {
    super('The WebGL context used for rendering was lost (a GPU reset, or the graphics memory ran out). Try a smaller resolution.');
    this.name = 'ContextLostError';
  }
}

function makeCanvas(): HTMLCanvasElement | OffscreenCanvas {
  if (typeof OffscreenCanvas !== 'undefined') return new OffscreenCanvas(1, 1);
  return document.createElement('canvas');
}

/** Copies the bottom-up rows of `source` (what readPixels returns) top-down into `target`. */
function flipRows(source: Uint8Array, target: Uint8Array, width: number, height: number): void {
  const stride = 4 * width;
  for (let y = 0; y < height; y++) target.set(source.subarray((height - 1 - y) * stride, (height - y) * stride), y * stride);
}

export class FrameRenderer {
  readonly camera = new THREE.PerspectiveCamera(50, 16 / 9, 0.1, 1000);
  private readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  private readonly renderer: THREE.WebGLRenderer;
  private contextLost = false;
  private bottomUp = new Uint8Array(0);
  private size = { width: 0, height: 0 };

  /** Throws (as createRenderer) when the browser cannot create a WebGL context. */
  constructor() {
    this.canvas = makeCanvas();
    this.canvas.addEventListener('webglcontextlost', (event) => {
      event.preventDefault();
      this.contextLost = true;
    });
    this.renderer = createRenderer(this.canvas);
  }

  /** The three.js renderer (for loaders that ask what the GPU supports, e.g. KTX2 textures). */
  get webgl(): THREE.WebGLRenderer {
    return this.renderer;
  }

  get width(): number {
    return this.size.width;
  }

  get height(): number {
    return this.size.height;
  }

  /** True once the WebGL context is lost; create a new renderer then. */
  get lost(): boolean {
    return this.contextLost || this.renderer.getContext().isContextLost();
  }

  /** The largest width or height this WebGL implementation can draw, pixels. */
  maxDimension(): number {
    const gl = this.renderer.getContext();
    const viewport = gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array;
    return Math.min(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, viewport[0]!, viewport[1]!);
  }

  /** Sets the output size in pixels (whole numbers ≥ 1); throws a RangeError when WebGL cannot draw it. */
  setSize(width: number, height: number): void {
    if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) throw new RangeError(`the frame size must be whole pixels, got ${width}×${height}`);
    if (width === this.size.width && height === this.size.height) return;
    const max = this.maxDimension();
    if (width > max || height > max) throw new RangeError(`this browser's WebGL draws at most ${max}×${max} pixels; ${width}×${height} is too large`);
    const ratio = height / REFERENCE_HEIGHT_PX;
    this.renderer.setPixelRatio(ratio);
    // three.js sizes the drawing buffer as floor(css · ratio); the factor keeps that at exactly width × height.
    const slack = 1 + 1e-9;
    this.renderer.setSize((width / ratio) * slack, (height / ratio) * slack, false);
    const gl = this.renderer.getContext();
    if (gl.drawingBufferWidth !== width || gl.drawingBufferHeight !== height) {
      throw new RangeError(`WebGL could not allocate a ${width}×${height} picture (got ${gl.drawingBufferWidth}×${gl.drawingBufferHeight}); choose a smaller resolution`);
    }
    this.size = { width, height };
    this.bottomUp = new Uint8Array(4 * width * height);
  }

  /**
   * Draws sample `index` of `frames` (layout SAMPLE_STRIDE: the exporters' per-frame cameras)
   * and returns its pixels, RGBA, top row first, in `out` (allocated when absent or too small).
   * Throws ContextLostError when the context is gone.
   */
  render(stage: ShotStage, frames: Float64Array, index: number, out?: Uint8Array): Uint8Array {
    const { width, height } = this.size;
    if (width === 0) throw new Error('FrameRenderer.render: call setSize first');
    if (this.lost) throw new ContextLostError();
    const pose = poseFromSample(frames, index);
    applyPose(this.camera, pose, width / height);
    updateClipPlanes(this.camera, stage.clip, Math.max(pose.poiDistance, Number.MIN_VALUE));
    const overlay = stage.overlay ?? null;
    const draw = () => {
      if (overlay) {
        stage.scene.add(overlay.object);
        overlay.update(this.camera, width / this.renderer.getPixelRatio(), REFERENCE_HEIGHT_PX);
      }
      try {
        this.renderer.render(stage.scene, this.camera);
      } finally {
        if (overlay) stage.scene.remove(overlay.object);
      }
    };
    if (stage.isolate) stage.isolate(draw);
    else draw();
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, this.bottomUp);
    if (this.lost) throw new ContextLostError();
    const pixels = out && out.length >= this.bottomUp.length ? out : new Uint8Array(this.bottomUp.length);
    flipRows(this.bottomUp, pixels, width, height);
    return pixels;
  }

  /** Shrinks the drawing buffer to 1×1 (frees its memory) until the next setSize. */
  release(): void {
    this.renderer.setPixelRatio(1);
    this.renderer.setSize(1, 1, false);
    this.size = { width: 0, height: 0 };
    this.bottomUp = new Uint8Array(0);
  }

  /** Frees the WebGL context. */
  dispose(): void {
    this.renderer.dispose();
    this.renderer.forceContextLoss();
  }
}
