/**
 * The player: a shot (a camera document and its scene) in a full-window camera view with
 * play/pause and a time slider — no editing panels — and one button, "Open in editor".
 *
 * Entry for every page that plays a shot (`?player#doc=…` share links, web/browser/player/
 * playerPage.ts; `/s/<id>?player` links of the share server): `startPlayer(host, options)`
 * takes the document as web/headless/model's parseDocument returns it, and for a document made for
 * a scene file that file (a File, or a URL to fetch). The camera is exactly the editor's
 * camera view and the exporters' frames: the wasm core samples the path at the playback time
 * through the document's time warp (web/headless/analysis/timing.ts), the sample's eye, quaternion
 * and vertical FOV drive a three.js camera at the document's aspect, letterboxed in the
 * window, with the editor's log depth and per-frame clip planes.
 */
import { loadCore, type Core } from '../../headless/core/index';
import { buildTimeWarp, samplePlayback, type TimeWarp } from '../../headless/analysis/timing';
import type { CameraDocument } from '../../headless/model/document';
import { encodeShareFragment } from '../../headless/export/share';
import { createRenderer, updateClipPlanes } from '../render/index';
import * as THREE from 'three';
import { el } from '../ui/dom';
import { UserFacingError } from '../ui/errorCard';
import { icon } from '../ui/icons';
import { CameraViewInset, type InsetRect } from '../render/overlays/cameraViewInset';
import { poseFromSample } from '../render/shotCamera';
import { playerScene } from './playerScene';

export interface PlayerOptions {
  document: CameraDocument;
  /** The scene file a document with `scene.kind === 'file'` was made for, as a File or a URL. */
  scene?: File | string | null;
  /** The files added to the scene (`scene.parts`), each a File or a URL; each is checked against the SHA-256 the document names. */
  parts?: readonly (File | string)[];
  /**
   * Where "Open in editor" goes. Default: this page's address without `?player`, with the
   * document as a share fragment (the editor asks before replacing autosaved work). A
   * share server passes its `/s/<id>`; null hides the button.
   */
  editorUrl?: string | null;
}

export interface PlayerHandle {
  /** Playback time, seconds (the document's first to last keyframe time). */
  readonly time: number;
  readonly playing: boolean;
  play(): void;
  pause(): void;
  seek(time: number): void;
  dispose(): void;
}

/** The editor's background colour (the camera view shows the scene on it). */
const BACKGROUND = 0x24272d;

/** CSS px between the bottom of the picture and the top of the control bar. */
const CONTROLS_GAP_PX = 8;

type Rect = InsetRect['picture'];

/**
 * Where the letterboxed picture sits in a window of `width × height` CSS px: as large as the
 * shot's aspect allows inside `area` (the window less the safe-area insets and the control
 * bar), centred there, so the controls never cover the picture (a phone held sideways gets a
 * smaller picture above the bar rather than a bar over its bottom).
 */
export function playerLayout(width: number, height: number, aspect: number, area: Rect): InsetRect {
  const pw = Math.max(1, Math.min(area.width, area.height * aspect));
  const ph = pw / aspect;
  return { box: { x: 0, y: 0, width, height }, picture: { x: area.x + (area.width - pw) / 2, y: area.y + (area.height - ph) / 2, width: pw, height: ph } };
}

/** The part of `root` the picture may use: inside `safeArea` (an element inset by the safe-area insets) and above `controls`. */
function pictureArea(root: HTMLElement, safeArea: HTMLElement, controls: HTMLElement): Rect {
  const origin = root.getBoundingClientRect();
  const safe = safeArea.getBoundingClientRect();
  const top = safe.top - origin.top;
  const bottom = Math.min(safe.bottom, controls.getBoundingClientRect().top - CONTROLS_GAP_PX) - origin.top;
  return { x: safe.left - origin.left, y: top, width: safe.width, height: Math.max(1, bottom - top) };
}

/** Lets the page reach under a phone's notch and home indicator (`env(safe-area-inset-*)` then reports them; styles.css keeps the controls clear). */
function coverDisplayCutouts(): void {
  const meta = document.querySelector<HTMLMetaElement>('meta[name="viewport"]');
  if (meta && !meta.content.includes('viewport-fit')) meta.content = `${meta.content}, viewport-fit=cover`;
}

function defaultEditorUrl(doc: CameraDocument): string {
  const url = new URL(window.location.href);
  url.search = '';
  url.hash = encodeShareFragment(doc);
  return url.href;
}

/** Starts the player in `host` (replacing its content). Throws a UserFacingError when nothing can play. */
export async function startPlayer(host: HTMLElement, options: PlayerOptions): Promise<PlayerHandle> {
  const doc = options.document;
  if (doc.keyframes.length < 2) throw new UserFacingError('Nothing to play', `The shot has ${doc.keyframes.length} keyframe(s); a camera path needs at least 2.`, 'Open it in the editor and add keyframes.');
  let core: Core;
  try {
    core = await loadCore();
  } catch (error) {
    throw new UserFacingError('The player could not start', (error as Error).message, 'Reload the page. From source, start it with npm start so the WebAssembly core is built.');
  }
  const canvas = el('canvas', { className: 'player-canvas', 'data-testid': 'player-canvas', 'aria-label': 'Camera view' });
  let renderer: THREE.WebGLRenderer;
  try {
    renderer = createRenderer(canvas);
  } catch (error) {
    throw new UserFacingError('WebGL is not available', `The player needs WebGL (${(error as Error).message}).`, 'Enable hardware acceleration, or try another browser.');
  }
  const warp: TimeWarp = buildTimeWarp(core, doc.keyframes, doc.settings);
  const [start, end] = [warp.start, warp.end];
  const { content, note } = await playerScene(doc, options.scene ?? null, renderer, options.parts ?? []);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  scene.add(content.root);
  const view = new CameraViewInset();

  let time = start;
  let playing = false;
  let frame = 0;
  let last = 0;
  const playButton = el('button', { type: 'button', className: 'btn player-play', 'aria-label': 'Play' });
  const slider = el('input', { type: 'range', min: String(start), max: String(end), step: String(1 / doc.settings.fps), value: String(start), 'aria-label': 'Time' });
  const clock = el('span', { className: 'player-time' });
  const editorUrl = options.editorUrl === undefined ? defaultEditorUrl(doc) : options.editorUrl;
  const openButton = editorUrl ? el('a', { className: 'btn btn-text player-open', href: editorUrl, text: 'Open in editor' }) : null;
  const controls = el('div', { className: 'player-controls', role: 'toolbar', 'aria-label': 'Player' }, playButton, slider, clock, openButton);
  const noteLine = note ? el('p', { className: 'player-note', role: 'note', text: note }) : null;
  const safeArea = el('div', { className: 'player-safe-area', 'aria-hidden': 'true' });
  const root = el('div', { className: 'player' }, canvas, safeArea, noteLine, controls);
  coverDisplayCutouts();
  host.textContent = '';
  host.appendChild(root);

  const render = () => {
    const width = root.clientWidth;
    const height = root.clientHeight;
    renderer.setSize(width, height, false);
    const sample = samplePlayback(core, doc.keyframes, doc.settings, warp, Float64Array.of(time));
    const pose = poseFromSample(sample);
    view.setPose(pose, doc.settings.aspect);
    updateClipPlanes(view.camera, content, Math.max(pose.poiDistance, Number.MIN_VALUE));
    view.render(renderer, scene, height, playerLayout(width, height, doc.settings.aspect, pictureArea(root, safeArea, controls)));
    slider.value = String(time);
    clock.textContent = `${(time - start).toFixed(2)} / ${(end - start).toFixed(2)} s`;
    const label = playing ? 'Pause' : 'Play';
    playButton.setAttribute('aria-label', label);
    playButton.replaceChildren(icon(playing ? 'pause' : 'play', 'fill'));
  };
  // Content that changes by itself (a splat sort finishing) asks for a frame while paused.
  let redrawQueued = false;
  content.setRedraw?.((drawn) => {
    if (drawn !== renderer || playing || redrawQueued) return;
    redrawQueued = true;
    requestAnimationFrame(() => {
      redrawQueued = false;
      if (!playing) render();
    });
  });
  const tick = (now: number) => {
    time = Math.min(end, time + (now - last) / 1000);
    last = now;
    if (time >= end) playing = false;
    render();
    if (playing) frame = requestAnimationFrame(tick);
  };
  const handle: PlayerHandle = {
    get time() {
      return time;
    },
    get playing() {
      return playing;
    },
    play() {
      if (playing) return;
      if (time >= end) time = start;
      playing = true;
      last = performance.now();
      frame = requestAnimationFrame(tick);
      render();
    },
    pause() {
      playing = false;
      cancelAnimationFrame(frame);
      render();
    },
    seek(t: number) {
      time = Math.min(end, Math.max(start, t));
      render();
    },
    dispose() {
      cancelAnimationFrame(frame);
      window.removeEventListener('resize', render);
      window.removeEventListener('keydown', onKey);
      content.dispose();
      renderer.dispose();
      root.remove();
    },
  };
  const onKey = (event: KeyboardEvent) => {
    if (event.key === ' ' && event.target === document.body) {
      event.preventDefault();
      if (playing) handle.pause();
      else handle.play();
    }
  };
  playButton.addEventListener('click', () => (playing ? handle.pause() : handle.play()));
  slider.addEventListener('input', () => {
    const t = Number(slider.value);
    playing = false;
    cancelAnimationFrame(frame);
    handle.seek(t);
  });
  window.addEventListener('resize', render);
  window.addEventListener('keydown', onKey);
  render();
  return handle;
}
