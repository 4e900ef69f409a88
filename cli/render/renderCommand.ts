/**
 * `npm run render -- <project.json> …`: renders the camera path to a video or
 * a PNG sequence with the editor's own renderer, in headless Chromium
 * (cli/renderBrowser.ts drives it). Everything that can be checked without a
 * browser is checked first, so a bad call fails fast.
 *
 * Exit codes: 0 written; 1 I/O or browser failure (cannot read the project or
 * the scene, write the output, start the browser, or the browser cannot
 * encode); 2 invalid project or options.
 */
import { errorMessage } from '../../web/headless/model/errors';
import { readProject } from '../projectFile';
import { sampleExportFrames, type PathSampler } from '../../web/headless/export/exportDocument';
import { sampleCount } from '../../web/headless/core/layout';
import { formatSize } from '../../web/headless/renderOptions/renderOptions';
import { describeProgress, formatDuration, type RenderProgress } from '../../web/headless/renderOptions/progressMeter';
import type { PageRenderInput } from '../../web/headless/renderOptions/renderPageApi';
import { describeLook } from '../../web/headless/renderOptions/renderLook';
import { parseRenderArgs, RENDER_USAGE, RenderUsageError, resolveRender } from './renderArgs';

export const EXIT_OK = 0;
export const EXIT_FAILURE = 1;
export const EXIT_INVALID = 2;

/** A render handed to the browser: the page's input, without the scene URL (the driver serves the file). */
export interface BrowserJob extends Omit<PageRenderInput, 'scene' | 'parts'> {
  /** Path of the glTF file to use as the scene, if any. */
  scenePath: string | null;
  /** Paths of the files added to the scene (`--add`), checked against the document's parts by the page. */
  partPaths: string[];
  /** Where the finished file goes (written whole, or not at all). */
  out: string;
}

export interface RenderIo {
  /** Size of a file in bytes, without reading it (the project's is checked first). */
  fileSize(path: string): number;
  readText(path: string): string;
  /** Throws when `path` cannot be read (a scene file). */
  checkReadable(path: string): void;
  /** Throws when a file cannot be created at `path`. */
  checkWritable(path: string): void;
  loadCore(): PathSampler;
  /** Runs the job in the browser; resolves with the file's size in bytes. */
  render(job: BrowserJob, progress: (p: RenderProgress) => void): Promise<number>;
  out(line: string): void;
  err(line: string): void;
  /** Shows `text` as the one progress line (rewritten in place on a terminal); `fraction` of the frames done, or null; '' clears it. */
  progress(text: string, fraction: number | null): void;
}

function usage(io: RenderIo, message: string): number {
  io.err(`error: ${message}`);
  io.err(RENDER_USAGE);
  return EXIT_INVALID;
}

export async function runRender(argv: readonly string[], io: RenderIo): Promise<number> {
  let args;
  try {
    args = parseRenderArgs(argv);
  } catch (e) {
    if (e instanceof RenderUsageError) return usage(io, e.message);
    throw e;
  }
  const project = readProject(args.input, io);
  if (!project.ok) {
    for (const line of project.lines) io.err(line);
    return project.unreadable ? EXIT_FAILURE : EXIT_INVALID;
  }
  const { text, document: doc } = project;
  let core: PathSampler;
  try {
    core = io.loadCore();
  } catch (e) {
    io.err(`error: cannot load the wasm core (build it with "node scripts/build-core.mjs"): ${errorMessage(e)}`);
    return EXIT_FAILURE;
  }
  let frameCount: number;
  try {
    frameCount = sampleCount(sampleExportFrames(doc, core));
  } catch (e) {
    io.err(`error: cannot render ${args.input}: ${errorMessage(e)}`);
    return EXIT_INVALID;
  }
  let resolved;
  try {
    resolved = resolveRender(args, doc, frameCount);
  } catch (e) {
    if (e instanceof RenderUsageError) return usage(io, e.message);
    throw e;
  }
  for (const w of resolved.warnings) io.err(`warning: ${w}`);
  for (const path of [...(args.scene === undefined ? [] : [args.scene]), ...args.add]) {
    try {
      io.checkReadable(path);
    } catch (e) {
      io.err(`error: cannot read the scene ${path}: ${errorMessage(e)}`);
      return EXIT_FAILURE;
    }
  }
  try {
    io.checkWritable(resolved.out);
  } catch (e) {
    io.err(`error: cannot write ${resolved.out}: ${errorMessage(e)}`);
    return EXIT_FAILURE;
  }
  const { format, size, range, out, look } = resolved;
  const frames = range.last - range.first + 1;
  const what = [`${format.label} ${formatSize(size)}`, ...describeLook(look), `frames ${range.first}–${range.last} of 0–${frameCount - 1}`].join(', ');
  io.progress(`rendering ${out}: ${what}…`, null);
  const started = Date.now();
  let bytes: number;
  try {
    bytes = await io.render(
      {
        documentText: text, format: format.id, size, quality: args.quality, range, showPaths: args.showPaths, look,
        fileName: out.split(/[\\/]/).pop()!, scenePath: args.scene ?? null, partPaths: args.add, out,
      },
      (p) => io.progress(`rendering ${out}: ${describeProgress(p)}`, p.done / p.total),
    );
  } catch (e) {
    io.progress('', null);
    io.err(`error: the render failed: ${errorMessage(e)}`);
    return EXIT_FAILURE;
  }
  const seconds = (Date.now() - started) / 1000;
  io.progress('', null);
  io.out(`wrote ${out}: ${what}, ${frames} frames at ${doc.settings.fps} fps (${(frames / doc.settings.fps).toFixed(2)} s), ${(bytes / 1e6).toFixed(2)} MB in ${formatDuration(seconds)}`);
  return EXIT_OK;
}
