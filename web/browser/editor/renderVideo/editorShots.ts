/**
 * Rendering the editor's shot: the document's export frames drawn from the
 * viewport's own scene (with the editing overlays and gizmo hidden during each
 * frame, as the camera-view inset does) by one FrameRenderer, created on first
 * use and kept for the next render (again after a lost context).
 */
import type { CameraDocument } from '../../../headless/model/document';
import { sampleExportFrames } from '../../../headless/export/exportDocument';
import { FrameRenderer, type ShotStage } from '../../render/frameRenderer';
import { errorMessage } from '../../../headless/model/errors';
import type { Editor } from '../editor';
import type { Viewport } from '../viewport/viewport';
import { MakingOfOverlay } from '../../render/shot/makingOfOverlay';
import { PngEncoder } from '../../render/shot/pngZipSink';
import type { RenderRequest } from '../../../headless/renderOptions/renderRequest';
import { createSink, frameLook } from '../../render/shot/createSink';
import { renderShot } from '../../render/shot/renderShot';
import type { RenderProgress } from '../../../headless/renderOptions/progressMeter';
import { shotSamples } from '../../../headless/renderOptions/shotSamples';
import type { SafeFrame } from '../viewport/safeFrame';

/** A shot ready to draw: the frames and the stage; `dispose` frees the overlay. */
export interface PreparedShot {
  frames: Float64Array;
  stage: ShotStage;
  dispose(): void;
}

/** The stage for `frames` of `doc`, drawing `viewport`'s scene; with the making-of overlay when `showPaths`. */
export function viewportStage(viewport: Viewport, doc: CameraDocument, frames: Float64Array, showPaths: boolean): PreparedShot {
  const content = viewport.content;
  if (!content) throw new Error('there is no scene to render');
  const overlay = showPaths ? new MakingOfOverlay(frames, doc.keyframes, doc.settings.aspect) : null;
  return {
    frames,
    stage: { scene: viewport.scene, clip: content, overlay, isolate: (draw) => viewport.withoutEditingOverlays(draw), settle: content.settle?.bind(content) },
    dispose: () => overlay?.dispose(),
  };
}

export class EditorShots {
  private renderer: FrameRenderer | null = null;
  /** The last render started; the next one waits for it (they share the frame renderer). */
  private queue: Promise<unknown> = Promise.resolve();

  constructor(
    private readonly editor: Editor,
    private readonly viewport: Viewport,
  ) {}

  /** The frame renderer (created on first use, and anew after a lost context). */
  frameRenderer(): FrameRenderer {
    if (this.renderer?.lost) {
      this.renderer.dispose();
      this.renderer = null;
    }
    if (!this.renderer) {
      try {
        this.renderer = new FrameRenderer();
      } catch (error) {
        throw new Error(`the browser could not create a WebGL context for rendering (${errorMessage(error)})`);
      }
    }
    return this.renderer;
  }

  /** Shows the render's picture as a safe frame in the camera view (null: none; undefined: the document's render settings). */
  showSafeFrame(frame: SafeFrame | null | undefined): void {
    this.viewport.setSafeFrameOverride(frame);
  }

  /** Every export frame of `doc`. */
  frames(doc: CameraDocument): Float64Array {
    if (!this.editor.core) throw new Error('the interpolation core did not load');
    return sampleExportFrames(doc, this.editor.core);
  }

  /** Runs `job` after the renders before it have ended (a cancelled one winds down first). */
  private exclusive<T>(job: () => Promise<T>): Promise<T> {
    const run = this.queue.then(job, job);
    this.queue = run.catch(() => undefined);
    return run;
  }

  /** Renders `request` of `doc` (a snapshot: later edits do not change it) into a file. */
  render(doc: CameraDocument, request: RenderRequest, signal: AbortSignal, onProgress: (p: RenderProgress) => void): Promise<Blob> {
    return this.exclusive(() => this.renderNow(doc, request, signal, onProgress));
  }

  private async renderNow(doc: CameraDocument, request: RenderRequest, signal: AbortSignal, onProgress: (p: RenderProgress) => void): Promise<Blob> {
    const renderer = this.frameRenderer();
    renderer.setSize(request.size.width, request.size.height, frameLook(request, doc.settings.aspect));
    const shot = viewportStage(this.viewport, doc, this.frames(doc), request.showPaths);
    try {
      const sink = await createSink(request, doc.settings.fps);
      const samples = shotSamples(doc, this.editor.core!, shot.frames, request.range, request.look);
      return await renderShot({ renderer, stage: shot.stage, shot: samples, range: request.range, sink, signal, onProgress });
    } finally {
      shot.dispose();
      renderer.release();
    }
  }

  /** Frame `frame` of `doc` as a PNG at `request`'s size and overlays. */
  renderStill(doc: CameraDocument, request: RenderRequest, frame: number): Promise<Blob> {
    return this.exclusive(() => this.renderStillNow(doc, request, frame));
  }

  private async renderStillNow(doc: CameraDocument, request: RenderRequest, frame: number): Promise<Blob> {
    const renderer = this.frameRenderer();
    renderer.setSize(request.size.width, request.size.height, frameLook(request, doc.settings.aspect));
    const shot = viewportStage(this.viewport, doc, this.frames(doc), request.showPaths);
    try {
      const samples = shotSamples(doc, this.editor.core!, shot.frames, { first: frame, last: frame }, request.look);
      const indices = samples.indices(frame);
      await renderer.prepare(shot.stage, samples.samples, indices[0]!);
      const pixels = renderer.render(shot.stage, samples.samples, indices);
      return await new PngEncoder(request.size.width, request.size.height).encode(pixels);
    } finally {
      shot.dispose();
      renderer.release();
    }
  }
}
