/**
 * A glTF that our exporter did not write: three.js' GLTFExporter, from an AnimationClip that
 * moves and turns a camera inside a transformed rig (node hierarchy), keyed twice a second.
 * The import must reproduce what three.js itself plays, frame by frame, and fit it.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, test } from 'vitest';
import * as THREE from 'three';
import { loadCoreSync, DEFAULT_FIT_TOLERANCE } from '../core/index';
import { parseDocument } from '../model/document';
import { fitRecording } from './fitRecording';
import { openRecording } from './openRecording';
import { choosePoi } from './poi';
import { threeGlb } from './testing';

const core = loadCoreSync(readFileSync(new URL('../core/pkg/optflowcam_core_bg.wasm', import.meta.url)));

function animatedCameraScene(): { scene: THREE.Scene; camera: THREE.PerspectiveCamera; clip: THREE.AnimationClip } {
  const scene = new THREE.Scene();
  const rig = new THREE.Group();
  rig.name = 'rig';
  rig.position.set(2, 0.5, -1);
  rig.rotation.set(0.1, 0.6, 0);
  rig.scale.setScalar(2);
  const camera = new THREE.PerspectiveCamera(38, 1.6, 0.1, 500);
  camera.name = 'shot';
  rig.add(camera);
  scene.add(rig, new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshStandardMaterial()));
  const times: number[] = [];
  const positions: number[] = [];
  const quaternions: number[] = [];
  const look = new THREE.Matrix4();
  for (let i = 0; i <= 8; i++) {
    const t = i / 2;
    const eye = new THREE.Vector3(3 * Math.cos(0.5 * t), 1 + 0.2 * t, 3 * Math.sin(0.5 * t));
    look.lookAt(eye, new THREE.Vector3(0, 0.3, 0), new THREE.Vector3(0.1 * Math.sin(t), 1, 0));
    times.push(t);
    positions.push(eye.x, eye.y, eye.z);
    quaternions.push(...new THREE.Quaternion().setFromRotationMatrix(look).toArray());
  }
  const clip = new THREE.AnimationClip('fly', -1, [
    new THREE.VectorKeyframeTrack('shot.position', times, positions),
    new THREE.QuaternionKeyframeTrack('shot.quaternion', times, quaternions),
  ]);
  return { scene, camera, clip };
}

describe('a glTF written by three.js GLTFExporter', () => {
  test('imports with what three.js plays, and fits within the tolerance', async () => {
    const { scene, camera, clip } = animatedCameraScene();
    const glb = await threeGlb(scene, [clip]);
    const source = openRecording('three.glb', glb);
    expect(source.choices).toEqual(['Camera "shot", animation "fly" (4.00 s)']);
    const rec = source.record(0);
    expect(rec.fps).toBe(30);
    expect(rec.frames).toHaveLength(121);
    expect(rec.notes.join(' ')).toMatch(/keys about every 0\.50 s; it was sampled at 30 fps/);
    expect(rec.aspect).toBeCloseTo(1.6, 6);

    const mixer = new THREE.AnimationMixer(scene);
    // LoopOnce + clamp: at exactly the clip's end a looping action would wrap to its start.
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    for (const i of [0, 1, 17, 60, 95, 120]) {
      const f = rec.frames[i]!;
      mixer.setTime(f.time);
      scene.updateMatrixWorld(true);
      const eye = camera.getWorldPosition(new THREE.Vector3());
      const q = camera.getWorldQuaternion(new THREE.Quaternion());
      const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(q);
      const up = new THREE.Vector3(0, 1, 0).applyQuaternion(q);
      expect(eye.distanceTo(new THREE.Vector3(...f.eye)), `eye at frame ${i}`).toBeLessThan(1e-5);
      expect(forward.angleTo(new THREE.Vector3(...f.forward)), `view at frame ${i}`).toBeLessThan(1e-5);
      expect(up.angleTo(new THREE.Vector3(...f.up)), `up at frame ${i}`).toBeLessThan(1e-5);
      expect(f.vfov).toBeCloseTo(THREE.MathUtils.degToRad(38), 6);
    }
    const poi = choosePoi(rec);
    const { document, fit } = fitRecording(core, rec, poi, { tolerance: DEFAULT_FIT_TOLERANCE, scene: { kind: 'none' }, aspect: 16 / 9 });
    expect(parseDocument(document).ok).toBe(true);
    expect(fit.worst).toBeLessThanOrEqual(DEFAULT_FIT_TOLERANCE);
    expect(document.settings.aspect).toBeCloseTo(1.6, 6);
    console.log(`three.js GLTFExporter clip: ${rec.frames.length} frames → ${fit.keys.length} keyframes, worst ${fit.worst.toExponential(2)}; ${poi.description}`);
  });
});
