import { describe, expect, it } from 'vitest';
import { chosenFileResolver, pickSceneFile } from './chosenFiles';

const files = (...paths: string[]) => paths.map((path) => ({ path }));

describe('pickSceneFile', () => {
  it('takes the one glTF among the chosen files', () => {
    expect(pickSceneFile(files('scene.bin', 'Scene.GLTF', 'wood.png')).path).toBe('Scene.GLTF');
  });

  it('says why there is no single scene file', () => {
    expect(() => pickSceneFile(files('notes.txt'))).toThrow('"notes.txt" is not a glTF file; open a .glb or .gltf file.');
    expect(() => pickSceneFile(files('a.bin', 'b.png'))).toThrow('None of the 2 files you chose ("a.bin", "b.png") is a .glb or .gltf file.');
    expect(() => pickSceneFile(files('a.gltf', 'b.glb'))).toThrow('You chose 2 scene files ("a.gltf", "b.glb"); choose one');
  });
});

describe('chosenFileResolver', () => {
  it('follows paths from the folder of the .gltf inside a dropped folder', () => {
    const chosen = files('model/scene.gltf', 'model/scene.bin', 'model/textures/wood.png', 'other/wood.png', 'shared/a.bin');
    const resolve = chosenFileResolver(chosen, chosen[0]!);
    expect(resolve('scene.bin')?.path).toBe('model/scene.bin');
    expect(resolve('./textures/wood.png')?.path).toBe('model/textures/wood.png');
    expect(resolve('../shared/a.bin')?.path).toBe('shared/a.bin');
    // Not at that path, and two chosen files share the name: not guessed.
    expect(resolve('tex/wood.png')).toBeUndefined();
    expect(resolve('missing.bin')).toBeUndefined();
  });

  it('falls back to a file of that name among files chosen without folders', () => {
    const chosen = files('scene.gltf', 'scene data.bin', 'wood.png');
    const resolve = chosenFileResolver(chosen, chosen[0]!);
    expect(resolve('scene%20data.bin')?.path).toBe('scene data.bin');
    expect(resolve('textures/wood.png')?.path).toBe('wood.png');
    expect(resolve('textures\\wood.png')?.path).toBe('wood.png');
  });
});
