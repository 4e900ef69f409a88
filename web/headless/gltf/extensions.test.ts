import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { decodersFor, SUPPORTED_EXTENSIONS, unsupportedRequired } from './extensions';

describe('extensions', () => {
  it('lists only extensions three.js GLTFLoader implements (read from its source, so an upgrade that drops one fails here)', () => {
    const source = readFileSync(createRequire(import.meta.url).resolve('three/examples/jsm/loaders/GLTFLoader.js'), 'utf8');
    const table = /const EXTENSIONS = \{([\s\S]*?)\};/.exec(source)![1]!;
    const implemented = [...table.matchAll(/'([A-Za-z0-9_]+)'/g)].map((m) => m[1]);
    expect(SUPPORTED_EXTENSIONS.filter((name) => !implemented.includes(name))).toEqual([]);
    expect(SUPPORTED_EXTENSIONS).toEqual(expect.arrayContaining(['KHR_draco_mesh_compression', 'EXT_meshopt_compression', 'KHR_texture_basisu', 'KHR_mesh_quantization']));
  });

  it('names unsupported required extensions, and ignores optional ones', () => {
    expect(unsupportedRequired({ extensionsUsed: ['X_one'], extensionsRequired: [] })).toBeNull();
    expect(unsupportedRequired({ extensionsRequired: ['KHR_draco_mesh_compression'] })).toBeNull();
    expect(unsupportedRequired({ extensionsRequired: ['X_one', 'X_two', 'KHR_texture_basisu'] })).toBe('This file needs the glTF extensions X_one, X_two, which the editor does not support.');
  });

  it('asks for a decoder only for what a file uses', () => {
    expect([...decodersFor({ extensionsUsed: ['KHR_materials_unlit'] })]).toEqual([]);
    expect([...decodersFor({ extensionsUsed: ['KHR_meshopt_compression', 'EXT_meshopt_compression'] })]).toEqual(['meshopt']);
  });
});
