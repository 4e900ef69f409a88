/**
 * `npm run export -- <project.json> --format glb|gltf|csv|json|gsc [--out file] [--fps N]
 * [--origin-shift] [--unit-scale N]`: the headless exporter. I/O is injected so the command
 * is testable; cli/main.ts wires Node's file system and the wasm core.
 *
 * Exit codes: 0 written; 1 I/O (cannot read the project, load the core or write the output);
 * 2 invalid input (bad arguments, invalid document, keyframes the core rejects).
 */
import { errorMessage } from '../web/model/errors';
import { readProject } from './projectFile';
import { EXPORT_FORMATS, exportDocument, type ExportFormat, type PathSampler } from '../web/export/exportDocument';

export const EXIT_OK = 0;
export const EXIT_IO = 1;
export const EXIT_INVALID = 2;

export interface CliIo {
  readText(path: string): string;
  writeFile(path: string, content: string | Uint8Array): void;
  loadCore(): PathSampler;
  out(line: string): void;
  err(line: string): void;
}

export const USAGE =
  'usage: npm run export -- <project.json> --format glb|gltf|csv|json|gsc [--out file] [--fps N] [--origin-shift] [--unit-scale N]';

interface Args {
  input: string;
  format: ExportFormat;
  out?: string;
  fps?: number;
  originShift: boolean;
  unitScale?: number;
}

class UsageError extends Error {}

function positiveNumber(flag: string, raw: string | undefined): number {
  const n = Number(raw);
  if (raw === undefined || raw.trim() === '' || !Number.isFinite(n) || n <= 0) throw new UsageError(`${flag} needs a positive number, got "${raw ?? ''}"`);
  return n;
}

export function parseArgs(argv: readonly string[]): Args {
  let input: string | undefined;
  let format: ExportFormat | undefined;
  let out: string | undefined;
  let fps: number | undefined;
  let unitScale: number | undefined;
  let originShift = false;
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    const value = () => {
      const v = argv[++i];
      if (v === undefined) throw new UsageError(`${a} needs a value`);
      return v;
    };
    if (a === '--format') {
      const f = value();
      if (!(EXPORT_FORMATS as readonly string[]).includes(f)) throw new UsageError(`--format must be one of ${EXPORT_FORMATS.join(', ')}; got "${f}"`);
      format = f as ExportFormat;
    } else if (a === '--out') out = value();
    else if (a === '--fps') fps = positiveNumber('--fps', value());
    else if (a === '--unit-scale') unitScale = positiveNumber('--unit-scale', value());
    else if (a === '--origin-shift') originShift = true;
    else if (a.startsWith('--')) throw new UsageError(`unknown option ${a}`);
    else if (input === undefined) input = a;
    else throw new UsageError(`unexpected argument "${a}" (one project file only)`);
  }
  if (input === undefined) throw new UsageError('missing <project.json>');
  if (format === undefined) throw new UsageError('missing --format');
  return { input, format, out, fps, originShift, unitScale };
}

function defaultOutput(input: string, format: ExportFormat): string {
  return input.replace(/\.json$/i, '') + `.${format === 'json' ? 'baked.json' : format}`;
}

export function runExport(argv: readonly string[], io: CliIo): number {
  let args: Args;
  try {
    args = parseArgs(argv);
  } catch (e) {
    if (!(e instanceof UsageError)) throw e;
    io.err(`error: ${e.message}`);
    io.err(USAGE);
    return EXIT_INVALID;
  }
  const project = readProject(args.input, io.readText);
  if (!project.ok) {
    for (const line of project.lines) io.err(line);
    return project.unreadable ? EXIT_IO : EXIT_INVALID;
  }
  let core: PathSampler;
  try {
    core = io.loadCore();
  } catch (e) {
    io.err(`error: cannot load the wasm core (build it with "node scripts/build-core.mjs"): ${errorMessage(e)}`);
    return EXIT_IO;
  }
  let result;
  try {
    result = exportDocument(project.document, core, args.format, {
      fps: args.fps, originShift: args.originShift, gsc: args.unitScale === undefined ? undefined : { unitScale: args.unitScale },
    });
  } catch (e) {
    io.err(`error: cannot export ${args.input}: ${errorMessage(e)}`);
    return EXIT_INVALID;
  }
  for (const w of result.warnings) io.err(`warning: ${w}`);
  const out = args.out ?? defaultOutput(args.input, args.format);
  try {
    io.writeFile(out, result.content);
  } catch (e) {
    io.err(`error: cannot write ${out}: ${errorMessage(e)}`);
    return EXIT_IO;
  }
  const bytes = typeof result.content === 'string' ? new TextEncoder().encode(result.content).length : result.content.length;
  const seconds = (result.frames - 1) / result.fps;
  io.out(`wrote ${out}: ${args.format}, ${result.frames} frames at ${result.fps} fps (${seconds.toFixed(3)} s), ${bytes} bytes${result.warnings.length ? `, ${result.warnings.length} warning(s)` : ''}`);
  return EXIT_OK;
}
