/**
 * `npm run import -- <recording> [--out project.json] [--tolerance X] [--max-keys N]
 * [--camera N] [--fov DEG] [--unit-scale S] [--aspect A]`: a recorded camera path (glTF/GLB
 * camera animation, Gaia Sky .gsc, our baked CSV/JSON) → the fewest keyframes within the
 * tolerance → a project document. No scene is loaded here, so the POI comes from the file
 * (CSV/JSON) or from where the view rays converge (web/headless/import/poi.ts). I/O is injected so
 * the command is testable; cli/importMain.ts wires Node's file system and the wasm core.
 *
 * Exit codes: 0 written; 1 I/O (cannot read the file, load the core or write the output);
 * 2 invalid input (bad arguments, a file that is no recorded camera path).
 */
import { DEFAULT_FIT_TOLERANCE } from '../web/headless/core/fit';
import { LIMITS } from '../web/headless/model/document';
import { errorMessage } from '../web/headless/model/errors';
import { documentFileText } from '../web/headless/model/parseText';
import { fitRecording, type KeyframeFitter } from '../web/headless/import/fitRecording';
import { openRecording } from '../web/headless/import/openRecording';
import { choosePoi } from '../web/headless/import/poi';
import { EXIT_INVALID, EXIT_IO, EXIT_OK, coreOrExplained, eachArg, parsedOrExplained, positiveNumber, readOrExplained, UsageError, wholeNumber } from './args';

export interface ImportIo {
  readBytes(path: string): Uint8Array;
  writeFile(path: string, content: string): void;
  loadCore(): KeyframeFitter;
  out(line: string): void;
  err(line: string): void;
}

export const IMPORT_USAGE =
  'usage: npm run import -- <recording.glb|.gltf|.gsc|.csv|.json> [--out project.json] [--tolerance X] [--max-keys N] [--camera N] [--fov DEG] [--unit-scale S] [--aspect A]';

interface ImportArgs {
  input: string;
  out?: string;
  tolerance: number;
  maxKeys: number;
  /** 1-based, as listed. */
  camera?: number;
  fovDeg?: number;
  unitScale?: number;
  aspect: number;
}

const DEFAULT_ASPECT = 16 / 9;

export function parseImportArgs(argv: readonly string[]): ImportArgs {
  const args: Partial<ImportArgs> = {};
  eachArg(argv, (a, value) => {
    if (a === '--out') args.out = value();
    else if (a === '--tolerance') args.tolerance = positiveNumber(a, value());
    else if (a === '--max-keys') args.maxKeys = wholeNumber(a, value(), 2);
    else if (a === '--camera') args.camera = wholeNumber(a, value(), 1);
    else if (a === '--fov') args.fovDeg = positiveNumber(a, value(), LIMITS.fovMin, LIMITS.fovMax);
    else if (a === '--unit-scale') args.unitScale = positiveNumber(a, value());
    else if (a === '--aspect') args.aspect = positiveNumber(a, value(), LIMITS.aspectMin, LIMITS.aspectMax);
    else if (a.startsWith('--')) throw new UsageError(`unknown option ${a}`);
    else if (args.input === undefined) args.input = a;
    else throw new UsageError(`unexpected argument "${a}" (one recording only)`);
  });
  if (args.input === undefined) throw new UsageError('missing <recording>');
  if (args.maxKeys !== undefined && args.maxKeys > LIMITS.maxKeyframes) throw new UsageError(`--max-keys is at most ${LIMITS.maxKeyframes} (the document's limit)`);
  return { tolerance: DEFAULT_FIT_TOLERANCE, maxKeys: LIMITS.maxKeyframes, aspect: DEFAULT_ASPECT, ...args, input: args.input };
}

function defaultOutput(input: string): string {
  return `${input.replace(/\.(glb|gltf|gsc|csv|json)$/i, '')}.project.json`;
}

export function runImport(argv: readonly string[], io: ImportIo): number {
  const args = parsedOrExplained(() => parseImportArgs(argv), IMPORT_USAGE, io.err);
  if (!args) return EXIT_INVALID;
  const bytes = readOrExplained(args.input, io.readBytes, io.err);
  if (!bytes) return EXIT_IO;
  const core = coreOrExplained(io.loadCore, io.err);
  if (!core) return EXIT_IO;
  let result;
  try {
    const source = openRecording(args.input, bytes);
    const index = (args.camera ?? 1) - 1;
    if (index >= source.choices.length) throw new UsageError(`--camera ${args.camera}: the file has ${source.choices.length} animated camera(s)`);
    if (source.choices.length > 1) {
      io.err(`note: the file has ${source.choices.length} animated cameras (--camera N picks one):`);
      source.choices.forEach((c, i) => io.err(`  ${i + 1}: ${c}${i === index ? '  ← imported' : ''}`));
    }
    const rec = source.record(index, { gscUnitScale: args.unitScale, gscFovDeg: args.fovDeg });
    const poi = choosePoi(rec);
    const fitted = fitRecording(core, rec, poi, { tolerance: args.tolerance, maxKeys: args.maxKeys, scene: { kind: 'none' }, aspect: args.aspect });
    for (const note of rec.notes) io.err(`note: ${note}`);
    io.err(`note: ${poi.description}`);
    result = { rec, fitted };
  } catch (e) {
    io.err(`error: cannot import ${args.input}: ${errorMessage(e)}`);
    return EXIT_INVALID;
  }
  const { rec, fitted } = result;
  const out = args.out ?? defaultOutput(args.input);
  try {
    io.writeFile(out, documentFileText(fitted.document));
  } catch (e) {
    io.err(`error: cannot write ${out}: ${errorMessage(e)}`);
    return EXIT_IO;
  }
  const { fit } = fitted;
  const seconds = rec.frames[rec.frames.length - 1]!.time - rec.frames[0]!.time;
  const tolerance = fitted.precision?.tolerance ?? args.tolerance;
  const within = fit.worst <= tolerance ? 'within' : 'ABOVE';
  if (fitted.precision) io.err(`note: ${fitted.precision.message}`);
  io.out(`wrote ${out}: ${fit.keys.length} keyframes from ${rec.frames.length} frames at ${Number(rec.fps.toFixed(3))} fps (${seconds.toFixed(3)} s) of ${rec.name}; worst deviation ${fit.worst.toExponential(2)}, ${within} the tolerance ${tolerance}`);
  if (fit.worst > tolerance) io.err(`warning: --max-keys ${args.maxKeys} stopped the fit above the tolerance`);
  if (fit.gaps > 0) io.err(`warning: the fitted path has ${fit.gaps} gap(s); open it in the editor and use Fix gaps`);
  return EXIT_OK;
}
