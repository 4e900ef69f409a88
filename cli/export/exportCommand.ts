/**
 * `npm run export -- <project.json> --format glb|gltf|csv|json|gsc|nerfstudio [--out file] [--fps N]
 * [--origin-shift] [--unit-scale N] [--render-height PX] [--force]`: the headless exporter.
 * `--format nerfstudio` writes nerfstudio's camera_path.json (web/export/nerfstudio.ts) for
 * `ns-render camera-path`; `--render-height` sets its render_height (default 1080). I/O is injected so the
 * command is testable; cli/main.ts wires Node's file system and the wasm core.
 *
 * Input is checked before any work: numbers are plain decimals (`0x10`, `1e`, `Infinity`
 * are refused) within the document's ranges (web/headless/model LIMITS for --fps); `--out` naming the
 * project file itself (after resolving paths and links) is refused unless `--force`; a project
 * file over LIMITS.maxDocumentBytes is refused without reading it. The output is written part
 * by part (never one giant string).
 *
 * Exit codes: 0 written; 1 I/O (cannot read the project, load the core or write the output);
 * 2 invalid input (bad arguments, invalid or oversized document, keyframes the core rejects,
 * a path with no valid camera somewhere, an export over MAX_EXPORT_FRAMES).
 */
import { errorMessage } from '../../web/headless/model/errors';
import { LIMITS } from '../../web/headless/model/schema';
import { readProject } from '../projectFile';
import { EXIT_INVALID, EXIT_IO, EXIT_OK, coreOrExplained, eachArg, parsedOrExplained, positiveNumber, UsageError, wholeNumber } from '../args';
import { EXPORT_FORMATS, exportDocument, type ExportFormat, type PathSampler } from '../../web/headless/export/exportDocument';
import { UNIT_SCALE_MAX, UNIT_SCALE_MIN } from '../../web/headless/export/gsc';

export { EXIT_INVALID, EXIT_IO, EXIT_OK } from '../args';

export interface CliIo {
  /** Size of the file in bytes (throws when it cannot be read). */
  fileSize(path: string): number;
  readText(path: string): string;
  /** Writes the parts in order; an existing file is replaced only once every part is written. Returns the bytes written. */
  writeFile(path: string, parts: Iterable<string | Uint8Array>): number;
  /** True when both paths name the same file (resolved, links followed). */
  samePath(a: string, b: string): boolean;
  loadCore(): PathSampler;
  out(line: string): void;
  err(line: string): void;
}

export const USAGE =
  'usage: npm run export -- <project.json> --format glb|gltf|csv|json|gsc|nerfstudio [--out file] [--fps N] [--origin-shift] [--unit-scale N] [--render-height PX] [--force]';

interface Args {
  input: string;
  format: ExportFormat;
  out?: string;
  fps?: number;
  originShift: boolean;
  unitScale?: number;
  renderHeight?: number;
  force: boolean;
}


export function parseArgs(argv: readonly string[]): Args {
  let input: string | undefined;
  let format: ExportFormat | undefined;
  let out: string | undefined;
  let fps: number | undefined;
  let unitScale: number | undefined;
  let renderHeight: number | undefined;
  let originShift = false;
  let force = false;
  eachArg(argv, (a, value) => {
    if (a === '--format') {
      const f = value();
      if (!(EXPORT_FORMATS as readonly string[]).includes(f)) throw new UsageError(`--format must be one of ${EXPORT_FORMATS.join(', ')}; got "${f}"`);
      format = f as ExportFormat;
    } else if (a === '--out') out = value();
    else if (a === '--fps') fps = positiveNumber('--fps', value(), LIMITS.fpsMin, LIMITS.fpsMax);
    else if (a === '--unit-scale') unitScale = positiveNumber('--unit-scale', value(), UNIT_SCALE_MIN, UNIT_SCALE_MAX);
    else if (a === '--render-height') {
      renderHeight = wholeNumber('--render-height', value(), 2);
      if (renderHeight > 16384) throw new UsageError(`--render-height is at most 16384 pixels, got ${renderHeight}`);
    }
    else if (a === '--origin-shift') originShift = true;
    else if (a === '--force') force = true;
    else if (a.startsWith('--')) throw new UsageError(`unknown option ${a}`);
    else if (input === undefined) input = a;
    else throw new UsageError(`unexpected argument "${a}" (one project file only)`);
  });
  if (input === undefined) throw new UsageError('missing <project.json>');
  if (format === undefined) throw new UsageError('missing --format');
  if (renderHeight !== undefined && format !== 'nerfstudio') throw new UsageError('--render-height is for --format nerfstudio');
  return { input, format, out, fps, originShift, unitScale, renderHeight, force };
}

function defaultOutput(input: string, format: ExportFormat): string {
  const suffix = format === 'json' ? 'baked.json' : format === 'nerfstudio' ? 'camera_path.json' : format;
  return input.replace(/\.json$/i, '') + `.${suffix}`;
}

export function runExport(argv: readonly string[], io: CliIo): number {
  const args = parsedOrExplained(() => parseArgs(argv), USAGE, io.err);
  if (!args) return EXIT_INVALID;
  const out = args.out ?? defaultOutput(args.input, args.format);
  if (!args.force && io.samePath(args.input, out)) {
    io.err(`error: --out ${out} is the project file itself; the export would replace it. Choose another --out (or add --force to overwrite the project).`);
    return EXIT_INVALID;
  }
  const project = readProject(args.input, io);
  if (!project.ok) {
    for (const line of project.lines) io.err(line);
    return project.unreadable ? EXIT_IO : EXIT_INVALID;
  }
  const core = coreOrExplained(io.loadCore, io.err);
  if (!core) return EXIT_IO;
  let result;
  try {
    result = exportDocument(project.document, core, args.format, {
      fps: args.fps, originShift: args.originShift, gsc: args.unitScale === undefined ? undefined : { unitScale: args.unitScale }, renderHeight: args.renderHeight,
    });
  } catch (e) {
    io.err(`error: cannot export ${args.input}: ${errorMessage(e)}`);
    return EXIT_INVALID;
  }
  for (const w of result.warnings) io.err(`warning: ${w}`);
  let bytes: number;
  try {
    bytes = io.writeFile(out, result.parts());
  } catch (e) {
    io.err(`error: cannot write ${out}: ${errorMessage(e)}`);
    return EXIT_IO;
  }
  const seconds = (result.frames - 1) / result.fps;
  io.out(`wrote ${out}: ${args.format}, ${result.frames} frames at ${result.fps} fps (${seconds.toFixed(3)} s), ${bytes} bytes${result.warnings.length ? `, ${result.warnings.length} warning(s)` : ''}`);
  return EXIT_OK;
}
