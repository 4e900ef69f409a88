/**
 * The one registry of editor actions. Toolbar and panel buttons, keyboard
 * shortcuts and the help overlay are all generated from these entries, so a
 * label, shortcut or enabled rule is defined exactly once.
 */

import type { IconName } from '../ui/icons';
import type { Commands } from './commands';
import type { PathCommands } from './pathCommands';
import type { TimingCommands } from './timingCommands';
import type { Playback } from './playback';
import type { EditorIo } from './io/editorIo';
import type { CameraPathImport } from './importPath/cameraPathImport';
import { isTextInput } from '../ui/dom';

export type ActionId =
  | 'add-keyframe' | 'delete-keyframe' | 'duplicate-keyframe' | 'go-to-keyframe' | 'set-to-view' | 'pick-poi'
  | 'previous-keyframe' | 'next-keyframe' | 'play-pause' | 'previous-frame' | 'next-frame' | 'go-to-start' | 'go-to-end'
  | 'loop' | 'camera-view' | 'undo' | 'redo' | 'fix-gaps' | 'frame-scene' | 'frame-path' | 'open-scene' | 'add-to-scene' | 'help' | 'cancel'
  | 'import-json' | 'export-json' | 'export-gltf' | 'export' | 'copy-share-link' | 'render-video' | 'publish'
  | 'import-camera-path' | 'copy-player-link'
  | 'constant-speed' | 'ease-in-out' | 'compare' | 'speed-heatmap';

export type ActionGroup = 'Keyframes' | 'Playback' | 'Edit' | 'View' | 'File';

/** A key combination; `ctrl` also matches ⌘ on macOS. */
export interface KeyBinding {
  key: string;
  ctrl?: boolean;
  shift?: boolean;
}

export interface Action {
  id: ActionId;
  group: ActionGroup;
  /** Accessible name and tooltip; a function when it depends on state (Play/Pause). */
  label: () => string;
  /** Shortcut as shown to users, e.g. "Ctrl+Shift+Z". */
  shortcut?: string;
  keys: KeyBinding[];
  icon?: IconName;
  enabled: () => boolean;
  /**
   * Why the action cannot run in this page at all (e.g. no share server), or null. The button
   * then shows as disabled with this explanation, and a click still runs `perform`, which says it.
   */
  unavailable?: () => string | null;
  /** For toggles: the current state (drives aria-pressed). */
  pressed?: () => boolean;
  perform: () => void;
}

export interface ActionContext {
  commands: Commands;
  paths: PathCommands;
  timing: TimingCommands;
  playback: Playback;
  openScene: () => void;
  /** Add to scene… (a file into the open scene), with why it cannot run now (no scene open), or null. */
  addToScene: { perform: () => void; unavailable: () => string | null };
  io: EditorIo;
  importPath: CameraPathImport;
  openRenderDialog: () => void;
}

const fixed = (text: string) => () => text;

/** Builds the registry for one editor instance. */
export function createActions({ commands, paths, timing: timingCommands, playback, openScene, addToScene, io, importPath, openRenderDialog }: ActionContext): Action[] {
  const editor = commands.editor;
  const hasSelection = () => editor.selected !== undefined;
  const hasKeys = () => editor.doc.keyframes.length > 0;
  const notDragging = () => !editor.history.inTransaction;
  const timing = () => editor.doc.settings.timing;
  return [
    { id: 'add-keyframe', group: 'Keyframes', label: fixed('Add keyframe'), shortcut: 'K', keys: [{ key: 'k' }], icon: 'add', enabled: notDragging, perform: () => commands.addKeyframe() },
    { id: 'delete-keyframe', group: 'Keyframes', label: fixed('Delete keyframe'), shortcut: 'Delete', keys: [{ key: 'Delete' }, { key: 'Backspace' }], icon: 'trash', enabled: () => hasSelection() && notDragging(), perform: () => commands.deleteSelected() },
    { id: 'duplicate-keyframe', group: 'Keyframes', label: fixed('Duplicate keyframe'), shortcut: 'Shift+D', keys: [{ key: 'd', shift: true }], icon: 'duplicate', enabled: () => hasSelection() && notDragging(), perform: () => commands.duplicateSelected() },
    { id: 'go-to-keyframe', group: 'Keyframes', label: fixed('Go to keyframe'), shortcut: 'G', keys: [{ key: 'g' }], icon: 'goTo', enabled: hasSelection, perform: () => commands.goToSelected() },
    { id: 'set-to-view', group: 'Keyframes', label: fixed('Set to current view'), shortcut: 'U', keys: [{ key: 'u' }], icon: 'setView', enabled: () => hasSelection() && notDragging(), perform: () => commands.setSelectedToView() },
    { id: 'pick-poi', group: 'Keyframes', label: fixed('Pick POI'), shortcut: 'P', keys: [{ key: 'p' }], icon: 'target', enabled: () => hasSelection() && notDragging(), pressed: () => editor.state.pickingPoi, perform: () => (editor.state.pickingPoi ? commands.escape() : commands.startPickPoi()) },
    { id: 'previous-keyframe', group: 'Keyframes', label: fixed('Previous keyframe'), shortcut: '←', keys: [{ key: 'ArrowLeft' }], icon: 'prevKey', enabled: hasKeys, perform: () => commands.stepKeyframe(-1) },
    { id: 'next-keyframe', group: 'Keyframes', label: fixed('Next keyframe'), shortcut: '→', keys: [{ key: 'ArrowRight' }], icon: 'nextKey', enabled: hasKeys, perform: () => commands.stepKeyframe(1) },
    { id: 'play-pause', group: 'Playback', label: () => (editor.state.playing ? 'Pause' : 'Play'), shortcut: 'Space', keys: [{ key: ' ' }], enabled: () => playback.canPlay, perform: () => playback.toggle() },
    { id: 'previous-frame', group: 'Playback', label: fixed('Previous frame'), shortcut: 'Shift+←', keys: [{ key: 'ArrowLeft', shift: true }, { key: ',' }], icon: 'stepBack', enabled: hasKeys, perform: () => playback.step(-1) },
    { id: 'next-frame', group: 'Playback', label: fixed('Next frame'), shortcut: 'Shift+→', keys: [{ key: 'ArrowRight', shift: true }, { key: '.' }], icon: 'stepForward', enabled: hasKeys, perform: () => playback.step(1) },
    { id: 'go-to-start', group: 'Playback', label: fixed('Go to start'), shortcut: 'Home', keys: [{ key: 'Home' }], icon: 'toStart', enabled: hasKeys, perform: () => { playback.pause(); editor.setState({ playhead: editor.playbackRange[0] }); } },
    { id: 'go-to-end', group: 'Playback', label: fixed('Go to end'), shortcut: 'End', keys: [{ key: 'End' }], icon: 'toEnd', enabled: hasKeys, perform: () => { playback.pause(); editor.setState({ playhead: editor.playbackRange[1] }); } },
    { id: 'loop', group: 'Playback', label: fixed('Loop'), shortcut: 'L', keys: [{ key: 'l' }], icon: 'loop', enabled: () => true, pressed: () => editor.prefs.loop, perform: () => commands.setPreference('loop', !editor.prefs.loop) },
    { id: 'constant-speed', group: 'Playback', label: fixed('Constant speed'), shortcut: 'T', keys: [{ key: 't' }], enabled: notDragging, pressed: () => timing().mode === 'constant-speed', perform: () => paths.changeSettings({ timing: { mode: timing().mode === 'constant-speed' ? 'keyframes' : 'constant-speed' } }) },
    { id: 'ease-in-out', group: 'Playback', label: fixed('Ease in/out'), shortcut: 'E', keys: [{ key: 'e' }], enabled: () => notDragging() && editor.doc.keyframes.length >= 2, pressed: () => timingCommands.endsEased, perform: () => timingCommands.toggleEndEases() },
    { id: 'compare', group: 'View', label: fixed('Compare'), shortcut: 'M', keys: [{ key: 'm' }], enabled: () => true, pressed: () => editor.prefs.compare, perform: () => commands.setPreference('compare', !editor.prefs.compare) },
    { id: 'speed-heatmap', group: 'View', label: fixed('Speed heatmap'), shortcut: 'H', keys: [{ key: 'h' }], enabled: () => true, pressed: () => editor.prefs.speedHeatmap, perform: () => commands.setPreference('speedHeatmap', !editor.prefs.speedHeatmap) },
    { id: 'camera-view', group: 'View', label: fixed('Camera view'), shortcut: 'C', keys: [{ key: 'c' }], icon: 'camera', enabled: () => true, pressed: () => editor.prefs.cameraView, perform: () => commands.setPreference('cameraView', !editor.prefs.cameraView) },
    { id: 'frame-scene', group: 'View', label: fixed('Frame scene'), shortcut: 'F', keys: [{ key: 'f' }], icon: 'frame', enabled: () => commands.viewport.content !== null, perform: () => commands.viewport.frameContent() },
    { id: 'frame-path', group: 'View', label: fixed('Frame path'), shortcut: 'Shift+F', keys: [{ key: 'f', shift: true }], icon: 'framePath', enabled: () => editor.samples !== null, perform: () => commands.viewport.framePath() },
    { id: 'open-scene', group: 'View', label: fixed('Open scene…'), shortcut: 'O', keys: [{ key: 'o' }], icon: 'open', enabled: notDragging, perform: openScene },
    { id: 'add-to-scene', group: 'View', label: fixed('Add to scene…'), shortcut: 'Shift+O', keys: [{ key: 'o', shift: true }], icon: 'addToScene', enabled: notDragging, unavailable: addToScene.unavailable, perform: addToScene.perform },
    { id: 'undo', group: 'Edit', label: fixed('Undo'), shortcut: 'Ctrl+Z', keys: [{ key: 'z', ctrl: true }], icon: 'undo', enabled: () => editor.history.canUndo && notDragging(), perform: () => commands.undo() },
    { id: 'redo', group: 'Edit', label: fixed('Redo'), shortcut: 'Ctrl+Shift+Z', keys: [{ key: 'z', ctrl: true, shift: true }, { key: 'y', ctrl: true }], icon: 'redo', enabled: () => editor.history.canRedo && notDragging(), perform: () => commands.redo() },
    { id: 'fix-gaps', group: 'Edit', label: fixed('Fix gaps'), keys: [], icon: 'fix', enabled: () => editor.gaps.length > 0 && notDragging(), perform: () => paths.fixGaps() },
    { id: 'help', group: 'View', label: fixed('Keyboard shortcuts'), shortcut: '?', keys: [{ key: '?', shift: true }, { key: '?' }], icon: 'help', enabled: () => true, pressed: () => editor.state.helpOpen, perform: () => editor.setState({ helpOpen: !editor.state.helpOpen }) },
    { id: 'import-json', group: 'File', label: fixed('Import JSON'), shortcut: 'Ctrl+O', keys: [{ key: 'o', ctrl: true }], icon: 'upload', enabled: notDragging, perform: () => io.files.chooseImport() },
    { id: 'export-json', group: 'File', label: fixed('Export JSON'), shortcut: 'Ctrl+S', keys: [{ key: 's', ctrl: true }], icon: 'download', enabled: notDragging, perform: () => io.files.exportJson() },
    { id: 'export-gltf', group: 'File', label: fixed('Export glTF'), keys: [], icon: 'download', enabled: () => notDragging() && io.canExportPath(), perform: () => io.exportGltf() },
    { id: 'export', group: 'File', label: fixed('Export…'), shortcut: 'Ctrl+E', keys: [{ key: 'e', ctrl: true }], enabled: () => notDragging() && io.canExportPath(), perform: () => io.openExportDialog() },
    { id: 'render-video', group: 'File', label: fixed('Render video'), keys: [], icon: 'render', enabled: () => notDragging() && io.canExportPath(), perform: openRenderDialog },
    { id: 'publish', group: 'File', label: fixed('Publish'), keys: [], icon: 'publish', enabled: notDragging, unavailable: () => io.publisher.unavailableReason(), perform: () => void io.publisher.publish() },
    { id: 'copy-share-link', group: 'File', label: fixed('Copy share link'), keys: [], icon: 'link', enabled: notDragging, perform: () => void io.shares.copy() },
    { id: 'import-camera-path', group: 'File', label: fixed('Import camera path…'), keys: [], icon: 'importPath', enabled: () => notDragging() && editor.core !== null, perform: () => importPath.choose() },
    { id: 'copy-player-link', group: 'File', label: fixed('Copy player link'), keys: [], icon: 'player', enabled: () => notDragging() && editor.doc.keyframes.length >= 2, perform: () => void io.shares.copy('player') },
    { id: 'cancel', group: 'Edit', label: fixed('Cancel drag / pick / close'), shortcut: 'Esc', keys: [{ key: 'Escape' }], enabled: () => true, perform: () => commands.escape() },
  ];
}

function matches(binding: KeyBinding, event: KeyboardEvent): boolean {
  const ctrl = event.ctrlKey || event.metaKey;
  if (Boolean(binding.ctrl) !== ctrl) return false;
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  if (binding.key === '?') return event.key === '?';
  if (Boolean(binding.shift) !== event.shiftKey) return false;
  return key === binding.key;
}

const KEY_NAMES: Record<string, string> = { ' ': 'Space', ArrowLeft: '←', ArrowRight: '→', ArrowUp: '↑', ArrowDown: '↓', Escape: 'Esc' };

/** A binding as shown to users ("Ctrl+Shift+Z", "Shift+←", "Space"); `?` is shown alone whatever Shift it takes. */
export function bindingLabel(binding: KeyBinding): string {
  const name = KEY_NAMES[binding.key] ?? (binding.key.length === 1 ? binding.key.toUpperCase() : binding.key);
  if (binding.key === '?') return '?';
  return [binding.ctrl ? 'Ctrl' : '', binding.shift ? 'Shift' : '', name].filter(Boolean).join('+');
}

/** Every key combination of an action, as shown to users, without repeats. */
export function shortcutLabels(action: Action): string[] {
  return [...new Set(action.keys.map(bindingLabel))];
}

/** The action a key press triggers, if any. */
export function actionForKey(actions: readonly Action[], event: KeyboardEvent): Action | undefined {
  return actions.find((a) => a.keys.some((b) => matches(b, event)));
}

/**
 * Installs the global shortcut handler; text fields keep their keys (Escape still works).
 * `perform` runs the matched action (default: if it is enabled).
 */
export function installShortcuts(actions: readonly Action[], perform: (action: Action) => void = (a) => a.enabled() && a.perform(), target: Window = window): () => void {
  const onKey = (event: KeyboardEvent) => {
    if (event.defaultPrevented || event.isComposing) return;
    if (isTextInput(event.target) && event.key !== 'Escape') return;
    const focused = event.target instanceof HTMLElement ? event.target : null;
    if (focused?.closest('[role="dialog"]') && event.key !== 'Escape') return;
    // A focused button or checkbox already handles Space/Enter itself (the Time slider does not: Space plays there too).
    const toggles = focused?.tagName === 'BUTTON' || (focused instanceof HTMLInputElement && (focused.type === 'checkbox' || focused.type === 'radio'));
    if (toggles && (event.key === ' ' || event.key === 'Enter')) return;
    const action = actionForKey(actions, event);
    if (!action) return;
    event.preventDefault();
    perform(action);
  };
  target.addEventListener('keydown', onKey);
  return () => target.removeEventListener('keydown', onKey);
}
