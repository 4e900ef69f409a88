/**
 * Spark's renderers for one three.js scene. Spark draws every `SplatMesh` of a scene through a
 * `SparkRenderer` — a mesh in that scene bound to one WebGLRenderer — which generates the splats
 * relative to the camera (an accumulator anchored at the eye, positions in f64 on the CPU, so a
 * splat far from the origin keeps its precision) and sorts them back to front in a worker,
 * asynchronously. The editor draws the same scene through several renderers and cameras (the
 * viewport, its camera-view inset, the offscreen frame renderer), and a sort is only right for
 * the camera it was made for, so there is one SparkRenderer per (WebGLRenderer, camera) pair,
 * each drawing only for its own pair (`OwnedSparkRenderer`), created the first time that pair
 * draws a splat (`SplatSentinel`, an empty mesh first in the draw order of each splat part).
 *
 * `settle` is the one asynchronous step: it makes the pair's renderer generate for the camera's
 * pose now and resolves once the sort for exactly that pose is displayed — what a rendered
 * frame waits for so that no frame shows the previous frame's order.
 */
import * as THREE from 'three';
import { SparkRenderer } from '@sparkjsdev/spark';

/**
 * A SparkRenderer that draws only when its own WebGLRenderer renders its own camera, with a
 * floating origin. Spark generates each splat's world centre in float32 on the GPU and then
 * subtracts the eye, so at 10⁷ units from the origin centres snap to 1-unit steps. Here every
 * generation runs with the eye moved to the origin: the camera and each splat part's root are
 * shifted by −eye in f64 on the CPU for the duration of Spark's update (`generateAt`), so Spark
 * only ever sees small, camera-relative numbers; the shift each accumulator was made with is
 * kept and applied again while its uniforms are computed for the draw.
 */
class OwnedSparkRenderer extends SparkRenderer {
  /** The world position the eye had when each accumulator was generated (its origin shift). */
  private readonly anchors = new WeakMap<object, THREE.Vector3>();
  private readonly lastEye = new THREE.Vector3(Number.NaN, Number.NaN, Number.NaN);
  private readonly lastDir = new THREE.Vector3();

  constructor(
    renderer: THREE.WebGLRenderer,
    readonly camera: THREE.Camera,
    onDirty: () => void,
  ) {
    // Radial sort (distance from the eye): stable when the camera turns in place.
    super({ renderer, onDirty, sortRadial: true });
    this.name = 'spark-renderer';
    this.frustumCulled = false;
  }

  /** Generates for `camera`'s pose now (forced) and returns Spark's sort promise. */
  generateAt(scene: THREE.Scene, camera: THREE.Camera, force: boolean): Promise<void> {
    camera.updateMatrixWorld();
    const eye = camera.getWorldPosition(new THREE.Vector3());
    const dir = camera.getWorldDirection(new THREE.Vector3());
    const near = (camera as THREE.PerspectiveCamera).near ?? 1;
    const moved = !(eye.distanceTo(this.lastEye) <= MOVE_TOLERANCE * near) || dir.dot(this.lastDir) < TURN_TOLERANCE_COS;
    // Spark's own test is absolute (1e-3 units); scale-free here: relative to the near plane.
    if (force || moved) this.sortedCenter.setScalar(Number.NEGATIVE_INFINITY);
    this.lastEye.copy(eye);
    this.lastDir.copy(dir);
    const before = this.current;
    const pending = withOrigin(scene, camera, eye, () => this.updateInternalPublic(scene, camera, !force));
    if (this.current !== before) this.anchors.set(this.current, eye);
    return pending;
  }

  /** The eye position the displayed accumulator was made at (world). */
  displayAnchor(): THREE.Vector3 | undefined {
    return this.anchors.get(this.display);
  }

  /** The eye position the current (newest) accumulator was made at (world). */
  currentAnchor(): THREE.Vector3 | undefined {
    return this.anchors.get(this.current);
  }

  private updateInternalPublic(scene: THREE.Scene, camera: THREE.Camera, autoUpdate: boolean): Promise<void> {
    // updateInternal is Spark's private update (public `update` forces a generation); it does the
    // generation synchronously and returns the asynchronous sort.
    return (this as unknown as { updateInternal(o: { scene: THREE.Scene; camera: THREE.Camera; autoUpdate: boolean }): Promise<void> }).updateInternal({ scene, camera, autoUpdate });
  }

  override onBeforeRender(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera): void {
    if (renderer !== this.renderer || camera !== this.camera) {
      // Someone else's pass (another canvas or camera): this one draws nothing there.
      (this.geometry as THREE.InstancedBufferGeometry).instanceCount = 0;
      return;
    }
    const frame = renderer.info.render.frame;
    if (this.autoUpdate && frame !== this.lastFrame) void this.generateAt(scene, camera, false);
    // Spark's own update has run (above): its onBeforeRender now only sets the draw's uniforms,
    // with the same shift the displayed splats were generated with.
    this.lastFrame = frame;
    const anchor = this.displayAnchor() ?? camera.getWorldPosition(new THREE.Vector3());
    withOrigin(scene, camera, anchor, () => super.onBeforeRender(renderer, scene, camera));
  }
}

/** Eye movement, relative to the near plane, that counts as a new pose (a new sort). */
const MOVE_TOLERANCE = 1e-4;
/** Cosine of the turn that counts as a new pose (≈ 0.26°). */
const TURN_TOLERANCE_COS = 0.99999;

/**
 * Runs `fn` with the world moved by −`origin` for Spark: the camera and the root of every splat
 * part (the scene's children holding a SplatGenerator) shifted in f64, matrices updated, and
 * restored exactly (saved positions copied back) afterwards.
 */
function withOrigin<T>(scene: THREE.Scene, camera: THREE.Camera, origin: THREE.Vector3, fn: () => T): T {
  // A camera inside the scene graph keeps its world position (no shift; the editor's cameras have no parent).
  if (camera.parent) return fn();
  const roots = splatRoots(scene);
  const saved = roots.map((r) => r.position.clone());
  const cameraPosition = camera.position.clone();
  try {
    for (const r of roots) {
      r.position.sub(origin);
      r.updateMatrixWorld(true);
    }
    camera.position.sub(origin);
    camera.updateMatrixWorld(true);
    return fn();
  } finally {
    roots.forEach((r, i) => {
      r.position.copy(saved[i]!);
      r.updateMatrixWorld(true);
    });
    camera.position.copy(cameraPosition);
    camera.updateMatrixWorld(true);
  }
}

/** The scene's direct children that hold splats (each content root carries a SplatSentinel). */
function splatRoots(scene: THREE.Scene): THREE.Object3D[] {
  const entry = sparksByScene.get(scene);
  const roots = new Set<THREE.Object3D>();
  for (const sentinel of entry?.sentinels ?? []) {
    let node: THREE.Object3D = sentinel;
    while (node.parent && node.parent !== scene) node = node.parent;
    if (node.parent === scene) roots.add(node);
  }
  return [...roots];
}

interface SceneSparks {
  /** The splat parts currently in the scene (the renderers go when the last one does). */
  sentinels: Set<SplatSentinel>;
  renderers: Map<THREE.Camera, OwnedSparkRenderer>;
}

const sparksByScene = new WeakMap<THREE.Scene, SceneSparks>();

function sceneSparks(scene: THREE.Scene): SceneSparks {
  let entry = sparksByScene.get(scene);
  if (!entry) {
    entry = { sentinels: new Set(), renderers: new Map() };
    sparksByScene.set(scene, entry);
  }
  return entry;
}

/** The SparkRenderer for (renderer, camera) in `scene`, made when missing. */
function sparkFor(scene: THREE.Scene, renderer: THREE.WebGLRenderer, camera: THREE.Camera): OwnedSparkRenderer {
  const entry = sceneSparks(scene);
  let spark = entry.renderers.get(camera);
  if (spark && spark.renderer !== renderer) {
    scene.remove(spark);
    spark.dispose();
    spark = undefined;
  }
  if (!spark) {
    spark = new OwnedSparkRenderer(renderer, camera, () => {
      for (const sentinel of entry.sentinels) sentinel.redraw?.(renderer);
    });
    entry.renderers.set(camera, spark);
    scene.add(spark);
  }
  return spark;
}

/**
 * The first thing drawn of a splat part: makes sure the pass's (renderer, camera) has its
 * SparkRenderer. An empty geometry, so it draws nothing itself.
 */
export class SplatSentinel extends THREE.Mesh {
  /** Asks the owner of `renderer`'s canvas for another frame (a sort finished); set by whoever draws on demand. */
  redraw: ((renderer: THREE.WebGLRenderer) => void) | null = null;
  private readonly scenes = new Set<THREE.Scene>();

  constructor() {
    super(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({ colorWrite: false, depthWrite: false }));
    this.name = 'splat-sentinel';
    this.frustumCulled = false;
    this.renderOrder = -Infinity;
  }

  override onBeforeRender(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera): void {
    const entry = sceneSparks(scene);
    entry.sentinels.add(this);
    this.scenes.add(scene);
    if (!entry.renderers.has(camera) || entry.renderers.get(camera)!.renderer !== renderer) {
      sparkFor(scene, renderer, camera);
      // The new renderer joins the next frame's draw list.
      this.redraw?.(renderer);
    }
  }

  /**
   * Resolves when `renderer` drawing `scene` through `camera` shows the splats sorted for the
   * camera's current pose: generates for that pose, waits for the sort of exactly that
   * generation, and for its order to be the one displayed.
   */
  async settle(renderer: THREE.WebGLRenderer, scene: THREE.Scene, camera: THREE.Camera): Promise<void> {
    const entry = sceneSparks(scene);
    entry.sentinels.add(this);
    this.scenes.add(scene);
    const spark = sparkFor(scene, renderer, camera);
    camera.updateMatrixWorld();
    const eye = camera.getWorldPosition(new THREE.Vector3());
    for (let attempt = 0; attempt < SETTLE_ATTEMPTS; attempt++) {
      await spark.generateAt(scene, camera, true);
      // Spark marks "no sort scheduled" with sortTimeoutId === undefined.
      while (spark.sorting || spark.sortDirty || spark.sortTimeoutId !== undefined) await nextTask();
      // A generation is skipped while a sort of an older mapping runs; then try again.
      const anchor = spark.currentAnchor();
      if (spark.display === spark.current && anchor && anchor.equals(eye)) return;
    }
    throw new Error('The splat sort did not settle for this frame.');
  }

  /** Leaves every scene it was drawn in; the last splat part of a scene takes its SparkRenderers along. */
  release(): void {
    for (const scene of this.scenes) {
      const entry = sceneSparks(scene);
      entry.sentinels.delete(this);
      if (entry.sentinels.size === 0) {
        for (const spark of entry.renderers.values()) {
          scene.remove(spark);
          spark.dispose();
        }
        entry.renderers.clear();
      }
    }
    this.scenes.clear();
    this.geometry.dispose();
    (this.material as THREE.Material).dispose();
  }
}

/** Generations tried before settle gives up (each waits for one sort). */
const SETTLE_ATTEMPTS = 8;

const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));
