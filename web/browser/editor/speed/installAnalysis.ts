/**
 * Wires the speed analysis into the editor: the comparison state, ghost paths in
 * the viewport, the speed heatmap and the speed panel under the timeline.
 * Returns the pieces the composition root places and the test API reads.
 */
import type { Action } from '../actions';
import type { Editor } from '../editor';
import type { Viewport } from '../viewport/viewport';
import { createAnalysisPanel, type AnalysisPanel } from './analysisPanel';
import { GhostPaths } from './ghostPaths';
import { SpeedAnalysis } from './speedAnalysis';
import { installSpeedHeatmap, type SpeedHeatmap } from './speedHeatmap';

export interface EditorAnalysis {
  analysis: SpeedAnalysis;
  ghosts: GhostPaths;
  heatmap: SpeedHeatmap;
  panel: AnalysisPanel;
}

/** `track` is the timeline's track element (the plot's time axis lines up with it). */
export function installAnalysis(editor: Editor, viewport: Viewport, actions: readonly Action[], track: HTMLElement): EditorAnalysis {
  const analysis = new SpeedAnalysis(editor);
  const ghosts = new GhostPaths();
  viewport.addLayer({ object: ghosts.object, update: (camera) => ghosts.update(camera) });
  // First refresh listener of the analysis: the comparison is current before ghosts and plot read it.
  let ghostKey: unknown[] = [];
  editor.onRefresh(() => {
    analysis.update();
    const key = [analysis.version, editor.doc.settings.method];
    if (key.every((v, i) => v === ghostKey[i])) return;
    ghostKey = key;
    ghosts.setCurves(analysis.curves, editor.doc.settings.method);
    viewport.requestRender();
  });
  const heatmap = installSpeedHeatmap(editor, viewport, analysis);
  const panel = createAnalysisPanel(editor, analysis, actions, track);
  return { analysis, ghosts, heatmap, panel };
}
