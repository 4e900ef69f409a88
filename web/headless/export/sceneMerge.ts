/**
 * "Include scene": our animated camera (gltf.ts) merged into a scene `.glb` (written by
 * three.js' GLTFExporter in the editor, or any glTF 2.0 binary with one buffer), so one
 * file holds the whole shot.
 *
 * The merge is structural, on the JSON and the binary chunk, so nothing of the scene is
 * re-encoded: the camera's nodes, camera, accessors, buffer views and animation are
 * appended with their indices shifted, its binary data appended to the scene's (4-byte
 * aligned), its root node added to the scene's default scene, its `KHR_animation_pointer`
 * target re-pointed at the camera's new index, and `extensionsUsed` united. Everything the
 * scene had (meshes, materials, images, lights, extensions) stays as it was.
 */
import { readGltfContainer } from '../gltf/container';
import { ANIMATION_POINTER_EXTENSION as POINTER_EXTENSION, type GltfJson } from './glb';

type Json = Record<string, unknown>;
type Entry = Json & { nodes?: number[]; children?: number[]; camera?: number; bufferView?: number; buffer?: number; byteOffset?: number };

const list = (json: Json, key: string): Entry[] => (Array.isArray(json[key]) ? (json[key] as Entry[]) : []);

function padded(n: number): number {
  return Math.ceil(n / 4) * 4;
}

/** Where each of the camera's arrays starts in the merged file. */
interface Offsets {
  nodes: number;
  cameras: number;
  accessors: number;
  bufferViews: number;
  /** Byte offset of the camera's binary data in the merged buffer. */
  bytes: number;
}

function shiftCameraParts(camera: Json, o: Offsets): Record<'nodes' | 'cameras' | 'accessors' | 'bufferViews' | 'animations', Entry[]> {
  const nodes = list(camera, 'nodes').map((n) => ({
    ...n,
    ...(n.children ? { children: n.children.map((c) => c + o.nodes) } : {}),
    ...(n.camera !== undefined ? { camera: n.camera + o.cameras } : {}),
  }));
  const accessors = list(camera, 'accessors').map((a) => ({ ...a, bufferView: (a.bufferView ?? 0) + o.bufferViews }));
  const bufferViews = list(camera, 'bufferViews').map((v) => ({ ...v, buffer: 0, byteOffset: (v.byteOffset ?? 0) + o.bytes }));
  const animations = list(camera, 'animations').map((anim) => ({
    ...anim,
    samplers: (anim.samplers as Json[]).map((s) => ({ ...s, input: (s.input as number) + o.accessors, output: (s.output as number) + o.accessors })),
    channels: (anim.channels as { sampler: number; target: Json & { node?: number; extensions?: Json } }[]).map((c) => {
      const target = { ...c.target };
      if (target.node !== undefined) target.node += o.nodes;
      const ext = target.extensions?.[POINTER_EXTENSION] as { pointer: string } | undefined;
      if (ext) {
        const pointer = ext.pointer.replace(/^\/cameras\/(\d+)\//, (_m, i: string) => `/cameras/${Number(i) + o.cameras}/`).replace(/^\/nodes\/(\d+)\//, (_m, i: string) => `/nodes/${Number(i) + o.nodes}/`);
        target.extensions = { ...target.extensions, [POINTER_EXTENSION]: { ...ext, pointer } };
      }
      return { ...c, target };
    }),
  }));
  return { nodes, cameras: list(camera, 'cameras'), accessors, bufferViews, animations };
}

/**
 * The glTF (JSON and binary buffer) of the scene `sceneGlb` with the camera animation
 * `camera` (buildCameraGltf's json + bin). Throws an Error with a message when the scene is
 * not a single-buffer GLB.
 */
export function mergeSceneWithCamera(sceneGlb: Uint8Array, camera: { json: GltfJson; bin: Uint8Array }): { json: GltfJson; bin: Uint8Array } {
  const scene = readGltfContainer(sceneGlb);
  const json = scene.json as Json;
  const buffers = list(json, 'buffers');
  if (buffers.length > 1 || buffers.some((b) => b.uri !== undefined)) throw new Error('the scene must be one .glb with its data inside (a single buffer)');
  const sceneBin = scene.bin ?? new Uint8Array(0);
  const base = padded(sceneBin.byteLength);
  const o: Offsets = {
    nodes: list(json, 'nodes').length,
    cameras: list(json, 'cameras').length,
    accessors: list(json, 'accessors').length,
    bufferViews: list(json, 'bufferViews').length,
    bytes: base,
  };
  const parts = shiftCameraParts(camera.json, o);
  const bin = new Uint8Array(base + camera.bin.byteLength);
  bin.set(sceneBin, 0);
  bin.set(camera.bin, base);

  const scenes = list(json, 'scenes').length > 0 ? list(json, 'scenes') : [{ nodes: [] }];
  const sceneIndex = typeof json.scene === 'number' ? json.scene : 0;
  const cameraRoots = (list(camera.json, 'scenes')[0]?.nodes ?? []).map((n) => n + o.nodes);
  const merged: Json = {
    ...json,
    asset: { ...(json.asset as Json), generator: `${String((json.asset as Json | undefined)?.generator ?? 'glTF')} + OptFlowCam editor (web/headless/export/sceneMerge.ts)` },
    extensionsUsed: [...new Set([...((json.extensionsUsed as string[] | undefined) ?? []), ...((camera.json.extensionsUsed as string[] | undefined) ?? [])])],
    scene: sceneIndex,
    scenes: scenes.map((s, i) => (i === sceneIndex ? { ...s, nodes: [...(s.nodes ?? []), ...cameraRoots] } : s)),
    nodes: [...list(json, 'nodes'), ...parts.nodes],
    cameras: [...list(json, 'cameras'), ...parts.cameras],
    accessors: [...list(json, 'accessors'), ...parts.accessors],
    bufferViews: [...list(json, 'bufferViews'), ...parts.bufferViews],
    animations: [...list(json, 'animations'), ...parts.animations],
    buffers: [{ byteLength: bin.byteLength }],
  };
  return { json: merged as GltfJson, bin };
}
