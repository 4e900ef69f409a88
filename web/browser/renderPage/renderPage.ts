/**
 * The command-line renderer's page (`npm run render`, cli/render/main.ts; also the
 * render benchmark): the editor's renderer without the editor. It builds the
 * document's scene on its own THREE.Scene, samples the export frames with the
 * wasm core and runs the same pipeline as the Render video dialog
 * (FrameRenderer → sink → file), then hands the file over as a download.
 * Driven through `window.__optflowcamRender`, not through UI clicks.
 */
import * as THREE from 'three';
import { loadCore } from '../../headless/core/index';
import { scenePartsOf, type CameraDocument } from '../../headless/model/document';
import { errorMessage } from '../../headless/model/errors';
import { parseDocumentText } from '../../headless/model/parseText';
import { sampleExportFrames } from '../../headless/export/exportDocument';
import { sampleCount } from '../../headless/core/layout';
import { FrameRenderer } from '../render/frameRenderer';
import { SHOT_BACKGROUND } from '../render/renderer';
import { loadSampleScene } from '../render/sceneLoading/sampleScene';
import { openSceneFiles } from '../render/sceneLoading/openScene';
import type { OpenedScene } from '../render/sceneLoading/gltfScene';
import { CombinedScene } from '../render/scenes/combinedScene';
import type { SceneContent } from '../render/scenes/sceneContent';
import { buildEmptyStage } from '../render/sceneLoading/emptyStage';
import { downloadBlob } from '../ui/download';
import type { FrameSink } from '../render/shot/frameSink';
import { MakingOfOverlay } from '../render/shot/makingOfOverlay';
import type { RenderProgress } from '../../headless/renderOptions/progressMeter';
import { createSink } from '../render/shot/createSink';
import { renderFormat } from '../../headless/renderOptions/renderOptions';
import type { PageRenderInput, PageRenderResult, RenderPageApi } from '../../headless/renderOptions/renderPageApi';
import { renderShot } from '../render/shot/renderShot';
import { frameLook } from '../render/shot/createSink';
import { DEFAULT_LOOK } from '../../headless/renderOptions/renderLook';
import { shotSamples, type ShotSamples } from '../../headless/renderOptions/shotSamples';
import { samplePlaybackTimes } from '../../headless/export/exportDocument';

declare global {
  interface Window {
    __optflowcamRender?: RenderPageApi;
    /** Set by the driver (Playwright's exposeFunction) to follow the progress. */
    __optflowcamRenderProgress?: (progress: RenderProgress) => void;
  }
}

/** Takes frames and forgets them (the benchmark's render-only run). */
class DiscardSink implements FrameSink {
  async add(): Promise<void> {}
  async finish(): Promise<Blob> {
    return new Blob([]);
  }
  async cancel(): Promise<void> {}
}

/** Opens the scene file served at `served` (with the files it names). */
async function openServed(served: { base: string; paths: string[] }, renderer: FrameRenderer): Promise<OpenedScene> {
  const files = await Promise.all(
    served.paths.map(async (path) => {
      const response = await fetch(`${served.base}${path.split('/').map(encodeURIComponent).join('/')}`);
      if (!response.ok) throw new Error(`could not read ${path} (HTTP ${response.status})`);
      return { path, file: new File([await response.arrayBuffer()], path.split('/').pop()!) };
    }),
  );
  return openSceneFiles(files, renderer.webgl);
}

/** The document's scene with the files added to it (`--add`), each checked against a part the document names. */
async function sceneFor(doc: CameraDocument, input: PageRenderInput, renderer: FrameRenderer): Promise<SceneContent> {
  const base = await baseSceneFor(doc, input.scene, renderer);
  const wanted = scenePartsOf(doc.scene);
  if (wanted.length === 0) return base;
  const combined = new CombinedScene(base);
  try {
    for (const served of input.parts ?? []) {
      const opened = await openServed(served, renderer);
      const part = wanted.find((p) => p.sha256 === opened.sha256);
      if (!part || combined.has(opened.sha256)) {
        opened.content.dispose();
        throw new Error(`--add ${opened.name} is not one of the files added to the document's scene (${wanted.map((p) => `"${p.name}"`).join(', ')}): its SHA-256 differs`);
      }
      combined.add(opened.sha256, opened.content);
    }
  } catch (error) {
    combined.dispose();
    throw error;
  }
  return combined;
}

async function baseSceneFor(doc: CameraDocument, override: PageRenderInput['scene'], renderer: FrameRenderer): Promise<SceneContent> {
  if (override) return (await openServed(override, renderer)).content;
  const scene = doc.scene;
  if (scene.kind === 'sample') return loadSampleScene(scene.id, renderer.webgl);
  if (scene.kind === 'file') throw new Error(`the document was made for the scene file "${scene.name}"; pass it with --scene`);
  return buildEmptyStage();
}

async function render(input: PageRenderInput, core: Awaited<ReturnType<typeof loadCore>>): Promise<PageRenderResult> {
  const parsed = parseDocumentText(input.documentText);
  if (!parsed.ok) throw new Error(`not a valid camera document: ${parsed.reason}`);
  const doc = parsed.document;
  const frames = sampleExportFrames(doc, core);
  if (input.range.last > sampleCount(frames) - 1) throw new Error(`the document has frames 0–${sampleCount(frames) - 1}`);
  const renderer = new FrameRenderer();
  let content: SceneContent | null = null;
  const overlay = input.showPaths ? new MakingOfOverlay(frames, doc.keyframes, doc.settings.aspect) : null;
  try {
    content = await sceneFor(doc, input, renderer);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(SHOT_BACKGROUND);
    scene.add(content.root);
    const look = input.look ?? DEFAULT_LOOK;
    const times = input.times;
    const range = times ? { first: 0, last: times.length - 1 } : input.range;
    const request = { format: renderFormat(input.format), size: input.size, quality: input.quality, range, showPaths: input.showPaths, look };
    renderer.setSize(input.size.width, input.size.height, frameLook(request, doc.settings.aspect));
    const shot: ShotSamples = times
      ? { samples: samplePlaybackTimes(doc, core, Float64Array.from(times)), indices: (frame) => [frame] }
      : shotSamples(doc, core, frames, range, look);
    const mode = input.mode ?? 'download';
    const sink = mode === 'render-only' ? new DiscardSink() : await createSink(request, doc.settings.fps);
    const started = performance.now();
    const file = await renderShot({ renderer, stage: { scene, clip: content, overlay, settle: content.settle?.bind(content) }, shot, range, sink, onProgress: (p) => window.__optflowcamRenderProgress?.(p) });
    const seconds = (performance.now() - started) / 1000;
    if (mode === 'download') downloadBlob(input.fileName, file);
    return { frames: range.last - range.first + 1, bytes: file.size, seconds };
  } finally {
    overlay?.dispose();
    content?.dispose();
    renderer.dispose();
  }
}

const state = document.getElementById('state')!;
const ready = loadCore();
ready.then(
  () => (state.textContent = 'Ready.'),
  (error: unknown) => (state.textContent = `The wasm core did not load: ${errorMessage(error)}`),
);
window.__optflowcamRender = {
  ready: ready.then(() => undefined),
  render: async (input) => {
    const core = await ready;
    try {
      return await render(input, core);
    } catch (error) {
      // Playwright passes only the message across; make it the whole story.
      throw new Error(errorMessage(error));
    }
  },
};
