/**
 * Meshes and animations (glTF 2.0 §3.7, §3.11): the references each primitive makes, which
 * accessors a Draco primitive decodes, and the arrays GLTFLoader builds beyond the accessors —
 * triangle lists for strips and fans, float copies of normalized animation outputs.
 */
import type { AccessorInfo } from './accessors';
import { count, type DecodeBudget } from './budget';
import { MAX_ENTRIES } from './limits';
import { entries, extension, fail, index, int, isRecord, optionalIndex, type Json } from './shape';

const TRIANGLE_STRIP = 5;
const TRIANGLE_FAN = 6;

export interface MeshScan {
  /** Primitives per mesh (one three.js Mesh each). */
  primitives: number[];
  /** Accessors a KHR_draco_mesh_compression primitive fills. */
  draco: Set<number>;
  /** Strip and fan primitives: the accessor whose count sets the triangle list's length. */
  strips: { path: string; accessor: number }[];
}

export function scanMeshes(json: Json, accessors: number, views: number): MeshScan {
  const scan: MeshScan = { primitives: [], draco: new Set(), strips: [] };
  entries(json, 'meshes').forEach((mesh, m) => {
    const primitives = entries(mesh, 'primitives', MAX_ENTRIES, `meshes[${m}].primitives`);
    scan.primitives.push(primitives.length);
    primitives.forEach((primitive, p) => {
      const path = `meshes[${m}].primitives[${p}]`;
      const attributes = primitive.attributes;
      if (!isRecord(attributes)) fail(`${path}.attributes must be an object.`);
      const used = Object.keys(attributes).map((name) => index(attributes, name, `${path}.attributes`, accessors, 'accessors'));
      const indices = optionalIndex(primitive, 'indices', path, accessors, 'accessors');
      for (const target of Array.isArray(primitive.targets) ? primitive.targets : []) {
        if (!isRecord(target)) fail(`${path}.targets must hold objects.`);
        for (const name of Object.keys(target)) index(target, name, `${path}.targets`, accessors, 'accessors');
      }
      const draco = extension(primitive, 'KHR_draco_mesh_compression');
      if (draco) {
        index(draco, 'bufferView', `${path}.extensions.KHR_draco_mesh_compression`, views, 'bufferViews');
        for (const a of [...used, ...(indices === undefined ? [] : [indices])]) scan.draco.add(a);
      }
      const mode = int(primitive, 'mode', path, 0, 4);
      if (mode === TRIANGLE_STRIP || mode === TRIANGLE_FAN) {
        const sized = indices ?? (typeof attributes.POSITION === 'number' ? attributes.POSITION : undefined);
        if (sized !== undefined) scan.strips.push({ path, accessor: sized });
      }
    });
  });
  return scan;
}

/** Adds the triangle lists GLTFLoader builds from strips and fans (3 indices per triangle, 32 bits). */
export function addStripCosts(scan: MeshScan, accessors: readonly AccessorInfo[], budget: DecodeBudget): void {
  for (const { path, accessor } of scan.strips) {
    const triangles = Math.max(0, accessors[accessor]!.count - 2);
    budget.add(triangles * 3 * 4, `${path} (${count(triangles)} triangles from a strip or fan)`);
  }
}

/** Checks animation samplers and channels; adds the float copies of normalized outputs. */
export function checkAnimations(json: Json, accessors: readonly AccessorInfo[], nodes: number, budget: DecodeBudget): void {
  entries(json, 'animations').forEach((animation, a) => {
    const path = `animations[${a}]`;
    const samplers = entries(animation, 'samplers', MAX_ENTRIES, `${path}.samplers`);
    samplers.forEach((sampler, s) => {
      index(sampler, 'input', `${path}.samplers[${s}]`, accessors.length, 'accessors');
      index(sampler, 'output', `${path}.samplers[${s}]`, accessors.length, 'accessors');
    });
    entries(animation, 'channels', MAX_ENTRIES, `${path}.channels`).forEach((channel, c) => {
      const sampler = samplers[index(channel, 'sampler', `${path}.channels[${c}]`, samplers.length, 'samplers')]!;
      const target = channel.target;
      if (isRecord(target)) optionalIndex(target, 'node', `${path}.channels[${c}].target`, nodes, 'nodes');
      const output = accessors[sampler.output as number]!;
      if (output.normalized) budget.add(output.count * output.components * 4, `${path}.channels[${c}] (normalized output as floats)`);
    });
  });
}
