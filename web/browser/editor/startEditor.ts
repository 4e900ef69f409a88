/**
 * The editor's composition root: builds the layout, creates the renderer,
 * loads the wasm core, restores the autosaved document (or opens the default
 * sample), and wires viewport, panels, actions, autosave and the test API.
 * Failures that leave nothing to work with (no WebGL) throw a
 * UserFacingError, rendered as an error card by runStartup; a core that fails
 * to load leaves a working editor with a clear banner and no paths.
 */

import { createNewShotMenu } from './newShot/newShotMenu';
import './newShot/newShot.css';
import type * as THREE from 'three';
import { createDocument, type CameraDocument } from '../../headless/model/document';
import { Autosave } from '../../headless/model/autosave';
import { loadPreferences, type Preferences } from '../../headless/model/preferences';
import type { Core } from '../../headless/core/index';
import { createRenderer } from '../render/index';
import { DEFAULT_SAMPLE_SCENE_ID, SAMPLE_SCENE_IDS } from '../render/scenes/index';
import { Editor } from './editor';
import { Commands } from './commands';
import { PathCommands } from './pathCommands';
import { TimingCommands } from './timingCommands';
import { Playback } from './playback';
import { createActions, installShortcuts, type ActionId } from './actions';
import { Viewport } from './viewport/viewport';
import { SceneController } from './sceneController';
import { createPointSizeControl } from './panels/pointSizeControl';
import { createScenePartsPanel } from './panels/scenePartsPanel';
import { loadSceneIndex, loadSceneManifest, type SceneListing, type SceneManifest } from '../render/sceneLoading/sceneCatalog';
import { UserFacingError } from '../ui/errorCard';
import { asSentence, errorMessage } from '../../headless/model/errors';
import { el } from '../ui/dom';
import { actionButton, performAction, refreshActionButtons } from './panels/actionButton';
import { createKeyframePanel } from './panels/keyframeList';
import { createInspector } from './panels/inspector';
import { createInterpolationPanel } from './panels/interpolationPanel';
import { createTimeline } from './panels/timeline';
import { createStatusLine } from './panels/statusLine';
import { createAutosaveBanner } from './panels/autosaveBanner';
import { createHelpOverlay } from './dialogs/helpOverlay';
import { createPathPanel } from './panels/pathPanel';
import { installTestApi, type TestTargets } from './testApi';
import { installAnalysis } from './speed/installAnalysis';
import { EditorIo } from './io/editorIo';
import { CameraPathImport } from './importPath/cameraPathImport';
import { AutosaveUi } from './io/autosaveUi';
import { EditorShots } from './renderVideo/editorShots';
import { createSmallScreenNotice } from './smallScreen';
import { openRenderDialog } from './renderVideo/renderDialog';

async function loadCoreOrExplain(): Promise<{ core: Core | null; error: string | null }> {
  try {
    const facade = await import('../../headless/core/index');
    return { core: await facade.loadCore(), error: null };
  } catch (error) {
    console.error(error);
    return { core: null, error: errorMessage(error) };
  }
}

function makeRenderer(): THREE.WebGLRenderer {
  const canvas = document.createElement('canvas');
  try {
    return createRenderer(canvas);
  } catch (error) {
    throw new UserFacingError(
      'WebGL is not available',
      `The 3D viewport needs WebGL, and this browser could not create a WebGL context (${errorMessage(error)}).`,
      'Enable hardware acceleration in the browser settings, or try another browser (Chromium, Firefox, Safari).',
    );
  }
}

interface InitialDocument {
  document: CameraDocument;
  manifest: SceneManifest | null;
  message: { text: string; tone: 'info' | 'warning' | 'error' } | null;
  /** The document is the user's autosaved work (a share link must ask before replacing it). */
  restored?: boolean;
}

async function initialDocument(autosave: Autosave): Promise<InitialDocument> {
  const saved = autosave.load();
  if (saved.kind === 'restored') {
    const scene = saved.document.scene;
    const manifest = scene.kind === 'sample' ? await loadSceneManifest(scene.id).catch(() => null) : null;
    return { document: saved.document, manifest, message: { text: `Restored your autosaved document (${saved.document.keyframes.length} keyframes).`, tone: 'info' }, restored: true };
  }
  const setAside = saved.kind === 'set-aside' || saved.kind === 'held' ? `The autosaved document could not be used: ${saved.reason} Starting from the default scene.` : null;
  try {
    const manifest = await loadSceneManifest(DEFAULT_SAMPLE_SCENE_ID);
    const tone = saved.kind === 'held' ? 'error' : 'warning';
    return { document: { ...manifest.document, scene: { kind: 'sample', id: manifest.id } }, manifest, message: setAside ? { text: setAside, tone } : null };
  } catch (error) {
    const text = `The default scene could not be loaded: ${errorMessage(error)}`;
    return { document: createDocument({ kind: 'none' }), manifest: null, message: { text: setAside ? `${setAside} ${text}` : text, tone: 'error' } };
  }
}

export async function startEditor(host: HTMLElement): Promise<void> {
  let started: TestTargets | null = null;
  let resolveReady!: () => void;
  let rejectReady!: (e: unknown) => void;
  const ready = new Promise<void>((res, rej) => ((resolveReady = res), (rejectReady = rej)));
  ready.catch(() => undefined);
  installTestApi(ready, () => started);
  try {
    started = await build(host);
    resolveReady();
  } catch (error) {
    rejectReady(error);
    throw error;
  }
}

async function build(host: HTMLElement): Promise<TestTargets> {
  const storage = window.localStorage;
  const autosave = new Autosave(storage);
  const renderer = makeRenderer();
  const [{ core, error: coreError }, listings, initial] = await Promise.all([
    loadCoreOrExplain(),
    loadSceneIndex().catch((): SceneListing[] => SAMPLE_SCENE_IDS.map((id) => ({ id, name: id, description: '' }))),
    initialDocument(autosave),
  ]);
  const prefs: Preferences = loadPreferences(storage);
  const editor = new Editor(initial.document, core, coreError, prefs);
  editor.state.playhead = initial.document.keyframes[0]?.time ?? 0;

  // Layout shell.
  // Landmarks: one banner (the toolbar inside it, a header may not be a toolbar itself), the
  // viewport as main, two side panels told apart by name, the timeline and speed regions below.
  const left = el('aside', { className: 'side side-left', 'aria-label': 'Keyframes' });
  const center = el('main', { className: 'center', 'aria-label': 'Viewport' });
  const right = el('aside', { className: 'side side-right', 'aria-label': 'Keyframe and path settings' });
  const toolbar = el('div', { className: 'toolbar', role: 'toolbar', 'aria-label': 'Editor toolbar' });
  const bottom = el('div', { className: 'bottom' });
  const app = el('div', { className: 'app' }, el('header', { className: 'toolbar-banner' }, toolbar), left, center, right, bottom);
  host.textContent = '';
  host.appendChild(app);

  let commands!: Commands;
  const viewport = new Viewport(center, renderer, editor, {
    selectKeyframe: (id) => commands.select(id),
    pickPoi: (p) => commands.pickPoi(p),
    gizmoBegin: (h) => commands.gizmoBegin(h),
    gizmoMove: (h, p) => commands.gizmoMove(h, p),
    gizmoCommit: () => commands.gizmoCommit(),
    gizmoCancel: () => commands.gizmoCancel(),
  });
  commands = new Commands(editor, viewport, storage);
  const paths = new PathCommands(editor);
  const timing = new TimingCommands(editor);
  const playback = new Playback(editor, () => viewport.requestRender());
  const scenes = new SceneController(editor, viewport, app, listings);
  const io = new EditorIo(editor, scenes, listings, app);
  scenes.openDocumentFile = (file) => void io.files.importFile(file);
  const importPath = new CameraPathImport(commands, app);
  scenes.openCameraPathFile = (file) => void importPath.importFile(file);
  scenes.openCameraPathFiles = (files) => void importPath.importFiles(files);
  const shots = new EditorShots(editor, viewport);
  const addToScene = { perform: () => scenes.chooseFileToAdd(), unavailable: () => scenes.parts.unavailableReason() };
  const actions = createActions({ commands, paths, timing, playback, openScene: () => scenes.chooseFile(), addToScene, io, importPath, openRenderDialog: () => openRenderDialog(app, editor, shots) });
  const pointSize = createPointSizeControl(commands, viewport);
  const button = (id: ActionId, text = false, className?: string) => actionButton(actions.find((a) => a.id === id)!, { text, className });

  toolbar.append(
    el('div', { className: 'brand' }, el('span', { className: 'brand-mark', 'aria-hidden': 'true' }), el('h1', { className: 'brand-name', text: 'OptFlowCam' })),
    el('label', { className: 'toolbar-field', for: 'scene-select' }, el('span', { className: 'toolbar-field-name', text: 'Scene' }), scenes.select),
    button('open-scene', true),
    button('add-to-scene', true, 'btn-compact-wide'),
    scenes.fileInput,
    pointSize.element,
    el('span', { className: 'toolbar-sep', 'aria-hidden': 'true' }),
    button('undo'),
    button('redo'),
    el('span', { className: 'toolbar-sep', 'aria-hidden': 'true' }),
    button('add-keyframe', true, 'btn-primary'),
    button('fix-gaps', true, 'btn-warning'),
    createNewShotMenu(editor, viewport, app, center),
    el('span', { className: 'toolbar-spacer' }),
    button('import-json'),
    button('import-camera-path'),
    button('export-json'),
    button('export-gltf', true),
    button('export', true),
    button('render-video'),
    button('copy-share-link'),
    button('copy-player-link'),
    button('publish', true, 'btn-compact'),
    el('span', { className: 'toolbar-sep', 'aria-hidden': 'true' }),
    button('camera-view', true, 'btn-compact'),
    button('frame-scene'),
    button('frame-path'),
    button('help'),
  );
  left.append(createScenePartsPanel(editor, () => (editor.doc.scene.kind === 'file' ? editor.doc.scene.name : io.loader.sceneName(editor.doc.scene)), (sha256) => scenes.parts.remove(sha256)), createKeyframePanel(commands, actions));
  right.append(createInspector(commands, timing), createInterpolationPanel(editor, paths, timing, actions), createPathPanel(editor, paths, app));
  const timeline = createTimeline(commands, playback, actions);
  const analysis = installAnalysis(editor, viewport, actions, timeline.querySelector<HTMLElement>('[data-testid="timeline-track"]')!);
  bottom.append(timeline, analysis.panel.element, createStatusLine(editor));
  app.append(createHelpOverlay(editor, actions), createSmallScreenNotice(() => editor.doc));

  const banners = el('div', { className: 'viewport-banners' });
  const autosaveBanner = createAutosaveBanner();
  banners.append(autosaveBanner.element);
  center.appendChild(banners);
  if (coreError) {
    banners.prepend(
      el(
        'div',
        { className: 'viewport-banner', role: 'alert' },
        el('strong', { text: 'The interpolation core (WebAssembly) failed to load. ' }),
        `${asSentence(coreError)} Keyframes can still be edited and are saved, but paths cannot be computed. Start the editor with npm start (it builds the core), then reload.`,
      ),
    );
  }
  const pickHint = el('div', { className: 'mode-hint', hidden: true, text: 'Click a surface to set the POI · Esc cancels' });
  center.appendChild(pickHint);
  renderer.domElement.addEventListener('webglcontextlost', (event) => {
    event.preventDefault();
    editor.setStatus('The WebGL context was lost (GPU reset). Your work is saved; reload the page to continue.', 'error');
  });

  // Autosave every committed change; while it fails, a banner says so with what the user can do.
  const autosaveUi = new AutosaveUi(autosave, editor, autosaveBanner, () => io.files.exportJson(), app);
  const save = () => autosaveUi.save();
  let previousGapCount = editor.gaps.length;
  let previousSampleError: string | null = null;
  editor.onSampled((reason) => {
    if (reason !== 'update') save();
    if (editor.sampleError && editor.sampleError !== previousSampleError) editor.setStatus(`The path cannot be computed: ${editor.sampleError}`, 'error');
    previousSampleError = editor.sampleError;
    if (reason !== 'update') {
      if (editor.gaps.length > 0 && previousGapCount === 0) editor.setStatus(gapMessage(editor), 'warning');
      previousGapCount = editor.gaps.length;
    }
  });
  editor.onRefresh(() => {
    refreshActionButtons();
    pointSize.refresh();
    pickHint.hidden = !editor.state.pickingPoi;
    center.classList.toggle('picking', editor.state.pickingPoi);
  });

  await scenes.showDocumentScene(initial.manifest?.initialView ?? null);
  scenes.forgetUnusedFiles();
  save();
  installShortcuts(actions, performAction);
  // The startup message keeps the buttons of a failed first save (e.g. an unreadable autosave that could not be backed up).
  if (initial.message) editor.setStatus(initial.message.text, initial.message.tone, autosaveUi.actions());
  else if (editor.gaps.length > 0) editor.setStatus(gapMessage(editor), 'warning');
  else if (!prefs.helpSeen) {
    editor.setStatus('Orbit with drag, pan with right-drag, zoom with the wheel. Press ? for all keyboard shortcuts.');
    commands.setPreference('helpSeen', true);
  }
  void io.shares.openFromLocation(initial.restored === true);
  void io.shots.openFromLocation(initial.restored === true);
  io.shares.listenForHashChanges();
  editor.requestRefresh();
  viewport.requestRender();
  return { editor, commands, analysis };
}

function gapMessage(editor: Editor): string {
  const gaps = editor.gaps;
  const where = gaps.map((g) => `${g.time.toFixed(2)} s`).join(', ');
  return `${gaps.length} gap${gaps.length === 1 ? '' : 's'} in the path at ${where} (marked in yellow). Fix gaps inserts repair keyframes.`;
}
