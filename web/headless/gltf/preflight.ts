/**
 * The pre-flight check of a glTF file before GLTFLoader sees it: it refuses, with a message a
 * user can act on, every file that would reach the network, need a file the user did not choose,
 * require an extension the editor lacks, or allocate more than the limits allow (limits.ts).
 * Only the JSON and the first bytes of each image are read. Headless: the editor runs it in the
 * browser on the chosen files; the share server or an importer can run it in Node.
 *
 * Resources: a `uri` is embedded `data:`, or a relative path that `files.resolve` finds among
 * the chosen files; anything else (http:, https:, blob:, file:, //host, /path) is refused
 * without being touched.
 */
import { checkAccessors, checkBufferViews, meshoptOf, type BufferInfo } from './accessors';
import { count, DecodeBudget } from './budget';
import { bytesSource, dataUriSource, sliceSource, type ByteSource } from './byteSource';
import type { GltfContainer } from './container';
import { decodersFor, unsupportedRequired, type GltfDecoder } from './extensions';
import { imageSize } from './imageSize';
import { formatBytes, IMAGE_HEADER_BYTES, MAX_BUFFERS, MAX_IMAGE_SIDE, MAX_IMAGES, MAX_SCENE_FILE_BYTES } from './limits';
import { addStripCosts, checkAnimations, scanMeshes } from './meshes';
import { checkSceneGraph } from './sceneGraph';
import { entries, fail, int, isRecord, type Json } from './shape';
import { uriKind } from './uri';

/** A chosen file, as the pre-flight check needs it. */
export interface ResolvedFile {
  /** Its name as the user knows it (path inside a dropped folder). */
  name: string;
  source: ByteSource;
}

export interface SceneFiles<F extends ResolvedFile> {
  /** The chosen file a relative `uri` names, or undefined when it is not among them. */
  resolve(uri: string): F | undefined;
}

export interface GltfPlan<F extends ResolvedFile> {
  /** Decoders GLTFLoader will need. */
  decoders: Set<GltfDecoder>;
  /** Upper bound of the memory opening the scene takes (bytes). */
  decodedBytes: number;
  /** Each relative URI of the file and the chosen file it names. */
  files: Map<string, F>;
}

/** Most names listed in one message. */
const LISTED = 5;

function listed(items: readonly string[]): string {
  const shown = items.slice(0, LISTED).join(', ');
  return items.length > LISTED ? `${shown} and ${items.length - LISTED} more` : shown;
}

/** Checks the container's JSON against the chosen files; throws an Error with the reason to refuse. */
export async function preflightGltf<F extends ResolvedFile>(container: GltfContainer, mainFileBytes: number, files: SceneFiles<F>): Promise<GltfPlan<F>> {
  const { json } = container;
  const asset = json.asset;
  const version = isRecord(asset) ? asset.version : undefined;
  if (typeof version !== 'string' || !/^2\.\d+$/.test(version)) fail(`It is not a glTF 2.0 file (asset.version ${typeof version === 'string' ? `"${version.slice(0, 20)}"` : 'is missing'}).`);
  const unsupported = unsupportedRequired(json);
  if (unsupported) fail(unsupported);

  const buffers = entries(json, 'buffers', MAX_BUFFERS);
  const images = entries(json, 'images', MAX_IMAGES);
  const planned = resolveReferences(buffers, images, files);
  const budget = new DecodeBudget();
  budget.add(mainFileBytes, 'the file itself');
  for (const file of new Set(planned.values())) {
    if (file.source.size > MAX_SCENE_FILE_BYTES) fail(`"${file.name}" is ${formatBytes(file.source.size)}; the editor opens files of at most ${formatBytes(MAX_SCENE_FILE_BYTES)}.`);
    budget.add(file.source.size, `"${file.name}"`);
  }

  const bufferSources = buffers.map((buffer, i) => bufferSource(buffer, i, container, planned));
  const bufferInfo: BufferInfo[] = buffers.map((buffer, i) => {
    const byteLength = int(buffer, 'byteLength', `buffers[${i}]`, 1);
    const source = bufferSources[i];
    if (source && source.size < byteLength) fail(`buffers[${i}] declares ${count(byteLength)} bytes, but ${bufferName(buffer, i, planned)} has only ${count(source.size)}; the file is truncated or the wrong file was chosen.`);
    return { byteLength, fallback: source === undefined };
  });
  for (const [i, buffer] of buffers.entries()) {
    if (typeof buffer.uri === 'string' && uriKind(buffer.uri) === 'data') budget.add(bufferSources[i]!.size, `buffers[${i}] (embedded)`);
  }

  const views = checkBufferViews(json, bufferInfo, budget);
  const meshes = scanMeshes(json, Array.isArray(json.accessors) ? json.accessors.length : 0, views.length);
  const accessors = checkAccessors(json, views, meshes.draco, budget);
  addStripCosts(meshes, accessors, budget);
  checkAnimations(json, accessors, Array.isArray(json.nodes) ? json.nodes.length : 0, budget);
  checkSceneGraph(json, meshes.primitives, accessors, budget);
  await checkImages(json, images, bufferSources, planned, budget);
  return { decoders: decodersFor(json), decodedBytes: budget.total, files: planned };
}

/** Refuses external URIs and missing files (naming them all); maps each relative URI to its file. */
function resolveReferences<F extends ResolvedFile>(buffers: readonly Json[], images: readonly Json[], files: SceneFiles<F>): Map<string, F> {
  const external: string[] = [];
  const missing: string[] = [];
  const found = new Map<string, F>();
  const visit = (entry: Json, path: string) => {
    const uri = entry.uri;
    if (uri === undefined) return;
    if (typeof uri !== 'string' || uri === '') fail(`${path}.uri must be a non-empty string.`);
    const kind = uriKind(uri);
    if (kind === 'external') external.push(`"${uri.slice(0, 100)}" (${path})`);
    else if (kind === 'relative' && !found.has(uri)) {
      const file = files.resolve(uri);
      if (file) found.set(uri, file);
      else missing.push(`"${uri.slice(0, 100)}" (${path})`);
    }
  };
  buffers.forEach((b, i) => visit(b, `buffers[${i}]`));
  images.forEach((im, i) => visit(im, `images[${i}]`));
  if (external.length > 0) {
    fail(`It refers to ${listed(external)}, outside the files you chose. The editor never downloads what a scene names; open a .glb, or a .gltf together with the files beside it.`);
  }
  if (missing.length > 0) {
    const one = missing.length === 1;
    fail(`It needs ${listed(missing)}, which ${one ? 'is' : 'are'} not among the files you chose. Choose the .gltf together with its .bin and texture files (or drop its folder).`);
  }
  return found;
}

function bufferName(buffer: Json, i: number, planned: ReadonlyMap<string, ResolvedFile>): string {
  if (typeof buffer.uri !== 'string') return 'the GLB binary chunk';
  const file = planned.get(buffer.uri);
  return file ? `"${file.name}"` : `buffers[${i}]'s embedded data`;
}

/** Where a buffer's bytes are; undefined for a meshopt fallback buffer (no data by design). */
function bufferSource(buffer: Json, i: number, container: GltfContainer, planned: ReadonlyMap<string, ResolvedFile>): ByteSource | undefined {
  const uri = buffer.uri;
  if (typeof uri === 'string') {
    if (uriKind(uri) === 'data') return dataUriSource(uri) ?? fail(`buffers[${i}].uri is not a valid data: URI.`);
    return planned.get(uri)!.source;
  }
  if (i === 0 && container.bin) return bytesSource(container.bin);
  const meshopt = meshoptOf(buffer);
  if (meshopt && meshopt.fallback === true) return undefined;
  return fail(`buffers[${i}] has no uri and ${container.format === 'glb' ? 'is not the GLB binary chunk' : 'the file is not a GLB'}; its data is missing.`);
}

/** Reads each image's size from its first bytes; refuses one too large to decode. */
async function checkImages(json: Json, images: readonly Json[], buffers: readonly (ByteSource | undefined)[], planned: ReadonlyMap<string, ResolvedFile>, budget: DecodeBudget): Promise<void> {
  const views = entries(json, 'bufferViews');
  for (const [i, image] of images.entries()) {
    const path = `images[${i}]`;
    let source: ByteSource;
    let label: string;
    if (typeof image.uri === 'string') {
      const file = planned.get(image.uri);
      source = file ? file.source : (dataUriSource(image.uri) ?? fail(`${path}.uri is not a valid data: URI.`));
      label = file ? `"${file.name}"` : 'embedded';
      if (!file) budget.add(source.size, `${path} (embedded)`);
    } else if (image.bufferView !== undefined) {
      const v = int(image, 'bufferView', path);
      const view = views[v] ?? fail(`${path}.bufferView refers to bufferViews[${v}], which does not exist.`);
      const buffer = buffers[view.buffer as number] ?? fail(`${path} is in a buffer without data.`);
      source = sliceSource(buffer, (view.byteOffset as number | undefined) ?? 0, view.byteLength as number);
      label = `in bufferViews[${v}]`;
    } else fail(`${path} has neither a uri nor a bufferView.`);
    const size = imageSize(await source.read(0, IMAGE_HEADER_BYTES));
    if (size === undefined) continue; // not a format browsers decode: GLTFLoader reports it and goes on without it
    if (typeof size === 'string') fail(`${path} (${label}) is ${size}.`);
    if (size.width > MAX_IMAGE_SIDE || size.height > MAX_IMAGE_SIDE) {
      fail(`${path} (${label}) is ${count(size.width)} × ${count(size.height)} pixels; the editor opens textures of at most ${count(MAX_IMAGE_SIDE)} pixels a side.`);
    }
    // 4 bytes per texel, and a third more for the mipmap chain.
    budget.add(Math.ceil((size.texels * 4 * 4) / 3), `${path} (${label}, ${size.width} × ${size.height} ${size.format.toUpperCase()}, ${formatBytes(size.texels * 4)} decoded)`);
  }
}
