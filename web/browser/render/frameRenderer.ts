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
 * Looks (`FrameLook`, set with setSize): a picture at another aspect than the
 * document's keeps its vertical or horizontal FOV; a transparent background
 * clears to alpha 0 instead of drawing the scene's background (its objects stay
 * opaque); supersampling draws at k× the size; motion blur draws several
 * sub-frame cameras; 360° draws a cube at the eye (equirectPass.ts). Whenever a
 * frame is more than one plain draw, the draws are averaged in linear light
 * (linearAccumulator.ts) into the output pixels.
 *
 * Sizes on screen: glyph sizes, dots and star points are given in CSS pixels.
 * A frame counts REFERENCE_HEIGHT_PX CSS pixels from top to bottom whatever
 * its resolution (the pixel ratio is height / REFERENCE_HEIGHT_PX), so a
 * 4K video looks like the 720p one, only sharper.
 */
import * as THREE from 'three';
import { keptVerticalFov } from '../../headless/renderOptions/renderLook';
import type { ClipScene } from './clipPlanes';
import { updateClipPlanes } from './clipPlanes';
import { cubeFaceSize, EquirectPass } from './equirectPass';
import { LinearAccumulator } from './linearAccumulator';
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
  /** Resolves when the scene's asynchronous parts (a splat sort) are final for this renderer and camera (SceneContent.settle). */
  settle?: (renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera) => Promise<void>;
}

/** How frames are drawn beyond their size (web/app/renderVideo/renderLook.ts says what each means). */
export interface FrameLook {
  /** The document's output aspect (width / height), which its FOVs are for. */
  docAspect: number;
  aspectKeep: 'vertical' | 'horizontal';
  transparent: boolean;
  /** Draw at this many times the size in each direction and filter down (1, 2, 4). */
  supersample: number;
  projection: 'perspective' | 'equirect';
}

/** The plain look: the document's vertical FOV, its background, one draw per frame. */
export const PLAIN_LOOK: Readonly<FrameLook> = Object.freeze({ docAspect: 16 / 9, aspectKeep: 'vertical', transparent: false, supersample: 1, projection: 'perspective' });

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

/** Sets every alpha byte to 255 (an opaque render's pixels, whatever the canvas's alpha held). */
function opaque(pixels: Uint8Array): void {
  for (let i = 3; i < pixels.length; i += 4) pixels[i] = 255;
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
  private look: FrameLook = PLAIN_LOOK;
  private accumulator: LinearAccumulator | null = null;
  private equirect: EquirectPass | null = null;

  /** Throws (as createRenderer) when the browser cannot create a WebGL context. */
  constructor() {
    this.canvas = makeCanvas();
    this.canvas.addEventListener('webglcontextlost', (event) => {
      event.preventDefault();
      this.contextLost = true;
    });
    this.renderer = createRenderer(this.canvas, { alpha: true });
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

  /**
   * Sets the output size in pixels (whole numbers ≥ 1) and the look; throws a RangeError when
   * WebGL cannot draw it (supersampling draws `supersample` times the size).
   */
  setSize(width: number, height: number, look: FrameLook = PLAIN_LOOK): void {
    if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1) throw new RangeError(`the frame size must be whole pixels, got ${width}×${height}`);
    const k = look.supersample;
    if (![1, 2, 4].includes(k)) throw new RangeError(`supersampling must be 1, 2 or 4, got ${k}`);
    const [drawWidth, drawHeight] = [width * k, height * k];
    const max = this.maxDimension();
    if (drawWidth > max || drawHeight > max) {
      const what = k > 1 ? `${width}×${height} at ${k}× supersampling (${drawWidth}×${drawHeight})` : `${width}×${height}`;
      throw new RangeError(`this browser's WebGL draws at most ${max}×${max} pixels; ${what} is too large`);
    }
    this.setDrawingSize(drawWidth, drawHeight);
    const faceSize = look.projection === 'equirect' ? cubeFaceSize(drawWidth) : 0;
    if (faceSize > max) throw new RangeError(`this browser's WebGL draws at most ${max}×${max} pixels; a 360° picture ${drawWidth} px wide needs cube faces of ${faceSize} px`);
    if (this.equirect?.faceSize !== faceSize) {
      this.equirect?.dispose();
      this.equirect = faceSize > 0 ? new EquirectPass(faceSize) : null;
    }
    this.size = { width, height };
    this.look = { ...look };
    this.accumulator = null;
  }

  private setDrawingSize(width: number, height: number): void {
    const gl = this.renderer.getContext();
    if (gl.drawingBufferWidth === width && gl.drawingBufferHeight === height && this.bottomUp.length === 4 * width * height) return;
    const ratio = height / REFERENCE_HEIGHT_PX;
    this.renderer.setPixelRatio(ratio);
    // three.js sizes the drawing buffer as floor(css · ratio); the factor keeps that at exactly width × height.
    const slack = 1 + 1e-9;
    this.renderer.setSize((width / ratio) * slack, (height / ratio) * slack, false);
    if (gl.drawingBufferWidth !== width || gl.drawingBufferHeight !== height) {
      throw new RangeError(`WebGL could not allocate a ${width}×${height} picture (got ${gl.drawingBufferWidth}×${gl.drawingBufferHeight}); choose a smaller resolution`);
    }
    this.bottomUp = new Uint8Array(4 * width * height);
  }

  /** True when every frame is one draw read back as it is (no averaging, no alpha). */
  private get plain(): boolean {
    const { supersample, transparent } = this.look;
    return supersample === 1 && !transparent;
  }

  /**
   * Draws the frame made of the samples `indices` of `samples` (layout SAMPLE_STRIDE: the
   * exporters' per-frame cameras; several indices are the sub-frames of motion blur, averaged
   * in linear light; a number is one sample) and returns its pixels, RGBA, top row first, in
   * `out` (allocated when absent or too small). Throws ContextLostError when the context is gone.
   */
  render(stage: ShotStage, samples: Float64Array, indices: number | readonly number[], out?: Uint8Array): Uint8Array {
    const { width, height } = this.size;
    if (width === 0) throw new Error('FrameRenderer.render: call setSize first');
    if (this.lost) throw new ContextLostError();
    const list = typeof indices === 'number' ? [indices] : indices;
    if (list.length === 0) throw new RangeError('FrameRenderer.render: no sample to draw');
    const pixels = out && out.length >= 4 * width * height ? out : new Uint8Array(4 * width * height);
    if (this.plain && list.length === 1) {
      this.draw(stage, samples, list[0]!);
      flipRows(this.bottomUp, pixels, width, height);
      return pixels;
    }
    const k = this.look.supersample;
    this.accumulator ??= new LinearAccumulator(width, height);
    this.accumulator.clear();
    for (const index of list) {
      this.draw(stage, samples, index);
      this.accumulator.add(this.bottomUp, k);
    }
    return this.accumulator.resolve(pixels, this.look.transparent);
  }

  /** Draws one sample at the drawing size and reads it back into `bottomUp`. */
  private draw(stage: ShotStage, samples: Float64Array, index: number): void {
    const { supersample: k, transparent } = this.look;
    const { pose, planes, drawWidth, drawHeight } = this.poseCamera(stage, samples, index);
    const overlay = stage.overlay ?? null;
    const scene = stage.scene;
    const background = scene.background;
    const draw = () => {
      if (overlay) {
        scene.add(overlay.object);
        overlay.update(this.camera, drawWidth / this.renderer.getPixelRatio(), REFERENCE_HEIGHT_PX);
      }
      if (transparent) {
        scene.background = null;
        this.renderer.setClearColor(0x000000, 0);
      }
      try {
        if (this.equirect) this.equirect.render(this.renderer, scene, pose.eye, pose.quaternion, planes.near, planes.far);
        else this.renderer.render(scene, this.camera);
      } finally {
        scene.background = background;
        if (overlay) scene.remove(overlay.object);
      }
    };
    if (stage.isolate) stage.isolate(draw);
    else draw();
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, drawWidth, drawHeight, gl.RGBA, gl.UNSIGNED_BYTE, this.bottomUp);
    if (this.lost) throw new ContextLostError();
    if (!transparent && k === 1) opaque(this.bottomUp);
  }

  /**
   * Waits until what frame `index` shows is final — the stage's `settle` (a splat sort for exactly
   * this frame's camera) — so that `render` right after it never draws the previous frame's
   * sort. Free for stages without asynchronous parts. Call it before each `render`.
   */
  async prepare(stage: ShotStage, frames: Float64Array, index: number): Promise<void> {
    if (!stage.settle) return;
    if (this.size.width === 0) throw new Error('FrameRenderer.prepare: call setSize first');
    this.poseCamera(stage, frames, index);
    await stage.settle(this.renderer, stage.scene, this.camera);
  }

  /** Sets the camera to sample `index`'s pose at the drawing size and look (kept FOV), with that sample's near and far planes. */
  private poseCamera(stage: ShotStage, samples: Float64Array, index: number) {
    const { supersample: k, docAspect, aspectKeep } = this.look;
    const [drawWidth, drawHeight] = [this.size.width * k, this.size.height * k];
    const pose = poseFromSample(samples, index);
    const aspect = drawWidth / drawHeight;
    applyPose(this.camera, pose, aspect);
    this.camera.fov = THREE.MathUtils.radToDeg(keptVerticalFov(pose.vfovRad, docAspect, aspect, aspectKeep));
    this.camera.updateProjectionMatrix();
    const planes = updateClipPlanes(this.camera, stage.clip, Math.max(pose.poiDistance, Number.MIN_VALUE));
    this.camera.updateMatrixWorld();
    return { pose, planes, drawWidth, drawHeight };
  }

  /** Shrinks the drawing buffer to 1×1 (frees its memory) until the next setSize. */
  release(): void {
    this.renderer.setPixelRatio(1);
    this.renderer.setSize(1, 1, false);
    this.size = { width: 0, height: 0 };
    this.bottomUp = new Uint8Array(0);
    this.accumulator = null;
    this.equirect?.dispose();
    this.equirect = null;
  }

  /** Frees the WebGL context. */
  dispose(): void {
    this.equirect?.dispose();
    this.renderer.dispose();
    this.renderer.forceContextLoss();
  }
}
