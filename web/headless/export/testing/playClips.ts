/** Playing a glTF's animations as an app does, for tests of exported shots (vitest and the e2e page). */
import * as THREE from 'three';

/** An AnimationMixer on `root` playing every clip once and holding its last pose; set the time with `mixer.setTime`. */
export function playOnce(root: THREE.Object3D, clips: readonly THREE.AnimationClip[]): THREE.AnimationMixer {
  const mixer = new THREE.AnimationMixer(root);
  for (const clip of clips) {
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
  }
  return mixer;
}
