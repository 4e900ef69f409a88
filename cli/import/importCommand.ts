/**
 * `npm run import -- <recording> [--out project.json] [--tolerance X] [--max-keys N]
 * [--camera N] [--fov DEG] [--unit-scale S] [--aspect A] [--fps N]`: a recorded camera path
 * (glTF/GLB camera animation, Gaia Sky .gsc, our baked CSV/JSON, nerfstudio camera_path.json)
 * or a capture's cameras (a COLMAP model folder such as `sparse/0/`, or its `images.txt` /
 * `images.bin` with the other model files beside it; nerfstudio transforms.json) → the
 * fewest keyframes within the tolerance → a project document. A capture has no times: image
 * i is at i / fps (`--fps`, default 30), and its default tolerance smooths hand-held jitter
 * (CAPTURE_FIT_TOLERANCE). No scene is loaded here, so the POI comes from the file (CSV/JSON)
 * or from where the view rays converge (web/headless/import/poi.ts). I/O is injected so the command is
 * testable; cli/import/main.ts wires Node's file system and the wasm core.
 *
 * Exit codes: 0 written; 1 I/O (cannot read the file, load the core or write the output);
 * 2 invalid input (bad arguments, a file that is no recorded camera path).
 */
import { DEFAULT_FIT_TOLERANCE } from '../../web/headless/core/fit';
import { LIMITS } from '../../web/headless/model/document';
import { errorMessage } from '../../web/headless/model/errors';
import { documentFileText } from '../../web/headless/model/parseText';
import { fitRecording } from '../../web/headless/import/fitRecording';
import { fitCapture, type CaptureFitter } from '../../web/headless/import/captureFit';
import { openRecordingFiles, type RecordingFile } from '../../web/headless/import/openRecording';
import { choosePoi } from '../../web/headless/import/poi';
import { EXIT_INVALID, EXIT_IO, EXIT_OK, coreOrExplained, eachArg, parsedOrExplained, positiveNumber, UsageError, wholeNumber } from '../args';
import { COLMAP_MODEL_FILES } from '../../web/headless/import/colmapModel';
import { CAPTURE_FIT_TOLERANCE } from '../../web/headless/import/captureRecording';

export interface ImportIo {
  readBytes(path: string): Uint8Array;
  /** The file names in `path` when it is a folder, else null. */
  listFolder(path: string): string[] | null;
  writeFile(path: string, content: string): void;
  loadCore(): CaptureFitter;
  out(line: string): void;
  err(line: string): void;
}

export const IMPORT_USAGE =
  'usage: npm run import -- <recording.glb|.gltf|.gsc|.csv|.json | COLMAP model folder or its images.txt/.bin | transforms.json | camera_path.json> [--out project.json] [--tolerance X] [--max-keys N] [--camera N] [--fov DEG] [--unit-scale S] [--aspect A] [--fps N]';

interface ImportArgs {
  input: string;
  out?: string;
  /** Unset: the default of the recording's kind (captures smooth more). */
  tolerance?: number;
  maxKeys: number;
  fps?: number;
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
    else if (a === '--fps') args.fps = positiveNumber(a, value(), LIMITS.fpsMin, LIMITS.fpsMax);
    else if (a.startsWith('--')) throw new UsageError(`unknown option ${a}`);
    else if (args.input === undefined) args.input = a;
    else throw new UsageError(`unexpected argument "${a}" (one recording only)`);
  });
  if (args.input === undefined) throw new UsageError('missing <recording>');
  if (args.maxKeys !== undefined && args.maxKeys > LIMITS.maxKeyframes) throw new UsageError(`--max-keys is at most ${LIMITS.maxKeyframes} (the document's limit)`);
  return { maxKeys: LIMITS.maxKeyframes, aspect: DEFAULT_ASPECT, ...args, input: args.input };
}

const trimSlash = (p: string) => p.replace(/[\\/]+$/, '');
const folderOf = (p: string) => (/[\\/]/.test(p) ? p.replace(/[\\/][^\\/]*$/, '') : '.');

function defaultOutput(input: string, folder: boolean): string {
  if (folder || /(^|[\\/])(images|cameras)\.(txt|bin)$/.test(input)) return `${folder ? trimSlash(input) : folderOf(input)}/project.json`;
  return `${input.replace(/\.(glb|gltf|gsc|csv|json)$/i, '')}.project.json`;
}

/**
 * The files of the recording `input` names: a COLMAP model folder → its model files; a
 * model file (images.txt, …) → it and the model files beside it; else the file itself.
 */
function recordingFiles(input: string, io: ImportIo): { files: RecordingFile[]; folder: boolean } {
  const listed = io.listFolder(input);
  const base = input.split(/[\\/]/).pop()!;
  const isModelFile = (COLMAP_MODEL_FILES as readonly string[]).includes(base);
  const folder = listed !== null ? trimSlash(input) : isModelFile ? folderOf(input) : null;
  if (folder === null) return { files: [{ path: base, bytes: io.readBytes(input) }], folder: false };
  const names = (listed ?? io.listFolder(folder) ?? [base]).filter((n) => (COLMAP_MODEL_FILES as readonly string[]).includes(n));
  if (listed !== null && names.length === 0) throw new UsageError(`${input} is a folder without a COLMAP model (cameras.txt/.bin and images.txt/.bin)`);
  return { files: names.map((n) => ({ path: `${folder}/${n}`, bytes: io.readBytes(`${folder}/${n}`) })), folder: listed !== null };
}

export function runImport(argv: readonly string[], io: ImportIo): number {
  const args = parsedOrExplained(() => parseImportArgs(argv), IMPORT_USAGE, io.err);
  if (!args) return EXIT_INVALID;
  let input: { files: RecordingFile[]; folder: boolean };
  try {
    input = recordingFiles(args.input, io);
  } catch (e) {
    if (e instanceof UsageError) {
      io.err(`error: ${e.message}`);
      return EXIT_INVALID;
    }
    io.err(`error: cannot read ${args.input}: ${errorMessage(e)}`);
    return EXIT_IO;
  }
  const core = coreOrExplained(io.loadCore, io.err);
  if (!core) return EXIT_IO;
  let result;
  let tolerance = args.tolerance ?? DEFAULT_FIT_TOLERANCE;
  try {
    const source = openRecordingFiles(input.files);
    tolerance = args.tolerance ?? (source.capture ? CAPTURE_FIT_TOLERANCE : DEFAULT_FIT_TOLERANCE);
    const index = (args.camera ?? 1) - 1;
    if (index >= source.choices.length) throw new UsageError(`--camera ${args.camera}: the file has ${source.choices.length} ${source.format === 'gltf' ? 'animated camera(s)' : 'recording(s)'}`);
    if (source.choices.length > 1) {
      io.err(`note: the file has ${source.choices.length} recordings (--camera N picks one):`);
      source.choices.forEach((c, i) => io.err(`  ${i + 1}: ${c}${i === index ? '  ← imported' : ''}`));
    }
    if (args.fps !== undefined && !source.capture) throw new UsageError('--fps is for a capture\'s cameras (COLMAP, transforms.json), which have no times');
    const rec = source.record(index, { gscUnitScale: args.unitScale, gscFovDeg: args.fovDeg, fps: args.fps });
    const poi = choosePoi(rec);
    const options = { tolerance, maxKeys: args.maxKeys, scene: { kind: 'none' as const }, aspect: args.aspect };
    // A capture's cameras jitter: fitCapture also tries them smoothed (captureFit.ts).
    const fitted = source.capture ? fitCapture(core, rec, poi, options) : { ...fitRecording(core, rec, poi, options), smoothing: 0 };
    if (fitted.smoothing > 0) io.err(`note: fitted to the poses smoothed over ±${3 * fitted.smoothing} images (fewer keyframes within the tolerance)`);
    for (const note of rec.notes) io.err(`note: ${note}`);
    io.err(`note: ${poi.description}`);
    result = { rec, fitted };
  } catch (e) {
    io.err(`error: cannot import ${args.input}: ${errorMessage(e)}`);
    return EXIT_INVALID;
  }
  const { rec, fitted } = result;
  const out = args.out ?? defaultOutput(args.input, input.folder);
  try {
    io.writeFile(out, documentFileText(fitted.document));
  } catch (e) {
    io.err(`error: cannot write ${out}: ${errorMessage(e)}`);
    return EXIT_IO;
  }
  const { fit } = fitted;
  const seconds = rec.frames[rec.frames.length - 1]!.time - rec.frames[0]!.time;
  // A float32 file's own rounding can be coarser than the tolerance: the fit then used its precision limit (fitRecording.ts).
  const precision = fitted.precision;
  if (precision) io.err(`note: ${precision.message}`);
  const used = precision?.tolerance ?? tolerance;
  const within = fit.worst <= used ? 'within' : 'ABOVE';
  io.out(`wrote ${out}: ${fit.keys.length} keyframes from ${rec.frames.length} frames at ${Number(rec.fps.toFixed(3))} fps (${seconds.toFixed(3)} s) of ${rec.name}; worst deviation ${fit.worst.toExponential(2)}, ${within} the tolerance ${used}`);
  const mean = fit.deviations.reduce((a, b) => a + b, 0) / Math.max(1, fit.deviations.length);
  io.err(`note: the path departs from the raw poses by at most ${fit.worst.toExponential(2)}${rec.frames[fit.worstIndex]?.image ? ` (at ${rec.frames[fit.worstIndex]!.image})` : ''}, on average ${mean.toExponential(2)} (metric units: 1e-3 ≈ 1.9 px on a 1920-px-wide frame)`);
  if (fit.worst > used) io.err(`warning: --max-keys ${args.maxKeys} stopped the fit above the tolerance`);
  if (fit.gaps > 0) io.err(`warning: the fitted path has ${fit.gaps} gap(s); open it in the editor and use Fix gaps`);
  return EXIT_OK;
}
