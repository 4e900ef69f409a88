/**
 * The glTF extensions the editor opens — three.js 0.187's GLTFLoader implements them; three
 * of them need a decoder that is loaded only when a file uses them — and the check that
 * refuses a file requiring any other, by name.
 */
import type { GltfJson } from './container';

/** A decoder shipped inside the three package, loaded on demand (web/browser/render/sceneLoading/gltfDecoders.ts). */
export type GltfDecoder = 'draco' | 'meshopt' | 'ktx2';

/** Extensions GLTFLoader handles with no extra code. */
const BUILT_IN = [
  'KHR_lights_punctual',
  'KHR_materials_anisotropy',
  'KHR_materials_clearcoat',
  'KHR_materials_diffuse_roughness',
  'KHR_materials_dispersion',
  'KHR_materials_emissive_strength',
  'KHR_materials_ior',
  'KHR_materials_iridescence',
  'KHR_materials_sheen',
  'KHR_materials_specular',
  'KHR_materials_transmission',
  'KHR_materials_unlit',
  'KHR_materials_volume',
  'KHR_mesh_quantization',
  'KHR_texture_transform',
  'EXT_materials_bump',
  'EXT_mesh_gpu_instancing',
  'EXT_texture_avif',
  'EXT_texture_webp',
] as const;

/** Extensions that need a decoder, and which. */
export const DECODER_OF: Readonly<Record<string, GltfDecoder>> = {
  KHR_draco_mesh_compression: 'draco',
  EXT_meshopt_compression: 'meshopt',
  KHR_meshopt_compression: 'meshopt',
  KHR_texture_basisu: 'ktx2',
};

export const SUPPORTED_EXTENSIONS: readonly string[] = [...BUILT_IN, ...Object.keys(DECODER_OF)].sort();

const names = (json: GltfJson, key: 'extensionsUsed' | 'extensionsRequired'): string[] => {
  const list = json[key];
  return Array.isArray(list) ? list.filter((x): x is string => typeof x === 'string') : [];
};

/** The sentence refusing a file that requires extensions the editor does not support, or null. */
export function unsupportedRequired(json: GltfJson): string | null {
  const missing = [...new Set(names(json, 'extensionsRequired').filter((name) => !SUPPORTED_EXTENSIONS.includes(name)))];
  if (missing.length === 0) return null;
  const list = missing.slice(0, 5).map((n) => n.slice(0, 80));
  const more = missing.length > list.length ? ` and ${missing.length - list.length} more` : '';
  return missing.length === 1
    ? `This file needs the glTF extension ${list[0]}, which the editor does not support.`
    : `This file needs the glTF extensions ${list.join(', ')}${more}, which the editor does not support.`;
}

/** The decoders a file's declared extensions call for (GLTFLoader uses a decoder whenever its extension is listed as used). */
export function decodersFor(json: GltfJson): Set<GltfDecoder> {
  const used = new Set([...names(json, 'extensionsUsed'), ...names(json, 'extensionsRequired')]);
  return new Set([...used].flatMap((name) => (DECODER_OF[name] ? [DECODER_OF[name]] : [])));
}
