/**
 * The command line of `npm run render`, parsed strictly: every option known,
 * every value checked, one clear message for the first problem
 * (RenderUsageError → exit code 2). What needs the document (its aspect,
 * frame count and scene) is settled by `resolveRender`.
 */
import { scenePartsOf, type CameraDocument } from '../../web/headless/model/document';
import type { VideoCodecId } from '../../web/headless/renderOptions/codecLevels';
import {
  DEFAULT_QUALITY, DEFAULT_RESOLUTION_HEIGHT, QUALITY_PRESETS, RESOLUTION_HEIGHTS, rangeProblem, sizeAtAspect, videoFormatFor,
  type FrameRange, type FrameSize, type QualityId, type RenderFormat, renderFormat,
} from '../../web/headless/renderOptions/renderOptions';
import { lookOf, lookProblem, type RenderLook } from '../../web/headless/renderOptions/renderLook';
import { ASPECT_KEEPS, PROJECTIONS, RENDER_BACKGROUNDS, RENDER_LIMITS, renderSettingsOf, SUPERSAMPLES, type AspectKeep, type Projection, type RenderBackground, type Supersample } from '../../web/headless/model/renderSettings';

export const RENDER_USAGE =
  'usage: npm run render -- <project.json> [--out file.mp4|.webm|.zip] [--size WxH|360p|720p|1080p|1440p|2160p|4320p] [--format mp4|webm|png-zip] ' +
  '[--codec avc|vp9|av1] [--quality draft|standard|high|maximum] [--frames A:B] [--scene file.glb|capture.spz] [--add part.ply …] [--show-paths] ' +
  '[--aspect-keep vertical|horizontal] [--background scene|transparent] [--supersample 1|2|4] [--motion-blur 0-360 [--subframes 4-64]] ' +
  '[--projection perspective|equirect]';

/** A bad command line or a request the document cannot satisfy (exit code 2). */
export class RenderUsageError extends Error {}

export type OutputKind = 'mp4' | 'webm' | 'png-zip';
const KINDS: readonly OutputKind[] = ['mp4', 'webm', 'png-zip'];
const CODECS: readonly VideoCodecId[] = ['avc', 'vp9', 'av1'];
/** Largest side accepted on the command line (the browser may allow less; it says so). */
const MAX_SIDE = RENDER_LIMITS.sideMax;
/** The size of a 360° render when none is given: 4K equirectangular. */
const DEFAULT_EQUIRECT_SIZE: FrameSize = { width: 3840, height: 1920 };

export type SizeArg = { preset: number } | FrameSize;

export interface RenderArgs {
  input: string;
  out?: string;
  size?: SizeArg;
  kind?: OutputKind;
  codec?: VideoCodecId;
  quality: QualityId;
  frames?: FrameRange;
  scene?: string;
  /** `--add`, repeatable: the files added to the document's scene (Add to scene…). */
  add: string[];
  showPaths: boolean;
  /** Look options given on the command line (the document's render settings fill the rest). */
  aspectKeep?: AspectKeep;
  background?: RenderBackground;
  supersample?: Supersample;
  shutterAngle?: number;
  subframes?: number;
  projection?: Projection;
}

function numberIn(flag: string, text: string, min: number, max: number, integer: boolean): number {
  const value = Number(text);
  if (!/^\d+(\.\d+)?$/.test(text) || value < min || value > max || (integer && !Number.isInteger(value))) {
    throw new RenderUsageError(`${flag} must be a ${integer ? 'whole ' : ''}number from ${min} to ${max}; got "${text}"`);
  }
  return value;
}

function oneOf<T extends string>(flag: string, value: string, allowed: readonly T[]): T {
  if (!(allowed as readonly string[]).includes(value)) throw new RenderUsageError(`${flag} must be one of ${allowed.join(', ')}; got "${value}"`);
  return value as T;
}

function wholeNumber(text: string, what: string): number {
  if (!/^\d+$/.test(text)) throw new RenderUsageError(`${what} must be a whole number ≥ 0; got "${text}"`);
  return Number(text);
}

function parseSize(text: string): SizeArg {
  const preset = /^(\d+)p$/.exec(text);
  if (preset) {
    const height = Number(preset[1]);
    if (!(RESOLUTION_HEIGHTS as readonly number[]).includes(height)) throw new RenderUsageError(`--size preset must be one of ${RESOLUTION_HEIGHTS.map((h) => `${h}p`).join(', ')}; got "${text}"`);
    return { preset: height };
  }
  const exact = /^(\d+)x(\d+)$/.exec(text);
  if (!exact) throw new RenderUsageError(`--size must be WIDTHxHEIGHT (e.g. 1920x1080) or a preset such as 720p; got "${text}"`);
  const [width, height] = [Number(exact[1]), Number(exact[2])];
  if (width < 2 || height < 2 || width > MAX_SIDE || height > MAX_SIDE) throw new RenderUsageError(`--size must be between 2 and ${MAX_SIDE} pixels per side; got ${width}x${height}`);
  return { width, height };
}

function parseFrames(text: string): FrameRange {
  const m = /^([^:]*):([^:]*)$/.exec(text);
  if (!m) throw new RenderUsageError(`--frames must be FIRST:LAST (frame numbers from 0, both included); got "${text}"`);
  return { first: wholeNumber(m[1]!, '--frames FIRST'), last: wholeNumber(m[2]!, '--frames LAST') };
}

export function parseRenderArgs(argv: readonly string[]): RenderArgs {
  const args: Partial<RenderArgs> & { quality: QualityId; showPaths: boolean; add: string[] } = { quality: DEFAULT_QUALITY, showPaths: false, add: [] };
  const seen = new Set<string>();
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i]!;
    const value = () => {
      const v = argv[++i];
      if (v === undefined || v.startsWith('--')) throw new RenderUsageError(`${a} needs a value`);
      return v;
    };
    if (a.startsWith('--') && a !== '--add') {
      if (seen.has(a)) throw new RenderUsageError(`${a} is given twice`);
      seen.add(a);
    }
    if (a === '--out') args.out = value();
    else if (a === '--size') args.size = parseSize(value());
    else if (a === '--format') args.kind = oneOf('--format', value(), KINDS);
    else if (a === '--codec') args.codec = oneOf('--codec', value(), CODECS);
    else if (a === '--quality') args.quality = oneOf('--quality', value(), QUALITY_PRESETS.map((q) => q.id));
    else if (a === '--frames') args.frames = parseFrames(value());
    else if (a === '--scene') args.scene = value();
    else if (a === '--add') args.add.push(value());
    else if (a === '--show-paths') args.showPaths = true;
    else if (a === '--aspect-keep') args.aspectKeep = oneOf(a, value(), ASPECT_KEEPS);
    else if (a === '--background') args.background = oneOf(a, value(), RENDER_BACKGROUNDS);
    else if (a === '--supersample') args.supersample = Number(oneOf(a, value(), SUPERSAMPLES.map(String))) as Supersample;
    else if (a === '--motion-blur') args.shutterAngle = numberIn(a, value(), RENDER_LIMITS.shutterMin, RENDER_LIMITS.shutterMax, false);
    else if (a === '--subframes') args.subframes = numberIn(a, value(), RENDER_LIMITS.subframesMin, RENDER_LIMITS.subframesMax, true);
    else if (a === '--projection') args.projection = oneOf(a, value(), PROJECTIONS);
    else if (a.startsWith('-')) throw new RenderUsageError(`unknown option ${a}`);
    else if (args.input === undefined) args.input = a;
    else throw new RenderUsageError(`unexpected argument "${a}" (one project file only)`);
  }
  if (args.input === undefined) throw new RenderUsageError('missing <project.json>');
  for (const [flag, file] of [...(args.scene === undefined ? [] : [['--scene', args.scene] as const]), ...args.add.map((f) => ['--add', f] as const)]) {
    if (!/\.(glb|gltf|ply|spz|splat|ksplat|sog|pcd)$/i.test(file)) throw new RenderUsageError(`${flag} must be a .glb or .gltf, a splat (.ply, .spz, .splat, .ksplat, .sog) or a point cloud (.ply, .pcd); got "${file}"`);
  }
  return args as RenderArgs;
}

const EXTENSION_KIND: Record<string, OutputKind> = { '.mp4': 'mp4', '.webm': 'webm', '.zip': 'png-zip' };

/** The output kind of a file name, from its extension. */
function kindOfFile(path: string): OutputKind | undefined {
  const m = /\.[^./\\]+$/.exec(path.toLowerCase());
  return m ? EXTENSION_KIND[m[0]] : undefined;
}

/** Everything a render needs, settled against the document. */
export interface ResolvedRender {
  format: RenderFormat;
  size: FrameSize;
  range: FrameRange;
  look: RenderLook;
  out: string;
  /** Notes for the user (printed as warnings). */
  warnings: string[];
}

function formatOf(kind: OutputKind, codec: VideoCodecId | undefined): RenderFormat {
  if (kind === 'png-zip') {
    if (codec) throw new RenderUsageError(`--codec does not apply to --format png-zip`);
    return renderFormat('png-zip');
  }
  const chosen = codec ?? (kind === 'mp4' ? 'avc' : 'vp9');
  const format = videoFormatFor(kind, chosen);
  if (!format) throw new RenderUsageError(`--format ${kind} cannot hold --codec ${chosen} (mp4: avc or av1; webm: vp9 or av1)`);
  return format;
}

/** Settles format, size, frames and the output path for `doc` with `frameCount` export frames. */
export function resolveRender(args: RenderArgs, doc: CameraDocument, frameCount: number): ResolvedRender {
  const warnings: string[] = [];
  const fromOut = args.out === undefined ? undefined : kindOfFile(args.out);
  if (args.out !== undefined && !fromOut) throw new RenderUsageError(`--out must end in .mp4, .webm or .zip; got "${args.out}"`);
  if (args.kind && fromOut && args.kind !== fromOut) throw new RenderUsageError(`--format ${args.kind} does not match the file name ${args.out}`);
  const saved = renderSettingsOf(doc);
  const look: RenderLook = {
    ...lookOf(saved),
    ...(args.aspectKeep ? { aspectKeep: args.aspectKeep } : {}),
    ...(args.background ? { background: args.background } : {}),
    ...(args.supersample ? { supersample: args.supersample } : {}),
    ...(args.shutterAngle !== undefined ? { shutterAngle: args.shutterAngle } : {}),
    ...(args.subframes !== undefined ? { subframes: args.subframes } : {}),
    ...(args.projection ? { projection: args.projection } : {}),
  };
  if (args.subframes !== undefined && look.shutterAngle === 0) throw new RenderUsageError('--subframes needs motion blur: give --motion-blur with a shutter angle above 0 (e.g. --motion-blur 180)');
  // Transparent pictures need a format with alpha: WebM (VP9) unless a format is asked for.
  const format = formatOf(args.kind ?? fromOut ?? (look.background === 'transparent' ? 'webm' : 'mp4'), args.codec);
  const aspect = look.projection === 'equirect' ? 2 : doc.settings.aspect;
  const size =
    args.size === undefined ? (look.projection === 'equirect' ? DEFAULT_EQUIRECT_SIZE : (saved.size ?? sizeAtAspect(DEFAULT_RESOLUTION_HEIGHT, aspect)))
    : 'preset' in args.size ? sizeAtAspect(args.size.preset, aspect)
    : args.size;
  if (format.kind === 'video' && (size.width % 2 !== 0 || size.height % 2 !== 0)) throw new RenderUsageError(`video sizes must be even (4:2:0 chroma); got ${size.width}x${size.height}`);
  const refused = lookProblem(look, format, size);
  if (refused) throw new RenderUsageError(refused);
  if (look.projection === 'perspective' && Math.abs(size.width / size.height / aspect - 1) > 0.01) {
    const shows = look.aspectKeep === 'vertical' ? 'the vertical FOV and shows more or less at the sides' : 'the horizontal FOV and shows more or less at the top and bottom';
    warnings.push(`${size.width}x${size.height} is not the document's aspect ${aspect.toFixed(4)}: the picture keeps ${shows} than the exported cameras (--aspect-keep)`);
  }
  const range = args.frames ?? { first: 0, last: frameCount - 1 };
  const problem = rangeProblem(range, frameCount);
  if (problem) throw new RenderUsageError(`--frames ${range.first}:${range.last}: ${problem}`);
  if (doc.scene.kind === 'file' && args.scene === undefined) throw new RenderUsageError(`the document was made for the scene file "${doc.scene.name}"; pass it with --scene`);
  const parts = scenePartsOf(doc.scene);
  if (parts.length === 0 && args.add.length > 0) throw new RenderUsageError(`--add: the document's scene has no added files (Add to scene…)${doc.scene.kind === 'file' ? '; its scene file goes with --scene' : ''}`);
  if (parts.length !== args.add.length) throw new RenderUsageError(`the document's scene has ${parts.length} added file${parts.length === 1 ? '' : 's'} (${parts.map((p) => `"${p.name}"`).join(', ')}); pass each with --add (got ${args.add.length})`);
  const stem = args.input.replace(/\.json$/i, '');
  const out = args.out ?? `${stem}-${size.width}x${size.height}${format.kind === 'png-zip' ? '-png.zip' : `.${format.extension}`}`;
  return { format, size, range, look, out, warnings };
}
