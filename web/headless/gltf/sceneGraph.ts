/**
 * The node hierarchy (glTF 2.0 §3.5): disjoint trees (one parent per node, no cycles, bounded
 * depth — GLTFLoader walks it recursively), and what three.js builds for it: objects per node
 * instance (a node listed by several scenes is cloned into each), skeleton matrices per skinned
 * mesh, instance matrices for EXT_mesh_gpu_instancing.
 */
import type { AccessorInfo } from './accessors';
import { count, type DecodeBudget } from './budget';
import { MAX_NODE_DEPTH, MAX_SCENE_OBJECTS } from './limits';
import { entries, extension, fail, indexList, isRecord, optionalIndex, type Json } from './shape';

/** Bytes of one 4×4 float matrix (Skeleton.boneMatrices, InstancedMesh.instanceMatrix). */
const MATRIX_BYTES = 64;

export function checkSceneGraph(json: Json, primitivesPerMesh: readonly number[], accessors: readonly AccessorInfo[], budget: DecodeBudget): void {
  const nodes = entries(json, 'nodes');
  const skins = entries(json, 'skins').map((skin, s) => {
    optionalIndex(skin, 'inverseBindMatrices', `skins[${s}]`, accessors.length, 'accessors');
    return indexList(skin, 'joints', `skins[${s}]`, nodes.length, 'nodes').length;
  });
  const cameras = entries(json, 'cameras').length;
  const parent = new Int32Array(nodes.length).fill(-1);
  const children = nodes.map((node, i) => {
    const list = indexList(node, 'children', `nodes[${i}]`, nodes.length, 'nodes');
    for (const c of list) {
      if (c === i) fail(`nodes[${i}] lists itself as a child.`);
      if (parent[c] !== -1) fail(`nodes[${c}] has two parents (nodes[${parent[c]}] and nodes[${i}]); glTF node trees must be disjoint.`);
      parent[c] = i;
    }
    return list;
  });

  const sceneRefs = new Float64Array(nodes.length);
  entries(json, 'scenes').forEach((scene, s) => {
    for (const n of indexList(scene, 'nodes', `scenes[${s}]`, nodes.length, 'nodes')) sceneRefs[n]! += 1;
  });

  // Top-down from the roots: depth and instances (how many copies three.js makes of the node).
  const instances = new Float64Array(nodes.length);
  const depth = new Int32Array(nodes.length);
  const stack: number[] = [];
  for (let i = 0; i < nodes.length; i++) {
    if (parent[i] !== -1) continue;
    instances[i] = Math.max(1, sceneRefs[i]!);
    stack.push(i);
  }
  let reached = stack.length;
  while (stack.length > 0) {
    const n = stack.pop()!;
    if (depth[n]! > MAX_NODE_DEPTH) fail(`The node hierarchy is more than ${MAX_NODE_DEPTH} levels deep (at nodes[${n}]).`);
    for (const c of children[n]!) {
      depth[c] = depth[n]! + 1;
      instances[c] = instances[n]! + sceneRefs[c]!;
      stack.push(c);
      reached++;
    }
  }
  if (reached < nodes.length) {
    const inCycle = nodes.findIndex((_n, i) => depth[i] === 0 && parent[i] !== -1);
    fail(`The node hierarchy has a cycle (through nodes[${inCycle}]).`);
  }

  let objects = 0;
  nodes.forEach((node, i) => {
    const path = `nodes[${i}]`;
    const mesh = optionalIndex(node, 'mesh', path, primitivesPerMesh.length, 'meshes');
    const skin = optionalIndex(node, 'skin', path, skins.length, 'skins');
    const camera = optionalIndex(node, 'camera', path, cameras, 'cameras');
    const primitives = mesh === undefined ? 0 : primitivesPerMesh[mesh]!;
    const copies = instances[i]!;
    objects += copies * (1 + primitives + (camera === undefined ? 0 : 1) + (extension(node, 'KHR_lights_punctual') ? 1 : 0));
    if (objects > MAX_SCENE_OBJECTS) fail(`Its scenes would create more than ${count(MAX_SCENE_OBJECTS)} objects (nodes, meshes, cameras, lights; at nodes[${i}]); the editor opens at most ${count(MAX_SCENE_OBJECTS)}.`);
    if (skin !== undefined && primitives > 0) budget.add(copies * primitives * skins[skin]! * MATRIX_BYTES, `${path} (skeleton of ${count(skins[skin]!)} joints × ${count(copies * primitives)} meshes)`);
    const instancing = extension(node, 'EXT_mesh_gpu_instancing');
    if (instancing && isRecord(instancing.attributes) && primitives > 0) {
      const attributes = instancing.attributes;
      const sizes = Object.keys(attributes).map((name) => accessors[optionalIndex(attributes, name, `${path}.extensions.EXT_mesh_gpu_instancing.attributes`, accessors.length, 'accessors')!]!.count);
      const n = Math.max(0, ...sizes);
      budget.add(copies * primitives * n * MATRIX_BYTES, `${path} (${count(n)} GPU instances × ${count(copies * primitives)} meshes)`);
    }
  });
}
