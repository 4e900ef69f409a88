/**
 * Translate gizmo (three.js TransformControls) for the selected keyframe's eye
 * or POI. A drag is one history transaction: `begin` when dragging starts,
 * `update` on every pointer move (the path is re-sampled live), `commit` on
 * release; `cancel()` (Escape) restores the document and ends the drag.
 */

import * as THREE from 'three';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import type { GizmoHandle } from '../editor';
import type { Vec3 } from '../../../headless/model/document';

export interface GizmoCallbacks {
  begin(handle: GizmoHandle): void;
  move(handle: GizmoHandle, position: Vec3): void;
  commit(): void;
  cancel(): void;
}

export class KeyframeGizmo {
  readonly controls: TransformControls;
  readonly helper: THREE.Object3D;
  private readonly proxy = new THREE.Object3D();
  private handle: GizmoHandle = 'eye';
  private cancelled = false;

  constructor(camera: THREE.Camera, element: HTMLElement, scene: THREE.Scene, private readonly callbacks: GizmoCallbacks) {
    this.controls = new TransformControls(camera, element);
    this.controls.setMode('translate');
    this.controls.setSize(0.9);
    this.helper = this.controls.getHelper();
    this.helper.name = 'keyframe-gizmo';
    scene.add(this.proxy);
    scene.add(this.helper);
    this.controls.addEventListener('dragging-changed', (event) => {
      if (event.value) {
        this.cancelled = false;
        this.callbacks.begin(this.handle);
      } else if (!this.cancelled) {
        this.callbacks.commit();
      }
    });
    this.controls.addEventListener('objectChange', () => {
      if (!this.controls.dragging || this.cancelled) return;
      const p = this.proxy.position;
      this.callbacks.move(this.handle, [p.x, p.y, p.z]);
    });
  }

  get dragging(): boolean {
    return this.controls.dragging;
  }

  /** True while the pointer is over a gizmo handle (navigation must leave the press to the gizmo). */
  get hovered(): boolean {
    return this.controls.axis !== null;
  }

  /** Shows the gizmo at `position` for the given handle, or hides it (null). */
  show(position: Vec3 | null, handle: GizmoHandle): void {
    if (this.controls.dragging) return;
    this.handle = handle;
    if (position === null) {
      this.controls.detach();
      return;
    }
    this.proxy.position.set(...position);
    this.proxy.updateMatrixWorld();
    if (this.controls.object !== this.proxy) this.controls.attach(this.proxy);
    // Place the pickers now, so a press before the next frame already hits the handles.
    this.helper.updateMatrixWorld(true);
  }

  /** Ends a drag in progress without committing (Escape). */
  cancel(): void {
    if (!this.controls.dragging) return;
    this.cancelled = true;
    this.callbacks.cancel();
    this.controls.pointerUp(null);
  }
}
