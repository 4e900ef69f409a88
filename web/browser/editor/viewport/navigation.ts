/**
 * Orbit / pan / zoom for the main viewport that works at every scale.
 *
 * - Left drag orbits around the orbit target (yaw about world +Y, pitch about
 *   the camera's right axis; roll of the current view is kept).
 * - Right or middle drag, or Shift+left drag, pans. The pan speed is the world
 *   size of a pixel at the depth of the point grabbed (raycast), else at the
 *   orbit target's depth, so the grabbed point stays under the cursor.
 * - The wheel zooms towards the point under the cursor: camera and target are
 *   scaled about that point by a factor per wheel step. Scaling is
 *   multiplicative, so there is no minimum distance: 1 m → 1e12 m → 1e-12 m are
 *   all reachable. Without a surface under the cursor, the point on the cursor
 *   ray at the orbit target's depth is used.
 *
 * - With the keyboard, while the viewport has the focus: the arrow keys orbit
 *   (KEY_ORBIT_RAD a press), Shift+arrows pan (KEY_PAN_PX of the screen at the
 *   depth of the surface at the centre), + and − zoom towards the surface at the
 *   centre as the wheel does (KEY_ZOOM_FACTOR a press). These keys are taken
 *   before the editor's global shortcuts (which step keyframes and frames with
 *   the arrows elsewhere).
 *
 * A press that moves less than CLICK_SLOP_PX is reported as a click instead.
 *
 * Precision: the view is the orbit target plus the eye's offset from it, and the offset
 * is the state — orbit rotates it, zoom scales it, pan keeps it — so it keeps full
 * relative precision at any zoom (an eye 1e-12 from a target at 1.2 would keep only four
 * digits of the offset as an absolute position). The camera's position is derived from
 * them, and its orientation is built from the offset, never from two absolute points.
 */

import * as THREE from 'three';

/** Pointer travel (CSS px) below which a press counts as a click. */
const CLICK_SLOP_PX = 4;
/** Orbit angle per CSS pixel of drag (radians). */
const ORBIT_RAD_PER_PX = 0.006;
/** Zoom exponent per wheel delta unit: factor = exp(delta · ZOOM_PER_DELTA). */
const ZOOM_PER_DELTA = 0.0022;
/** Orbit angle per arrow-key press (radians): 5°. */
const KEY_ORBIT_RAD = Math.PI / 36;
/** Pan per Shift+arrow press, as CSS pixels of the viewport at the depth of the surface at the centre. */
const KEY_PAN_PX = 40;
/** Zoom factor per + press (− divides by it): the distance shrinks by 20 %. */
const KEY_ZOOM_FACTOR = 0.8;
/** Keep the view direction this far (cosine) from the world up to avoid flipping over the pole. */
const MAX_UP_COSINE = 0.995;

export interface NavigationHooks {
  /** Surface point under the given normalised device coordinates, or null. */
  pick(ndc: THREE.Vector2): THREE.Vector3 | null;
  /** The camera moved. */
  changed(): void;
  /** A click (press and release without dragging). */
  click(ndc: THREE.Vector2, event: PointerEvent): void;
  /** When true for a pointerdown, navigation ignores the press (e.g. the gizmo took it). */
  ignorePress(event: PointerEvent): boolean;
}

type DragMode = 'orbit' | 'pan';

const WORLD_UP = new THREE.Vector3(0, 1, 0);
const ORIGIN = new THREE.Vector3();
const SCREEN_CENTRE = new THREE.Vector2(0, 0);
/** Arrow key → the drag direction it stands for (x right, y down, in drag units). */
const ARROW_STEPS: Record<string, readonly [number, number]> = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] };

export class Navigation {
  /** The orbit target (world units). */
  readonly target = new THREE.Vector3();
  /** The eye relative to the target, `eye − target` (world units); the camera looks along `−offset`. */
  readonly offset = new THREE.Vector3(0, 0, 1);
  enabled = true;

  private drag: { mode: DragMode; pointerId: number; startX: number; startY: number; lastX: number; lastY: number; moved: boolean; panDepth: number } | null = null;

  constructor(
    private readonly camera: THREE.PerspectiveCamera,
    private readonly element: HTMLElement,
    private readonly hooks: NavigationHooks,
  ) {
    element.addEventListener('pointerdown', this.onPointerDown);
    element.addEventListener('pointermove', this.onPointerMove);
    element.addEventListener('pointerup', this.onPointerUp);
    element.addEventListener('pointercancel', this.onPointerCancel);
    element.addEventListener('wheel', this.onWheel, { passive: false });
    element.addEventListener('keydown', this.onKeyDown);
    element.addEventListener('contextmenu', (event) => event.preventDefault());
  }

  /** Places the camera at `eye` looking at `poi` with the given up vector; the POI becomes the orbit target. */
  setView(eye: THREE.Vector3, poi: THREE.Vector3, up: THREE.Vector3, fovDeg?: number): void {
    this.setViewOffset(poi, eye.clone().sub(poi), up, fovDeg);
  }

  /** Places the camera at `poi + offset` looking at `poi` with the given up vector; the POI becomes the orbit target. */
  setViewOffset(poi: THREE.Vector3, offset: THREE.Vector3, up: THREE.Vector3, fovDeg?: number): void {
    this.target.copy(poi);
    this.offset.copy(offset);
    this.camera.quaternion.setFromRotationMatrix(new THREE.Matrix4().lookAt(offset, ORIGIN, up));
    this.placeCamera();
    if (fovDeg !== undefined) {
      this.camera.fov = fovDeg;
      this.camera.updateProjectionMatrix();
    }
    this.camera.updateMatrixWorld();
    this.hooks.changed();
  }

  /** Frames a sphere (centre, radius) from a three-quarter view. */
  frameSphere(center: THREE.Vector3, radius: number): void {
    const r = radius > 0 && Number.isFinite(radius) ? radius : 1;
    const distance = r / Math.sin(THREE.MathUtils.degToRad(this.camera.fov) / 2);
    const direction = new THREE.Vector3(1, 0.6, 1.2).normalize();
    this.setView(center.clone().addScaledVector(direction, distance * 1.1), center.clone(), WORLD_UP);
  }

  /** Distance from the camera to the orbit target. */
  targetDistance(): number {
    return this.offset.length();
  }

  /** The camera's position from the target and the offset. */
  private placeCamera(): void {
    this.camera.position.copy(this.target).add(this.offset);
    this.camera.updateMatrixWorld();
  }

  private ndc(event: { clientX: number; clientY: number }): THREE.Vector2 {
    const rect = this.element.getBoundingClientRect();
    return new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
  }

  private forward(): THREE.Vector3 {
    return new THREE.Vector3(0, 0, -1).applyQuaternion(this.camera.quaternion);
  }

  /** Depth (along the view direction) of the surface under the cursor, else of the target. */
  private depthAt(ndc: THREE.Vector2): number {
    const hit = this.hooks.pick(ndc);
    const point = hit ?? this.target;
    const depth = point.clone().sub(this.camera.position).dot(this.forward());
    return depth > 0 ? depth : Math.max(this.targetDistance(), Number.MIN_VALUE);
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    if (!this.enabled || this.drag || this.hooks.ignorePress(event)) return;
    const mode: DragMode = event.button === 1 || event.button === 2 || (event.button === 0 && event.shiftKey) ? 'pan' : 'orbit';
    if (event.button > 2) return;
    this.element.setPointerCapture(event.pointerId);
    this.drag = {
      mode,
      pointerId: event.pointerId,
      startX: event.clientX,
      startY: event.clientY,
      lastX: event.clientX,
      lastY: event.clientY,
      moved: false,
      panDepth: mode === 'pan' ? this.depthAt(this.ndc(event)) : 0,
    };
  };

  private readonly onPointerMove = (event: PointerEvent): void => {
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    const dx = event.clientX - drag.lastX;
    const dy = event.clientY - drag.lastY;
    drag.lastX = event.clientX;
    drag.lastY = event.clientY;
    if (!drag.moved && Math.hypot(event.clientX - drag.startX, event.clientY - drag.startY) < CLICK_SLOP_PX) return;
    drag.moved = true;
    if (drag.mode === 'orbit') this.orbit(dx, dy);
    else this.pan(dx, dy, drag.panDepth);
    this.hooks.changed();
  };

  private readonly onPointerUp = (event: PointerEvent): void => {
    const drag = this.drag;
    if (!drag || event.pointerId !== drag.pointerId) return;
    this.drag = null;
    if (this.element.hasPointerCapture(event.pointerId)) this.element.releasePointerCapture(event.pointerId);
    if (!drag.moved && event.button === 0) this.hooks.click(this.ndc(event), event);
  };

  private readonly onPointerCancel = (): void => {
    this.drag = null;
  };

  private readonly onWheel = (event: WheelEvent): void => {
    if (!this.enabled) return;
    event.preventDefault();
    const unit = event.deltaMode === 1 ? 16 : event.deltaMode === 2 ? 400 : 1;
    const delta = THREE.MathUtils.clamp(event.deltaY * unit, -400, 400);
    this.zoomAt(this.ndc(event), Math.exp(delta * ZOOM_PER_DELTA));
    this.hooks.changed();
  };

  private readonly onKeyDown = (event: KeyboardEvent): void => {
    if (!this.enabled || this.drag || event.ctrlKey || event.metaKey || event.altKey || event.isComposing) return;
    const arrow = ARROW_STEPS[event.key];
    if (arrow) {
      if (event.shiftKey) this.pan(-arrow[0] * KEY_PAN_PX, -arrow[1] * KEY_PAN_PX, this.depthAt(SCREEN_CENTRE));
      else this.orbitBy(-arrow[0] * KEY_ORBIT_RAD, -arrow[1] * KEY_ORBIT_RAD);
    } else if (event.key === '+' || event.key === '=') {
      this.zoomAt(SCREEN_CENTRE, KEY_ZOOM_FACTOR);
    } else if (event.key === '-' || event.key === '_') {
      this.zoomAt(SCREEN_CENTRE, 1 / KEY_ZOOM_FACTOR);
    } else {
      return;
    }
    event.preventDefault();
    this.hooks.changed();
  };

  /** Scales camera and target about the point under `ndc` by `factor` (< 1 zooms in). */
  zoomAt(ndc: THREE.Vector2, factor: number): void {
    const hit = this.hooks.pick(ndc);
    let anchor: THREE.Vector3;
    if (hit) {
      anchor = hit;
    } else {
      const ray = new THREE.Vector3(ndc.x, ndc.y, 0.5).unproject(this.camera).sub(this.camera.position).normalize();
      const forward = this.forward();
      const depth = Math.max(-this.offset.dot(forward), this.targetDistance() * 1e-3);
      anchor = this.camera.position.clone().addScaledVector(ray, depth / Math.max(ray.dot(forward), 1e-6));
    }
    // Camera and target both scale about the anchor, so their difference scales by `factor`.
    this.target.sub(anchor).multiplyScalar(factor).add(anchor);
    this.offset.multiplyScalar(factor);
    this.placeCamera();
  }

  private orbit(dx: number, dy: number): void {
    this.orbitBy(-dx * ORBIT_RAD_PER_PX, -dy * ORBIT_RAD_PER_PX);
  }

  /** Turns the view about the target: `yawAngle` about world up, `pitchAngle` about the camera's right axis (radians). */
  private orbitBy(yawAngle: number, pitchAngle: number): void {
    const yaw = new THREE.Quaternion().setFromAxisAngle(WORLD_UP, yawAngle);
    const right = new THREE.Vector3(1, 0, 0).applyQuaternion(this.camera.quaternion);
    const forward = this.forward();
    const upCos = forward.dot(WORLD_UP);
    // Pole guard: refuse the part of a pitch that would tip the view over straight up/down.
    if ((upCos > MAX_UP_COSINE && pitchAngle > 0) || (upCos < -MAX_UP_COSINE && pitchAngle < 0)) pitchAngle = 0;
    const pitch = new THREE.Quaternion().setFromAxisAngle(right, pitchAngle);
    const rotation = yaw.multiply(pitch);
    this.offset.applyQuaternion(rotation);
    this.camera.quaternion.premultiply(rotation).normalize();
    this.placeCamera();
  }

  private pan(dx: number, dy: number, depth: number): void {
    const rect = this.element.getBoundingClientRect();
    const worldPerPixel = (2 * depth * Math.tan(THREE.MathUtils.degToRad(this.camera.fov) / 2)) / Math.max(rect.height, 1);
    const right = new THREE.Vector3(1, 0, 0).applyQuaternion(this.camera.quaternion);
    const up = new THREE.Vector3(0, 1, 0).applyQuaternion(this.camera.quaternion);
    const move = right.multiplyScalar(-dx * worldPerPixel).addScaledVector(up, dy * worldPerPixel);
    this.target.add(move);
    this.placeCamera();
  }
}
