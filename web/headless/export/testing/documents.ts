/**
 * Test-only camera documents resembling what the editor produces: keyframes placed by
 * orbiting the view, so POI, eye offset and up carry full-precision doubles (the worst case for
 * share-link length), the FOV is sometimes zoomed, ids are the model's `k1, k2, …`.
 */
import { createDocument, type CameraDocument, type Keyframe, type SceneRef } from '../../model/document';
// Deterministic PRNG (mulberry32), so link lengths are reproducible.
import { seededRandom } from '../../../browser/render/scenes/procedural';


export function editorLikeDocument(keyframes: number, scene: SceneRef = { kind: 'sample', id: 'tabletop' }, seed = 7): CameraDocument {
  const rnd = seededRandom(seed);
  const doc = createDocument(scene);
  const keys: Keyframe[] = [];
  for (let i = 0; i < keyframes; i++) {
    const azimuth = rnd() * 2 * Math.PI;
    const elevation = (rnd() - 0.3) * 1.2;
    const r = 2 + 8 * rnd();
    const poi: [number, number, number] = [rnd() - 0.5, 0.3 * rnd(), rnd() - 0.5];
    const eyeOffset: [number, number, number] = [
      r * Math.cos(elevation) * Math.cos(azimuth),
      r * Math.sin(elevation),
      r * Math.cos(elevation) * Math.sin(azimuth),
    ];
    // Camera up of an orbiting view: orthogonal to the view, in the plane of view and world Y.
    const up: [number, number, number] = [
      -Math.sin(elevation) * Math.cos(azimuth), Math.cos(elevation), -Math.sin(elevation) * Math.sin(azimuth),
    ];
    const fov = i % 3 === 2 ? 20 + 40 * rnd() : 50;
    keys.push({ id: `k${i + 1}`, time: i === 0 ? 0 : keys[i - 1]!.time + 1 + 2 * rnd(), poi, eyeOffset, up, fov, origin: 'user' });
  }
  return { ...doc, keyframes: keys };
}
