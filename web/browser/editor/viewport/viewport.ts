/**
 * The main 3D viewport: renderer, scene, navigation camera, editing overlays
 * (paths, keyframe glyphs, gizmo, playhead camera) and the camera-view inset.
 * Rendering is on demand (one frame per `requestRender`), continuous only while
 * something animates.
 */

import * as THREE from 'three';
import type { SceneContent } from '../../render/scenes/sceneContent';
import { CombinedScene } from '../../render/scenes/combinedScene';
import { SHOT_BACKGROUND, updateClipPlanes } from '../../render/index';
import type { Editor, GizmoHandle } from '../editor';
import { el } from '../../ui/dom';
import { eyeOf, type CameraView, type KeyframeCamera, type Vec3 } from '../../../headless/model/document';
import { Navigation } from './navigation';
import { pickSurface, pickTarget, type PickedTarget } from './picking';
import { KeyframeGlyphs, GLYPH_COLORS, frustumGeometry } from '../../render/overlays/keyframeGlyphs';
import { KeyframeGizmo } from './keyframeGizmo';
import { PathOverlay } from '../../render/overlays/pathOverlay';
import { CameraViewInset, insetLayout } from '../../render/overlays/cameraViewInset';
import { poseFromSample } from '../../render/shotCamera';
import { worldPerPixelAt } from '../../render/overlays/screenScale';
import { sampleCount, sampleOffset } from '../../../headless/core/layout';
import { SafeFrameOutline, safeFrameLayout, type SafeFrame } from './safeFrame';
import { findEyeCollisions } from './collisions';

/** Quiet time after a change before the eye path is checked against the scene, ms. */
const COLLISION_SEARCH_DELAY_MS = 250;

export interface ViewportHandlers {
  selectKeyframe(id: string): void;
  pickPoi(point: Vec3): void;
  gizmoBegin(handle: GizmoHandle): void;
  gizmoMove(handle: GizmoHandle, position: Vec3): void;
  gizmoCommit(): void;
  gizmoCancel(): void;
}

/** An extra overlay drawn in the main view only (not in the camera view), updated every frame. */
export interface OverlayLayer {
  readonly object: THREE.Object3D;
  update(camera: THREE.PerspectiveCamera, heightPx: number): void;
}

const toVec3 = (v: THREE.Vector3): Vec3 => [v.x, v.y, v.z];

export class Viewport {
  readonly element: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(50, 1, 0.01, 1000);
  readonly navigation: Navigation;
  readonly glyphs: KeyframeGlyphs;
  readonly gizmo: KeyframeGizmo;
  readonly paths: PathOverlay;
  readonly inset = new CameraViewInset();
  private readonly safeFrame = new SafeFrameOutline();
  private safeFrameOverride: SafeFrame | null | undefined = undefined;
  content: SceneContent | null = null;

  private readonly overlays = new THREE.Group();
  private readonly layers: OverlayLayer[] = [];
  private readonly playheadGlyph: THREE.LineSegments;
  private readonly insetFrame: HTMLElement;
  private readonly insetCaption: HTMLElement;
  private renderQueued = false;
  /** Glyphs, gizmo and gap markers must be rebuilt from the editor before the next draw. */
  private syncNeeded = true;
  private glyphKey: unknown[] = [];

  constructor(
    readonly host: HTMLElement,
    readonly renderer: THREE.WebGLRenderer,
    private readonly editor: Editor,
    private readonly handlers: ViewportHandlers,
  ) {
    this.canvas = renderer.domElement;
    this.canvas.setAttribute('data-testid', 'viewport-canvas');
    this.canvas.setAttribute('aria-label', '3D viewport: drag to orbit, right-drag or Shift-drag to pan, wheel to zoom');
    this.canvas.tabIndex = 0;
    const labelLayer = el('div', { className: 'label-layer' });
    this.insetCaption = el('span', { className: 'inset-caption' });
    this.insetFrame = el('div', { className: 'inset-frame', 'data-testid': 'camera-view-inset', hidden: true }, this.insetCaption, this.safeFrame.element);
    this.element = el('div', { className: 'viewport' }, this.canvas, labelLayer, this.insetFrame);
    host.appendChild(this.element);

    this.scene.background = new THREE.Color(SHOT_BACKGROUND);
    this.overlays.name = 'editor-overlays';
    this.scene.add(this.overlays);

    this.paths = new PathOverlay();
    this.overlays.add(this.paths.group);
    this.glyphs = new KeyframeGlyphs(labelLayer, (id) => handlers.selectKeyframe(id));
    this.overlays.add(this.glyphs.group);
    this.playheadGlyph = new THREE.LineSegments(frustumGeometry(40, 16 / 9), new THREE.LineBasicMaterial({ color: GLYPH_COLORS.playhead, depthTest: false, transparent: true, toneMapped: false }));
    this.playheadGlyph.renderOrder = 11;
    this.playheadGlyph.visible = false;
    this.overlays.add(this.playheadGlyph);

    // The gizmo listens first, so navigation can see that it took the press.
    this.gizmo = new KeyframeGizmo(this.camera, this.canvas, this.scene, {
      begin: (h) => handlers.gizmoBegin(h),
      move: (h, p) => handlers.gizmoMove(h, p),
      commit: () => handlers.gizmoCommit(),
      cancel: () => handlers.gizmoCancel(),
    });
    this.gizmo.controls.addEventListener('change', () => this.requestRender());
    // A cancelled pointer (touch taken over, window lost) discards the drag like Escape.
    this.canvas.addEventListener('pointercancel', () => this.gizmo.cancel());

    this.navigation = new Navigation(this.camera, this.canvas, {
      pick: (ndc) => pickSurface(this.content, this.camera, ndc, this.canvas.clientHeight),
      changed: () => this.requestRender(),
      click: (ndc, event) => this.onClick(ndc, event),
      ignorePress: (event) => this.gizmo.hovered || this.gizmo.dragging || (event.button === 0 && this.editor.state.pickingPoi),
    });
    this.canvas.addEventListener('pointerdown', (event) => {
      if (event.button === 0 && this.editor.state.pickingPoi) this.onClick(this.ndcOf(event), event);
    });

    new ResizeObserver(() => this.requestRender()).observe(this.element);
    editor.onSampled((reason) => {
      // A one-keyframe change rewrote only part of the samples: update only that part of the buffers.
      this.paths.setSamples(editor.samples, editor.samplesChange);
      // Collision search waits for the end of a drag, and for the user to pause.
      if (reason !== 'update') this.scheduleCollisionSearch();
      this.requestRender();
    });
    editor.onRefresh(() => {
      this.syncNeeded = true;
      this.requestRender();
    });
    this.paths.setSamples(editor.samples);
  }

  private collisionTimer: ReturnType<typeof setTimeout> | undefined;

  /** Finds where the eye path passes through the scene's geometry, shortly after the last change. */
  private scheduleCollisionSearch(): void {
    clearTimeout(this.collisionTimer);
    this.collisionTimer = setTimeout(() => {
      const { samples } = this.editor;
      const found = samples && this.content ? findEyeCollisions(samples, this.content.root) : [];
      this.editor.setCollisions(found);
      this.paths.setCollisions(found.map((c) => c.point));
      this.requestRender();
    }, COLLISION_SEARCH_DELAY_MS);
  }

  /** Adds an overlay (e.g. ghost paths) to the main view; it is hidden in the camera view like the paths. */
  addLayer(layer: OverlayLayer): void {
    this.layers.push(layer);
    this.overlays.add(layer.object);
    this.requestRender();
  }

  /** What content calls when its picture changed by itself: a redraw, when it is this canvas's renderer that changed. */
  private readonly redrawFor = (renderer: THREE.WebGLRenderer): void => {
    if (renderer === this.renderer) this.requestRender();
  };

  /** Replaces the scene content (the previous one is removed and disposed) and frames it. */
  setContent(content: SceneContent, frame = true): void {
    if (this.content) {
      this.scene.remove(this.content.root);
      this.content.dispose();
    }
    this.content = content;
    content.setRedraw?.(this.redrawFor);
    this.scene.add(content.root);
    if (frame) this.frameContent();
    // Panels that depend on what the scene holds ("Point size" for point clouds) look again.
    this.contentChanged();
  }

  /**
   * Adds `part` to the scene on screen under `key`, in the same world (Add to scene…): the
   * content becomes a CombinedScene on the first part. Not framed; the viewport only redraws.
   */
  addPart(key: string, part: SceneContent): void {
    const current = this.content;
    if (!current) throw new Error('There is no scene to add to.');
    let combined: CombinedScene;
    if (current instanceof CombinedScene) combined = current;
    else {
      this.scene.remove(current.root);
      combined = new CombinedScene(current);
      this.content = combined;
      combined.setRedraw(this.redrawFor);
      this.scene.add(combined.root);
    }
    combined.add(key, part);
    this.contentChanged();
  }

  /** Removes (and disposes) the added part `key`; false when the scene has no such part. */
  removePart(key: string): boolean {
    if (!(this.content instanceof CombinedScene) || !this.content.remove(key)) return false;
    this.contentChanged();
    return true;
  }

  /** The keys of the parts added to the scene on screen, in the order added. */
  partKeys(): string[] {
    return this.content instanceof CombinedScene ? this.content.addedKeys : [];
  }

  private contentChanged(): void {
    this.scheduleCollisionSearch();
    this.requestRender();
    this.editor.requestRefresh();
  }

  frameContent(): void {
    if (!this.content) return;
    const b = this.content.focus ?? this.content.bounds;
    this.navigation.frameSphere(new THREE.Vector3(...b.center), b.radius);
  }

  /** Frames the bounding sphere of the sampled eye and POI paths. */
  framePath(): void {
    const samples = this.editor.samples;
    if (!samples) return;
    const points: THREE.Vector3[] = [];
    for (let i = 0; i < sampleCount(samples); i++) {
      points.push(new THREE.Vector3().fromArray(samples, sampleOffset(i, 'eye')), new THREE.Vector3().fromArray(samples, sampleOffset(i, 'poi')));
    }
    const sphere = new THREE.Sphere().setFromPoints(points);
    this.navigation.frameSphere(sphere.center, sphere.radius);
  }

  /**
   * The current view as keyframe fields; the POI is depth-picked at the screen centre, else
   * the orbit target. The eye offset comes from the navigation's own offset, `(target − poi)
   * + (eye − target)`, so it keeps full precision when the view is 1e-12 from a surface.
   */
  captureView(): KeyframeCamera {
    const { target, offset } = this.navigation;
    const hit = pickSurface(this.content, this.camera, new THREE.Vector2(0, 0), this.canvas.clientHeight);
    const poi = hit ?? target.clone();
    const eyeOffset = target.clone().sub(poi).add(offset);
    const up = new THREE.Vector3(0, 1, 0).applyQuaternion(this.camera.quaternion);
    return { poi: toVec3(poi), eyeOffset: toVec3(eyeOffset), up: toVec3(up), fov: this.camera.fov };
  }

  /** Moves the navigation camera to a look-at view (a scene's initial view). */
  goTo(view: CameraView): void {
    this.navigation.setView(new THREE.Vector3(...view.eye), new THREE.Vector3(...view.poi), new THREE.Vector3(...view.up), view.fov);
  }

  /** Moves the navigation camera to a keyframe's view, its offset unchanged. */
  goToKeyframe(k: KeyframeCamera): void {
    this.navigation.setViewOffset(new THREE.Vector3(...k.poi), new THREE.Vector3(...k.eyeOffset), new THREE.Vector3(...k.up), k.fov);
  }

  requestRender(): void {
    if (this.renderQueued) return;
    this.renderQueued = true;
    requestAnimationFrame(() => {
      this.renderQueued = false;
      this.render();
    });
  }

  private ndcOf(event: { clientX: number; clientY: number }): THREE.Vector2 {
    const rect = this.canvas.getBoundingClientRect();
    return new THREE.Vector2(((event.clientX - rect.left) / rect.width) * 2 - 1, -((event.clientY - rect.top) / rect.height) * 2 + 1);
  }

  /** While set, a click picks a shot target (New shot… → Fly to / Tour) and hands it here instead of selecting. */
  shotPick: ((target: PickedTarget | null, event: PointerEvent) => void) | null = null;

  private onClick(ndc: THREE.Vector2, event: PointerEvent): void {
    const rect = this.canvas.getBoundingClientRect();
    if (this.shotPick) {
      this.shotPick(pickTarget(this.content?.root ?? null, this.camera, ndc), event);
      return;
    }
    if (this.editor.state.pickingPoi) {
      const hit = pickSurface(this.content, this.camera, ndc, this.canvas.clientHeight);
      if (hit) this.handlers.pickPoi(toVec3(hit));
      else this.editor.setStatus('No surface under the cursor — click on the scene geometry, or press Escape to cancel.', 'warning');
      return;
    }
    const id = this.glyphs.pickAt(this.camera, event.clientX - rect.left, event.clientY - rect.top, rect.width, rect.height);
    if (id) this.handlers.selectKeyframe(id);
  }

  /** Rebuilds glyphs and places the gizmo after document or selection changes (right before a draw). */
  private syncWithEditor(): void {
    this.syncNeeded = false;
    const { doc, state } = this.editor;
    const key = [doc.keyframes, doc.settings.aspect, state.selectedId];
    if (key.some((v, i) => v !== this.glyphKey[i])) {
      this.glyphKey = key;
      this.glyphs.setKeyframes(doc.keyframes, doc.settings.aspect, state.selectedId);
    }
    const selected = this.editor.selected;
    const showGizmo = selected && !state.playing && !state.pickingPoi && !this.shotPick;
    this.gizmo.show(showGizmo ? (state.gizmoHandle === 'eye' ? eyeOf(selected) : selected.poi) : null, state.gizmoHandle);
    // Gap times are path times; the display samples are at playback times.
    this.paths.setGaps(this.editor.gaps.map((g) => this.editor.playbackTimeOfPathTime(g.time)), this.editor.samples);
  }

  private resize(): { width: number; height: number } {
    const width = Math.max(1, this.element.clientWidth);
    const height = Math.max(1, this.element.clientHeight);
    const size = this.renderer.getSize(new THREE.Vector2());
    if (size.x !== width || size.y !== height) {
      this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
      this.renderer.setSize(width, height, true);
    }
    if (this.camera.aspect !== width / height) {
      this.camera.aspect = width / height;
      this.camera.updateProjectionMatrix();
    }
    return { width, height };
  }

  private render(): void {
    const { width, height } = this.resize();
    if (this.syncNeeded) this.syncWithEditor();
    const poiDistance = Math.max(this.navigation.targetDistance(), Number.MIN_VALUE);
    if (this.content) updateClipPlanes(this.camera, this.content, poiDistance);
    this.camera.updateMatrixWorld();
    this.updatePlayheadGlyph(height);
    this.paths.update(this.camera, height);
    for (const layer of this.layers) layer.update(this.camera, height);
    this.glyphs.update(this.camera, width, height);
    this.renderer.setScissorTest(false);
    this.renderer.setViewport(0, 0, width, height);
    this.renderer.render(this.scene, this.camera);
    this.renderInset(width, height);
  }

  private updatePlayheadGlyph(height: number): void {
    const sample = this.editor.sampleAt(this.editor.state.playhead);
    this.playheadGlyph.visible = sample !== null;
    if (!sample) return;
    const pose = poseFromSample(sample);
    this.playheadGlyph.position.copy(pose.eye);
    this.playheadGlyph.quaternion.copy(pose.quaternion);
    this.playheadGlyph.scale.setScalar(worldPerPixelAt(this.camera, pose.eye, height) * 26);
  }

  /** The render picture the Render video dialog is set to; null = the document's render settings. */
  setSafeFrameOverride(frame: SafeFrame | null | undefined): void {
    this.safeFrameOverride = frame;
    this.requestRender();
  }

  /** The render's picture when its aspect differs from the document's: the dialog's choice, else the saved render settings. */
  private currentSafeFrame(): SafeFrame | null {
    if (this.safeFrameOverride !== undefined) return this.safeFrameOverride;
    const render = this.editor.doc.render;
    if (!render?.size || render.projection !== 'perspective') return null;
    return { aspect: render.size.width / render.size.height, keep: render.aspectKeep };
  }

  private renderInset(width: number, height: number): void {
    const sample = this.editor.prefs.cameraView ? this.editor.sampleAt(this.editor.state.playhead) : null;
    const docAspect = this.editor.doc.settings.aspect;
    const frame = this.currentSafeFrame();
    const safe = frame && Math.abs(frame.aspect / docAspect - 1) > 1e-3 ? safeFrameLayout(docAspect, frame) : null;
    // With a safe frame the inset shows the union of the document's frame and the render's picture.
    const aspect = safe ? (docAspect * safe.union.width) / safe.union.height : docAspect;
    const layout = insetLayout(width, height, aspect);
    this.insetFrame.hidden = !this.editor.prefs.cameraView;
    if (!this.editor.prefs.cameraView) return;
    const b = layout.box;
    Object.assign(this.insetFrame.style, { left: `${b.x}px`, top: `${b.y}px`, width: `${b.width}px`, height: `${b.height}px` });
    this.insetCaption.textContent = sample ? `Camera · ${this.editor.state.playhead.toFixed(2)} s` : 'Camera view: add two keyframes';
    if (!sample) return;
    const pose = poseFromSample(sample);
    const p = layout.picture;
    this.safeFrame.place(safe ? { x: p.x - b.x - 1, y: p.y - b.y - 1, width: p.width, height: p.height } : null, safe?.picture);
    if (safe) pose.vfovRad = 2 * Math.atan(Math.tan(pose.vfovRad / 2) * safe.union.height);
    this.inset.setPose(pose, aspect);
    if (this.content) updateClipPlanes(this.inset.camera, this.content, Math.max(pose.poiDistance, Number.MIN_VALUE));
    this.withoutEditingOverlays(() => this.inset.render(this.renderer, this.scene, height, layout));
  }

  /**
   * Runs `draw` with the editing overlays (paths, glyphs, playhead camera, extra layers) and
   * the gizmo hidden, so `scene` shows what the shot shows; restores them afterwards.
   */
  withoutEditingOverlays(draw: () => void): void {
    const gizmoVisible = this.gizmo.helper.visible;
    this.overlays.visible = false;
    this.gizmo.helper.visible = false;
    try {
      draw();
    } finally {
      this.overlays.visible = true;
      this.gizmo.helper.visible = gizmoVisible;
    }
  }
}
