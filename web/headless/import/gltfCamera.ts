/**
 * The animated cameras of a glTF file, and one of them as a recording.
 *
 * A camera is a node with a perspective `camera`; it moves when an animation targets the
 * translation, rotation or scale of that node or of any ancestor (its world transform), by
 * ordinary channels or by `KHR_animation_pointer` (`/nodes/N/translation|rotation|scale`),
 * and zooms when a pointer channel targets `/cameras/C/perspective/yfov`. Each (camera,
 * animation) pair that does either is one choice; when several animations move or zoom the
 * same camera (Blender's "Scene" export writes the object's motion and the lens as two), the
 * first choice plays them together, as an app that plays every clip does (where two animate
 * the same property, the first animation's channel counts).
 *
 * The recording samples the animation at its own rate: the median spacing of the keys of
 * the channels involved (rounded to a whole fps when within 0.5 %), on the frame grid k / fps
 * when the keys lie on it to float32 precision (Blender writes frame f at f / fps as a
 * float32, a few ulps off); keys sparser than
 * {@link MIN_KEY_RATE} per second (a hand-keyed animation) are sampled at
 * {@link SPARSE_KEY_FPS}. Eye = world translation of the camera node, forward = −Z and up =
 * +Y of its world rotation (scale removed), as three.js and Blender read a glTF camera.
 */
import type { Vec3 } from '../model/document';
import { readAccessor, type GltfAnimation, type GltfAsset, type GltfNode } from './gltfAsset';
import { makeSampler, sampleAt, type Sampler } from './gltfSampler';
import { ImportError, rateOf, type RecordedFrame, type Recording } from './recording';
import { orthonormalView } from './vec';

/** Keys per second below which an animation is treated as hand-keyed and resampled. */
export const MIN_KEY_RATE = 10;
/** Frames per second of a resampled hand-keyed animation. */
export const SPARSE_KEY_FPS = 30;
/** Highest recording rate kept (the document's fps limit). */
const MAX_RATE = 240;

type TrsPath = 'translation' | 'rotation' | 'scale';

export interface CameraChoice {
  /** Index of the camera node. */
  node: number;
  /** Indices of the animations that move or zoom it, played together. */
  animations: number[];
  /** For a chooser: camera node name, animation name, duration. */
  label: string;
  /** First and last key time of the channels involved, seconds. */
  start: number;
  end: number;
}

interface CameraChannels {
  trs: Map<string, Sampler>; // key `${node}/${path}`
  yfov: Sampler | null;
}

const POINTER_NODE = /^\/nodes\/(\d+)\/(translation|rotation|scale)$/;
const POINTER_YFOV = /^\/cameras\/(\d+)\/perspective\/yfov$/;

function parents(nodes: readonly GltfNode[]): Map<number, number> {
  const parent = new Map<number, number>();
  nodes.forEach((n, i) => n.children?.forEach((c) => parent.set(c, i)));
  return parent;
}

/** The camera node's ancestors and itself, root first. */
function chainOf(node: number, parent: Map<number, number>): number[] {
  const chain = [node];
  for (let p = parent.get(node); p !== undefined && !chain.includes(p); p = parent.get(p)) chain.unshift(p);
  return chain;
}

/** Where a channel points: a node's TRS property, a camera's yfov, or something else (null). */
function targetOf(target: GltfAnimation['channels'][number]['target']): { node: number; path: TrsPath } | { camera: number } | null {
  if (target.path === 'pointer') {
    const pointer = target.extensions?.KHR_animation_pointer?.pointer ?? '';
    const node = POINTER_NODE.exec(pointer);
    if (node) return { node: Number(node[1]), path: node[2] as TrsPath };
    const yfov = POINTER_YFOV.exec(pointer);
    return yfov ? { camera: Number(yfov[1]) } : null;
  }
  if (target.node !== undefined && (target.path === 'translation' || target.path === 'rotation' || target.path === 'scale')) {
    return { node: target.node, path: target.path };
  }
  return null;
}

function animationName(asset: GltfAsset, animation: number): string {
  const anim = asset.json.animations![animation]!;
  return anim.name ? `"${anim.name}"` : `${animation}`;
}

function channelsFor(asset: GltfAsset, animations: readonly number[], chain: readonly number[], camera: number): CameraChannels {
  const out: CameraChannels = { trs: new Map(), yfov: null };
  for (const animation of animations) addChannels(asset, animation, chain, camera, out);
  return out;
}

function addChannels(asset: GltfAsset, animation: number, chain: readonly number[], camera: number, out: CameraChannels): void {
  const anim = asset.json.animations![animation]!;
  const name = `animation ${animationName(asset, animation)}`;
  anim.channels.forEach((channel, c) => {
    const target = targetOf(channel.target);
    if (!target) return;
    const affects = 'camera' in target ? target.camera === camera : chain.includes(target.node);
    if (!affects) return;
    const spec = anim.samplers[channel.sampler];
    if (!spec) throw new ImportError(`${name}, channel ${c}: sampler ${channel.sampler} does not exist`);
    const input = readAccessor(asset, spec.input).values;
    const output = readAccessor(asset, spec.output);
    const rotation = !('camera' in target) && target.path === 'rotation';
    const sampler = makeSampler(`${name}, channel ${c}`, input, output.values, output.size, spec.interpolation, rotation);
    if ('camera' in target) out.yfov ??= sampler;
    else if (!out.trs.has(`${target.node}/${target.path}`)) out.trs.set(`${target.node}/${target.path}`, sampler);
  });
}

function samplersOf(ch: CameraChannels): Sampler[] {
  return [...ch.trs.values(), ...(ch.yfov ? [ch.yfov] : [])];
}

function nodeName(asset: GltfAsset, node: number): string {
  const n = asset.json.nodes![node]!;
  return n.name ? `"${n.name}"` : `node ${node}`;
}

/** Every (perspective camera node, animation) pair in which the animation moves or zooms the camera. */
export function listCameraChoices(asset: GltfAsset): CameraChoice[] {
  const nodes = asset.json.nodes ?? [];
  const parent = parents(nodes);
  const choices: CameraChoice[] = [];
  nodes.forEach((n, node) => {
    if (n.camera === undefined || asset.json.cameras?.[n.camera]?.type !== 'perspective') return;
    const chain = chainOf(node, parent);
    const choice = (animations: number[]): CameraChoice | null => {
      const samplers = samplersOf(channelsFor(asset, animations, chain, n.camera!));
      if (samplers.length === 0) return null;
      const start = Math.min(...samplers.map((s) => s.input[0]!));
      const end = Math.max(...samplers.map((s) => s.input[s.input.length - 1]!));
      const names = animations.map((a) => animationName(asset, a)).join(' + ');
      const what = animations.length === 1 ? `animation ${names}` : `animations ${names} together`;
      return { node, animations, start, end, label: `Camera ${nodeName(asset, node)}, ${what} (${(end - start).toFixed(2)} s)` };
    };
    const single = (asset.json.animations ?? []).flatMap((_a, i) => choice([i]) ?? []);
    if (single.length > 1) choices.push(choice(single.flatMap((c) => c.animations))!);
    choices.push(...single);
  });
  return choices;
}

/** Why a file offers no choice, in words. */
export function noCameraReason(asset: GltfAsset): string {
  const cameras = asset.json.cameras ?? [];
  const used = (asset.json.nodes ?? []).filter((n) => n.camera !== undefined);
  if (cameras.length === 0 || used.length === 0) return 'the glTF file has no camera';
  if (!used.some((n) => cameras[n.camera!]?.type === 'perspective')) return 'the glTF file has only orthographic cameras; a camera path needs a perspective camera';
  return `the glTF file has ${used.length} camera node${used.length === 1 ? '' : 's'}, but no animation moves or zooms ${used.length === 1 ? 'it' : 'them'}`;
}

type Mat4 = number[]; // column-major

function compose(t: readonly number[], q: readonly number[], s: readonly number[]): Mat4 {
  const [x, y, z, w] = q as [number, number, number, number];
  const [sx, sy, sz] = s as [number, number, number];
  return [
    (1 - 2 * (y * y + z * z)) * sx, 2 * (x * y + z * w) * sx, 2 * (x * z - y * w) * sx, 0,
    2 * (x * y - z * w) * sy, (1 - 2 * (x * x + z * z)) * sy, 2 * (y * z + x * w) * sy, 0,
    2 * (x * z + y * w) * sz, 2 * (y * z - x * w) * sz, (1 - 2 * (x * x + y * y)) * sz, 0,
    t[0]!, t[1]!, t[2]!, 1,
  ];
}

function multiply(a: Mat4, b: Mat4): Mat4 {
  const out = new Array<number>(16);
  for (let c = 0; c < 4; c++) {
    for (let r = 0; r < 4; r++) {
      out[c * 4 + r] = a[r]! * b[c * 4]! + a[4 + r]! * b[c * 4 + 1]! + a[8 + r]! * b[c * 4 + 2]! + a[12 + r]! * b[c * 4 + 3]!;
    }
  }
  return out;
}

function localMatrix(asset: GltfAsset, node: number, ch: CameraChannels, t: number): Mat4 {
  const n = asset.json.nodes![node]!;
  const animated = (path: TrsPath) => ch.trs.get(`${node}/${path}`);
  if (n.matrix && !animated('translation') && !animated('rotation') && !animated('scale')) return [...n.matrix];
  const value = (path: TrsPath, fallback: number[]) => {
    const s = animated(path);
    return s ? sampleAt(s, t) : (n[path] ?? fallback);
  };
  const q = value('rotation', [0, 0, 0, 1]);
  const norm = Math.hypot(...q);
  if (!(norm > 0)) throw new ImportError(`${nodeName(asset, node)} has a zero rotation quaternion at ${t.toFixed(3)} s`);
  return compose(value('translation', [0, 0, 0]), q.map((v) => v / norm), value('scale', [1, 1, 1]));
}

function recordingRate(samplers: readonly Sampler[], notes: string[]): number {
  const times = [...new Set(samplers.flatMap((s) => Array.from(s.input)))].sort((a, b) => a - b);
  const rate = rateOf(times);
  if (rate === null || rate < MIN_KEY_RATE) {
    notes.push(`The animation has keys ${rate === null ? 'at one time only' : `about every ${(1 / rate).toFixed(2)} s`}; it was sampled at ${SPARSE_KEY_FPS} fps.`);
    return SPARSE_KEY_FPS;
  }
  if (rate > MAX_RATE) {
    notes.push(`The animation has ${rate.toFixed(0)} keys per second; it was sampled at ${MAX_RATE} fps.`);
    return MAX_RATE;
  }
  return rate;
}

/** Half a float32 step, relative: the rounding of a float32 value v is at most |v| · 2⁻²⁴. */
const FLOAT32_HALF_ULP = 2 ** -24;

/**
 * How far float32 rounding of the animated translations can move the eye at `t`, scene
 * units: the sum over the chain's animated translation channels of half a float32 step of
 * their largest component (a static node's rounding is a constant shift of the whole path,
 * not noise, and is left out; so is the far smaller rounding of rotations).
 */
function animatedTranslationRounding(ch: CameraChannels, chain: readonly number[], t: number): number {
  let sum = 0;
  for (const node of chain) {
    const s = ch.trs.get(`${node}/translation`);
    if (s) sum += FLOAT32_HALF_ULP * Math.max(...sampleAt(s, t).map(Math.abs)) * Math.sqrt(3);
  }
  return sum;
}

/** float32 rounding steps a key time may be off the frame grid and still count as on it. */
const FLOAT32_GRID_ULPS = 2;

/**
 * `t` (a float32 key time, seconds) moved onto the frame grid k / fps when it lies within
 * FLOAT32_GRID_ULPS float32 steps of it (the file meant frame k; float32 cannot hold k / fps
 * exactly), else `t` unchanged.
 */
export function snapToFrameGrid(t: number, fps: number): number {
  const grid = Math.round(t * fps) / fps;
  if (grid === 0) return Math.abs(t) < 1e-30 ? 0 : t;
  const ulp = 2 ** (Math.floor(Math.log2(Math.abs(grid))) - 23);
  return Math.abs(t - grid) <= FLOAT32_GRID_ULPS * ulp ? grid : t;
}

/** Samples `choice` into a recording (see the module docs). Throws ImportError. */
export function recordCamera(asset: GltfAsset, choice: CameraChoice): Recording {
  const nodes = asset.json.nodes ?? [];
  const cameraIndex = nodes[choice.node]!.camera!;
  const perspective = asset.json.cameras![cameraIndex]!.perspective;
  if (!perspective) throw new ImportError(`camera ${cameraIndex} has no perspective parameters`);
  const chain = chainOf(choice.node, parents(nodes));
  const ch = channelsFor(asset, choice.animations, chain, cameraIndex);
  const notes: string[] = [];
  const fps = recordingRate(samplersOf(ch), notes);
  // Key times are float32 (glTF accessors): Blender's frame f at f / fps arrives a few ulps off.
  const start = snapToFrameGrid(choice.start, fps);
  const end = snapToFrameGrid(choice.end, fps);
  const count = Math.floor((end - start) * fps + 1e-6) + 1;
  const first = Math.round(start * fps);
  const onGrid = start === first / fps;
  // On the grid every time is exactly frame / fps (what the exporters write back); otherwise steps of 1 / fps from the start.
  const times = Array.from({ length: count }, (_, i) => (onGrid ? (first + i) / fps : start + i / fps));
  if (end - times[count - 1]! > 1e-6 / fps) times.push(end);
  const frames: RecordedFrame[] = times.map((time) => {
    const world = chain.reduce<Mat4>((m, node) => multiply(m, localMatrix(asset, node, ch, time)), compose([0, 0, 0], [0, 0, 0, 1], [1, 1, 1]));
    const eye: Vec3 = [world[12]!, world[13]!, world[14]!];
    const view = orthonormalView([-world[8]!, -world[9]!, -world[10]!], [world[4]!, world[5]!, world[6]!]);
    if (!view) throw new ImportError(`at ${time.toFixed(3)} s the camera's transform is degenerate (zero scale or a collapsed axis)`);
    const vfov = ch.yfov ? sampleAt(ch.yfov, time)[0]! : perspective.yfov;
    if (!(vfov > 0 && vfov < Math.PI)) throw new ImportError(`at ${time.toFixed(3)} s the camera's yfov is ${vfov} rad, outside (0, π)`);
    return { time, eye, ...view, vfov, eyePrecision: animatedTranslationRounding(ch, chain, time) };
  });
  if (!ch.yfov) notes.push(`The field of view is constant (yfov ${((perspective.yfov * 180) / Math.PI).toFixed(2)}°).`);
  const recording: Recording = { format: 'gltf', name: nodeName(asset, choice.node), frames, fps, fovFromFile: true, notes };
  if (perspective.aspectRatio !== undefined && perspective.aspectRatio > 0) recording.aspect = perspective.aspectRatio;
  return recording;
}
