/**
 * `window.__optflowcamTest`: a small, typed, finite surface for e2e tests and
 * the benchmark. It reads state and runs one measured workload; it never
 * offers a way around the UI for the things tests must do as a user.
 */

import * as THREE from 'three';
import { eyeOf, keyframeFromView, type CameraDocument, type Keyframe } from '../../headless/model/document';
import { projectToPixels } from '../render/overlays/screenScale';
import type { Gap } from '../../headless/core/index';
import type { Editor } from './editor';
import type { Commands } from './commands';
import type { EditorAnalysis } from './speed/installAnalysis';
import type { PlotState } from './speed/analysisPanel';
import type { Method } from '../../headless/model/document';

/** What the test API reads, once the editor has started. */
export interface TestTargets {
  editor: Editor;
  commands: Commands;
  analysis: EditorAnalysis;
}

/** One summary line: metric length (metric units), max/min speed ratio over the trimmed range, speeds (metric units / s). */
export interface SpeedSummaryEntry {
  method: Method;
  /** The document's method (the main path). */
  current: boolean;
  length: number;
  ratio: number;
  maxSpeed: number;
  minSpeed: number;
}

export interface OptFlowCamTestApi {
  /** Resolves when the editor has started (rejects if startup failed). */
  ready: Promise<void>;
  /** The current document (a JSON copy). */
  document(): CameraDocument;
  /** The display samples (stride 13, equal playback steps, time = playback time) as a plain array; [] without a path. */
  samples(): number[];
  /** The gaps found on the current path. */
  gaps(): Gap[];
  /** Playhead (s), playing flag and selected keyframe id. */
  state(): { playhead: number; playing: boolean; selectedId: string | null; sampleCount: number };
  /** Where a world point appears in the page (CSS px, client coordinates); null when behind the camera. */
  screenPosition(point: [number, number, number]): { x: number; y: number } | null;
  /** Navigation camera position and orbit target (scene units). */
  view(): { eye: [number, number, number]; target: [number, number, number] };
  /**
   * Simulates live edits of the middle keyframe of a benchmark path (default:
   * 20 keyframes sampled at 2000 samples) through the gizmo's code path
   * (history.update → path edit in the core → re-sampling → path buffers):
   * `n` measurements of `batch` moves each, returning the mean ms per move of
   * each measurement (performance.now; batches make the coarse browser timer
   * fine enough). The editor's document and history are restored after.
   */
  measureDragUpdate(n: number, options?: DragBenchmark): number[];
  /** The summary lines shown next to the speed plot: the current path, and every method while Compare is on. */
  speedSummary(): SpeedSummaryEntry[];
  /** What the speed plot was last given: series, playhead (playback s), keyframe markers, time range. */
  plotState(): PlotState;
  /** Methods drawn as ghost paths in the viewport. */
  ghostMethods(): Method[];
  /** Image-flow speed at each display sample (metric units per playback second); [] without a path. */
  displaySpeeds(): number[];
}

declare global {
  interface Window {
    __optflowcamTest?: OptFlowCamTestApi;
  }
}

/** Keyframe count and sample count of the default benchmark path. */
export const BENCH_KEYFRAMES = 20;
export const BENCH_SAMPLES = 2000;

/** The drag benchmark's path size and how many moves one measurement times. */
export interface DragBenchmark {
  keyframes?: number;
  samples?: number;
  batch?: number;
}

/** A deterministic path of `count` keyframes 1.5 s apart: a rising helix around the origin, POIs near the centre. */
export function benchmarkKeyframes(count = BENCH_KEYFRAMES): Keyframe[] {
  return Array.from({ length: count }, (_, i) => {
    const a = (i / BENCH_KEYFRAMES) * Math.PI * 3;
    const r = 6 + 2 * Math.sin(i * 0.7);
    const view = keyframeFromView({
      eye: [r * Math.cos(a), 1.5 + 0.25 * i, r * Math.sin(a)],
      poi: [Math.cos(a * 1.3), 0.5, Math.sin(a * 0.7)],
      up: [0, 1, 0],
      fov: 45 + (i % 4) * 3,
    });
    return { id: `bench${i}`, time: i * 1.5, ...view, origin: 'user' };
  });
}

export function installTestApi(ready: Promise<void>, getEditor: () => TestTargets | null): void {
  const need = () => {
    const e = getEditor();
    if (!e) throw new Error('The editor has not started.');
    return e;
  };
  window.__optflowcamTest = {
    ready,
    document: () => JSON.parse(JSON.stringify(need().editor.doc)) as CameraDocument,
    samples: () => Array.from(need().editor.samples ?? []),
    gaps: () => need().editor.gaps.map((g) => ({ ...g })),
    state: () => {
      const { editor } = need();
      return { playhead: editor.state.playhead, playing: editor.state.playing, selectedId: editor.state.selectedId, sampleCount: (editor.samples?.length ?? 0) / 13 };
    },
    view: () => {
      const { commands } = need();
      const c = commands.viewport.camera.position;
      const t = commands.viewport.navigation.target;
      return { eye: [c.x, c.y, c.z], target: [t.x, t.y, t.z] };
    },
    screenPosition: (point) => {
      const { viewport } = need().commands;
      const rect = viewport.canvas.getBoundingClientRect();
      const p = projectToPixels(viewport.camera, new THREE.Vector3(...point), rect.width, rect.height);
      return p ? { x: rect.left + p.x, y: rect.top + p.y } : null;
    },
    speedSummary: () =>
      need().analysis.panel.summaries().map(({ method, current, summary }) => ({ method, current, length: summary.length, ratio: summary.ratio, maxSpeed: summary.maxSpeed, minSpeed: summary.minSpeed })),
    plotState: () => need().analysis.panel.plotState(),
    ghostMethods: () => need().analysis.ghosts.methods,
    displaySpeeds: () => Array.from(need().analysis.analysis.currentCurve()?.speeds ?? []),
    measureDragUpdate: (n: number, options: DragBenchmark = {}) => {
      const { editor, commands } = need();
      const count = Math.max(1, Math.min(10000, Math.floor(n)));
      const batch = Math.max(1, Math.min(1000, Math.floor(options.batch ?? 1)));
      const previous = editor.doc;
      const previousSelection = editor.state.selectedId;
      const keys = benchmarkKeyframes(Math.max(3, Math.min(1000, Math.floor(options.keyframes ?? BENCH_KEYFRAMES))));
      editor.sampleCountOverride = Math.max(2, Math.min(1_000_000, Math.floor(options.samples ?? BENCH_SAMPLES)));
      const times: number[] = [];
      try {
        editor.history.replace('Benchmark path', { ...previous, keyframes: keys });
        const key = keys[Math.floor(keys.length / 2)]!;
        const eye = eyeOf(key);
        editor.setState({ selectedId: key.id, gizmoHandle: 'eye' });
        commands.gizmoBegin('eye');
        let move = 0;
        for (let i = 0; i < count; i++) {
          const start = performance.now();
          for (let j = 0; j < batch; j++, move++) {
            commands.gizmoMove('eye', [eye[0] + 0.01 * ((move % 200) + 1), eye[1], eye[2] - 0.005 * ((move % 200) + 1)]);
          }
          times.push((performance.now() - start) / batch);
        }
        commands.gizmoCancel();
      } finally {
        editor.sampleCountOverride = null;
        if (editor.history.inTransaction) editor.history.cancel();
        editor.history.undo();
        if (editor.doc !== previous) editor.history.replace('Restore after benchmark', previous);
        editor.setState({ selectedId: previousSelection });
      }
      return times;
    },
  };
}
