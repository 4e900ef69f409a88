/**
 * The document's render settings: how `Render video` and `npm run render` draw
 * the shot — picture size, which FOV a different aspect keeps, background,
 * supersampling, motion blur, projection. An optional `render` block of the
 * document (added within version 2, folded into version 3 at integration):
 * a document without it renders with {@link DEFAULT_RENDER_SETTINGS}, exactly
 * as before the block existed, so every version-2 document keeps its meaning.
 *
 * ```json
 * "render": { "size": { "width": 1080, "height": 1920 }, "aspectKeep": "vertical", "background": "scene",
 *             "supersample": 2, "shutterAngle": 180, "subframes": 16, "projection": "perspective" }
 * ```
 * Every field is optional inside the block too (absent → its default).
 */
import { describeChoices, describeValue, isPlainObject } from './describe';
import type { Issue } from './schema';

/** Which FOV of the document's frame a picture of another aspect keeps (the other one follows). */
export type AspectKeep = 'vertical' | 'horizontal';
export const ASPECT_KEEPS: readonly AspectKeep[] = ['vertical', 'horizontal'];
export type RenderBackground = 'scene' | 'transparent';
export const RENDER_BACKGROUNDS: readonly RenderBackground[] = ['scene', 'transparent'];
export type Supersample = 1 | 2 | 4;
export const SUPERSAMPLES: readonly Supersample[] = [1, 2, 4];
/** `perspective`: the document's camera; `equirect`: 360° equirectangular (mono, 2:1) from a cube at the eye. */
export type Projection = 'perspective' | 'equirect';
export const PROJECTIONS: readonly Projection[] = ['perspective', 'equirect'];

export interface RenderSettings {
  /** Picture size in pixels; null = the 720p preset at the document's aspect. */
  size: { width: number; height: number } | null;
  aspectKeep: AspectKeep;
  background: RenderBackground;
  supersample: Supersample;
  /** Motion blur shutter angle, degrees, 0 … 360 (180° is the film default); 0 = no motion blur. */
  shutterAngle: number;
  /** Sub-frames averaged per frame when the shutter angle is above 0, {@link RENDER_LIMITS}. */
  subframes: number;
  projection: Projection;
}

export const RENDER_LIMITS = Object.freeze({
  /** Smallest and largest side of a picture, pixels (what a browser draws is checked when rendering). */
  sideMin: 2,
  sideMax: 16384,
  shutterMin: 0,
  shutterMax: 360,
  subframesMin: 4,
  subframesMax: 64,
});

/** Off by default: the document's frame, the scene's background, no supersampling, no motion blur. */
export const DEFAULT_RENDER_SETTINGS: Readonly<RenderSettings> = Object.freeze({
  size: null,
  aspectKeep: 'vertical',
  background: 'scene',
  supersample: 1,
  shutterAngle: 0,
  subframes: 16,
  projection: 'perspective',
});

/** The document's render settings with every default filled in. */
export function renderSettingsOf(doc: { render?: Partial<RenderSettings> }): RenderSettings {
  return { ...DEFAULT_RENDER_SETTINGS, ...doc.render };
}

function choice<T extends string | number>(raw: unknown, path: string, choices: readonly T[], fallback: T, issues: Issue[]): T {
  if (raw === undefined) return fallback;
  if ((choices as readonly unknown[]).includes(raw)) return raw as T;
  const described = typeof fallback === 'number' ? `${choices.slice(0, -1).join(', ')} or ${String(choices.at(-1))}` : describeChoices(choices as readonly string[]);
  issues.push({ path, message: `Must be ${described}; got ${describeValue(raw)}.` });
  return fallback;
}

function number(raw: unknown, path: string, min: number, max: number, integer: boolean, fallback: number, issues: Issue[]): number {
  if (raw === undefined) return fallback;
  if (typeof raw === 'number' && Number.isFinite(raw) && raw >= min && raw <= max && (!integer || Number.isInteger(raw))) return raw;
  issues.push({ path, message: `Must be a ${integer ? 'whole ' : ''}number from ${min} to ${max}; got ${describeValue(raw)}.` });
  return fallback;
}

/** A picture side: required, whole pixels within the limits. */
function side(raw: unknown, path: string, issues: Issue[]): number {
  const { sideMin, sideMax } = RENDER_LIMITS;
  if (typeof raw === 'number' && Number.isInteger(raw) && raw >= sideMin && raw <= sideMax) return raw;
  issues.push({ path, message: `Must be a whole number of pixels from ${sideMin} to ${sideMax}; got ${describeValue(raw)}.` });
  return 0;
}

/** Validates a `render` block (path `render`); never throws. Unknown fields are dropped. */
export function readRenderSettings(raw: unknown, path: string, issues: Issue[]): RenderSettings | undefined {
  if (!isPlainObject(raw)) {
    issues.push({ path, message: `Must be an object of render settings (or left out for the defaults); got ${describeValue(raw)}.` });
    return undefined;
  }
  const before = issues.length;
  const d = DEFAULT_RENDER_SETTINGS;
  let size: RenderSettings['size'] = null;
  if (raw.size !== undefined && raw.size !== null) {
    if (!isPlainObject(raw.size)) issues.push({ path: `${path}.size`, message: `Must be { "width", "height" } in pixels, or null for the 720p preset; got ${describeValue(raw.size)}.` });
    else size = { width: side(raw.size.width, `${path}.size.width`, issues), height: side(raw.size.height, `${path}.size.height`, issues) };
  }
  const settings: RenderSettings = {
    size,
    aspectKeep: choice(raw.aspectKeep, `${path}.aspectKeep`, ASPECT_KEEPS, d.aspectKeep, issues),
    background: choice(raw.background, `${path}.background`, RENDER_BACKGROUNDS, d.background, issues),
    supersample: choice(raw.supersample, `${path}.supersample`, SUPERSAMPLES, d.supersample, issues),
    shutterAngle: number(raw.shutterAngle, `${path}.shutterAngle`, RENDER_LIMITS.shutterMin, RENDER_LIMITS.shutterMax, false, d.shutterAngle, issues),
    subframes: number(raw.subframes, `${path}.subframes`, RENDER_LIMITS.subframesMin, RENDER_LIMITS.subframesMax, true, d.subframes, issues),
    projection: choice(raw.projection, `${path}.projection`, PROJECTIONS, d.projection, issues),
  };
  return issues.length > before ? undefined : settings;
}
