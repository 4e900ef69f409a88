/**
 * The contract between `npm run render` (cli/renderBrowser.ts, the render benchmark) and the
 * page it drives in headless Chromium (web/browser/renderPage/): what a render asks for, what
 * it answers, and the page's `window.__optflowcamRender`.
 */
import type { FrameRange, FrameSize, QualityId, RenderFormatId } from './renderOptions';
import type { RenderLook } from './renderLook';

export interface PageRenderInput {
  /** The project file's text (parsed, migrated and validated here as everywhere: parseDocumentText). */
  documentText: string;
  format: RenderFormatId;
  size: FrameSize;
  quality: QualityId;
  range: FrameRange;
  showPaths: boolean;
  /** Kept FOV, background, supersampling, motion blur, projection; default the plain look. */
  look?: RenderLook;
  /**
   * Stills at these playback times (seconds) instead of the document's frames: one PNG each,
   * numbered from 0 in the ZIP (format png-zip; motion blur does not apply).
   */
  times?: number[];
  /**
   * The glTF scene to use instead of the document's: the scene file and the files it names
   * (a .gltf's buffers and images), paths relative to the scene's folder, each fetched from `base` + path.
   */
  scene: { base: string; paths: string[] } | null;
  /**
   * The files added to the document's scene (`scene.parts`, `--add`), each like `scene`; the
   * page opens them and checks each against the SHA-256 of a part the document names.
   */
  parts?: { base: string; paths: string[] }[];
  /** Name of the download. */
  fileName: string;
  /**
   * `download` (default): the file is downloaded. For the benchmark: `encode` makes the file
   * and drops it; `render-only` renders and reads back every frame and writes nothing.
   */
  mode?: 'download' | 'encode' | 'render-only';
}

export interface PageRenderResult {
  frames: number;
  bytes: number;
  seconds: number;
}

export interface RenderPageApi {
  ready: Promise<void>;
  render(input: PageRenderInput): Promise<PageRenderResult>;
}
