/**
 * The timeline: transport controls, a ruler, keyframe markers (drag to retime:
 * one undo entry per drag, Escape cancels), gap ticks, and the playhead — an
 * element with role slider named "Time" (arrow keys step one frame).
 *
 * The ruler and playhead are playback time. Markers and gap ticks sit where the
 * camera reaches them in playback (the editor's time warp); a keyframe's hold is
 * a bar after its marker, whose end drags to change it (one undo entry, Escape
 * cancels; the selected keyframe shows a handle even without a hold). Markers
 * drag where a keyframe's place moves one-for-one with its time (keyframe timing
 * without a speed limit, and not inside an eased run); elsewhere their place
 * follows from the path and the inspector sets the time.
 */

import type { Action, ActionId } from '../actions';
import type { Commands } from '../commands';
import type { Playback } from '../playback';
import { keyframeLabels } from '../../../headless/model/document';
import { formatTick, niceTicks, timeTickCount } from '../../../headless/analysis/plotScales';
import { stepFrame, timeToFrame } from '../../../headless/model/time';
import { el, formatSeconds, replaceChildren } from '../../ui/dom';
import { actionButton } from './actionButton';
import { icon } from '../../ui/icons';

const TRANSPORT: ActionId[] = ['go-to-start', 'previous-frame', 'play-pause', 'next-frame', 'go-to-end', 'loop'];
/** Pointer travel (px) below which pressing a marker only selects it. */
const MARKER_DRAG_SLOP_PX = 3;

/** The visible time range: from 0 (or the first key) to a little past the last key, so new keys fit. */
export function visibleRange(first: number, last: number, count: number): [number, number] {
  if (count === 0) return [0, 10];
  const start = Math.min(0, first);
  const span = Math.max(last - start, 1);
  return [start, last + Math.max(1, span * 0.08)];
}


export function createTimeline(commands: Commands, playback: Playback, actions: readonly Action[]): HTMLElement {
  const { editor } = commands;
  const byId = (id: ActionId) => actions.find((a) => a.id === id)!;
  // The readout is as wide as its text at the path's end (hidden sizer in the same grid cell),
  // so the track and the speed plot aligned with it do not shift while the playhead moves.
  const readoutText = el('span', { className: 'time-readout-text' });
  const readoutSizer = el('span', { className: 'time-readout-sizer', 'aria-hidden': 'true' });
  const readout = el('span', { className: 'time-readout' }, readoutText, readoutSizer);
  const ruler = el('div', { className: 'ruler' });
  const markers = el('div', { className: 'markers' });
  const gapTicks = el('div', { className: 'gap-ticks' });
  const span = el('div', { className: 'path-span' });
  const playhead = el('div', { className: 'playhead', role: 'slider', 'aria-label': 'Time', tabindex: 0, 'aria-valuemin': '0', 'aria-valuemax': '0', 'aria-valuenow': '0' });
  const track = el('div', { className: 'track', 'data-testid': 'timeline-track' }, ruler, span, gapTicks, markers, playhead);
  const transport = el('div', { className: 'transport' }, ...TRANSPORT.map((id) => actionButton(byId(id), { className: id === 'play-pause' ? 'btn-play' : undefined })), readout);
  const root = el('section', { className: 'timeline', 'aria-label': 'Timeline' }, transport, track);
  // The play button's icon follows its label.
  const playButton = transport.querySelector<HTMLButtonElement>('[data-action="play-pause"]')!;

  let range: [number, number] = [0, 10];
  const timeAt = (clientX: number) => {
    const rect = track.getBoundingClientRect();
    const f = Math.min(1, Math.max(0, (clientX - rect.left) / Math.max(rect.width, 1)));
    return range[0] + f * (range[1] - range[0]);
  };
  const percent = (t: number) => `${((t - range[0]) / (range[1] - range[0])) * 100}%`;

  // Scrubbing: press on the track (outside markers) and drag.
  track.addEventListener('pointerdown', (event) => {
    if (event.button !== 0 || (event.target as HTMLElement).closest('.marker, .hold-end')) return;
    playback.pause();
    track.setPointerCapture(event.pointerId);
    const move = (e: PointerEvent) => editor.setState({ playhead: timeAt(e.clientX) });
    move(event);
    const up = () => {
      track.removeEventListener('pointermove', move);
      track.removeEventListener('pointerup', up);
      track.removeEventListener('pointercancel', up);
    };
    track.addEventListener('pointermove', move);
    track.addEventListener('pointerup', up);
    track.addEventListener('pointercancel', up);
    playhead.focus();
  });

  playhead.addEventListener('keydown', (event) => {
    const fps = editor.doc.settings.fps;
    const max = Math.max(editor.playbackRange[1], 0);
    let t: number | null = null;
    if (event.key === 'ArrowLeft' || event.key === 'ArrowDown') t = stepFrame(editor.state.playhead, fps, -1, [0, max]);
    else if (event.key === 'ArrowRight' || event.key === 'ArrowUp') t = stepFrame(editor.state.playhead, fps, 1, [0, max]);
    else if (event.key === 'PageDown') t = stepFrame(editor.state.playhead, fps, -fps, [0, max]);
    else if (event.key === 'PageUp') t = stepFrame(editor.state.playhead, fps, fps, [0, max]);
    else if (event.key === 'Home') t = 0;
    else if (event.key === 'End') t = max;
    if (t === null) return;
    event.preventDefault();
    event.stopPropagation();
    playback.pause();
    editor.setState({ playhead: t });
  });

  const startMarkerDrag = (id: string, event: PointerEvent, marker: HTMLElement) => {
    if (event.button !== 0) return;
    event.preventDefault();
    marker.setPointerCapture(event.pointerId);
    const startX = event.clientX;
    let dragging = false;
    const retimable = isRetimable(id);
    // The marker sits at the key's time plus the holds before it; that offset stays during the drag.
    const key = editor.doc.keyframes.find((k) => k.id === id);
    const offset = key ? (editor.playbackTimeOfKey(id) ?? key.time) - key.time : 0;
    const move = (e: PointerEvent) => {
      if (!retimable) return;
      if (!dragging) {
        if (Math.abs(e.clientX - startX) < MARKER_DRAG_SLOP_PX) return;
        dragging = true;
        commands.retimeBegin(id);
      }
      const t = Math.max(0, timeAt(e.clientX) - offset);
      const fps = editor.doc.settings.fps;
      // Snap to frames unless Alt is held, so retimed keys land on exported frames.
      commands.retimeMove(id, e.altKey ? t : timeToFrame(t, fps) / fps);
    };
    const end = (commit: boolean) => {
      marker.removeEventListener('pointermove', move);
      marker.removeEventListener('pointerup', onUp);
      marker.removeEventListener('pointercancel', onCancel);
      if (!dragging) {
        commands.select(id);
        editor.setState({ playhead: editor.playbackTimeOfKey(id) ?? editor.state.playhead });
      } else if (commit && editor.history.inTransaction) commands.retimeCommit();
      else if (editor.history.inTransaction) commands.retimeCancel();
    };
    const onUp = () => end(true);
    const onCancel = () => end(false);
    marker.addEventListener('pointermove', move);
    marker.addEventListener('pointerup', onUp);
    marker.addEventListener('pointercancel', onCancel);
  };

  /** Drags the end of keyframe `id`'s hold bar: the hold is the pointer's time minus the arrival, snapped to frames unless Alt is held. */
  const startHoldDrag = (id: string, event: PointerEvent, handle: HTMLElement) => {
    if (event.button !== 0) return;
    event.preventDefault();
    event.stopPropagation();
    handle.setPointerCapture(event.pointerId);
    const arrival = editor.playbackTimeOfKey(id) ?? 0;
    commands.holdBegin(id);
    const move = (e: PointerEvent) => {
      const fps = editor.doc.settings.fps;
      const seconds = Math.max(0, timeAt(e.clientX) - arrival);
      commands.holdMove(id, e.altKey ? seconds : timeToFrame(seconds, fps) / fps);
    };
    const end = (commit: boolean) => {
      handle.removeEventListener('pointermove', move);
      handle.removeEventListener('pointerup', onUp);
      handle.removeEventListener('pointercancel', onCancel);
      if (!editor.history.inTransaction) return;
      if (commit) commands.holdCommit();
      else commands.holdCancel();
    };
    const onUp = () => end(true);
    const onCancel = () => end(false);
    handle.addEventListener('pointermove', move);
    handle.addEventListener('pointerup', onUp);
    handle.addEventListener('pointercancel', onCancel);
  };

  /** Keyboard on a hold handle: arrows change the hold by a frame, Page keys by a second. */
  const holdKey = (id: string, event: KeyboardEvent) => {
    const k = editor.doc.keyframes.find((x) => x.id === id);
    if (!k) return;
    const fps = editor.doc.settings.fps;
    const steps: Record<string, number> = { ArrowLeft: -1 / fps, ArrowDown: -1 / fps, ArrowRight: 1 / fps, ArrowUp: 1 / fps, PageDown: -1, PageUp: 1 };
    const step = steps[event.key];
    if (step === undefined && event.key !== 'Home') return;
    event.preventDefault();
    event.stopPropagation();
    const next = event.key === 'Home' ? 0 : Math.max(0, timeToFrame((k.hold ?? 0) + step!, fps) / fps);
    commands.holdBegin(id);
    commands.holdMove(id, next);
    commands.holdCommit();
  };

  const timingName = () => {
    const { mode, maxSpeed } = editor.doc.settings.timing;
    return [mode === 'constant-speed' ? 'Constant speed' : '', maxSpeed !== undefined ? 'the speed limit' : ''].filter(Boolean).join(' and ') || 'an ease around it';
  };
  const isRetimable = (id: string) => {
    const i = editor.doc.keyframes.findIndex((k) => k.id === id);
    const warp = editor.warp;
    if (i < 0) return false;
    if (!warp) return editor.doc.settings.timing.mode === 'keyframes' && editor.doc.settings.timing.maxSpeed === undefined;
    return warp.retimable(i);
  };

  let renderedKeys: unknown[] = [];
  const markerById = new Map<string, HTMLElement>();
  const holdById = new Map<string, { bar: HTMLElement; end: HTMLElement }>();
  // The ruler's labels follow its width (timeTickCount): a resize redraws them.
  new ResizeObserver(() => editor.requestRefresh()).observe(ruler);
  editor.onRefresh(() => {
    const keys = editor.doc.keyframes;
    const [t0, t1] = editor.playbackRange;
    // Keep the visible range steady during a retime drag so the marker tracks the pointer.
    if (!editor.history.inTransaction) range = visibleRange(t0, t1, keys.length);
    const { playhead: t, playing } = editor.state;
    const fps = editor.doc.settings.fps;
    playhead.style.left = percent(Math.min(Math.max(t, range[0]), range[1]));
    playhead.setAttribute('aria-valuemin', String(Math.max(0, range[0])));
    playhead.setAttribute('aria-valuemax', String(Math.max(t1, 0)));
    playhead.setAttribute('aria-valuenow', t.toFixed(4));
    playhead.setAttribute('aria-valuetext', `${formatSeconds(t)}, frame ${timeToFrame(t, fps)}`);
    const readoutAt = (time: number) => `${time.toFixed(2)} s  ·  frame ${timeToFrame(time, fps)}${keys.length >= 2 ? ` / ${timeToFrame(t1 - t0, fps)}` : ''}`;
    readoutText.textContent = readoutAt(t);
    readoutSizer.textContent = readoutAt(Math.max(t, t1));
    playButton.replaceChildren();
    playButton.appendChild(icon(playing ? 'pause' : 'play', 'fill'));
    span.hidden = keys.length < 2;
    span.style.left = percent(t0);
    span.style.width = `${((t1 - t0) / (range[1] - range[0])) * 100}%`;
    replaceChildren(gapTicks, ...editor.gaps.map((g) => el('span', { className: 'gap-tick', style: `left:${percent(editor.playbackTimeOfPathTime(g.time))}`, title: `Gap at ${formatSeconds(g.time)} (keyframe time)` })));
    const rulerWidth = ruler.clientWidth;
    const key = [keys, editor.state.selectedId, range[0], range[1], editor.warp, rulerWidth];
    if (key.every((v, i) => v === renderedKeys[i])) return;
    renderedKeys = key;
    // The speed plot's time axis asks for the same count over the same range and width (plotScales.ts).
    const ticks = niceTicks(range[0], range[1], timeTickCount(rulerWidth)).map((s) => el('span', { className: 'tick', style: `left:${percent(s)}`, text: `${formatTick(s)} s` }));
    replaceChildren(ruler, ...ticks);
    // A label that would stick out past the track's end sits on the left of its tick instead.
    for (const tick of ticks) tick.classList.toggle('tick-end', tick.offsetLeft + tick.offsetWidth > rulerWidth);
    // Markers are kept per keyframe id (a marker being dragged holds the pointer capture).
    const labels = keyframeLabels(keys);
    const live = new Set(keys.map((k) => k.id));
    for (const [id, marker] of markerById) {
      if (!live.has(id)) {
        marker.remove();
        markerById.delete(id);
        holdById.get(id)?.bar.remove();
        holdById.delete(id);
      }
    }
    for (const k of keys) {
      let marker = markerById.get(k.id);
      if (!marker) {
        const created = el('div', { className: 'marker' });
        created.addEventListener('pointerdown', (e) => startMarkerDrag(k.id, e, created));
        markers.appendChild(created);
        markerById.set(k.id, created);
        marker = created;
      }
      const label = labels.get(k.id) ?? '?';
      const plays = editor.playbackTimeOfKey(k.id) ?? k.time;
      const retimable = isRetimable(k.id);
      marker.className = `marker${k.id === editor.state.selectedId ? ' selected' : ''}${k.origin === 'inserted' ? ' inserted' : ''}${retimable ? '' : ' fixed'}`;
      marker.style.left = percent(plays);
      showHold(k.id, label, plays, k.hold ?? 0, k.id === editor.state.selectedId);
      marker.title = retimable
        ? `Keyframe ${label} at ${formatSeconds(k.time)} — drag to retime (Alt: no frame snap)`
        : `Keyframe ${label}: keyframe time ${formatSeconds(k.time)}, reached at ${formatSeconds(plays)} in playback. Dragging is off while ${timingName()} is on (the place follows from the path); set the time in the inspector, or turn it off to drag.`;
      marker.setAttribute('aria-label', `Keyframe ${label} marker`);
      marker.dataset.testid = `timeline-marker-${label}`;
      marker.textContent = label;
    }
  });

  /** The hold bar of keyframe `id` (from its arrival `plays`, `hold` seconds long); a bare handle for the selected keyframe without a hold. */
  function showHold(id: string, label: string, plays: number, hold: number, selected: boolean): void {
    let entry = holdById.get(id);
    if (!entry) {
      const end = el('div', { className: 'hold-end', role: 'slider', tabindex: 0, 'aria-valuemin': '0' });
      const bar = el('div', { className: 'hold-bar' }, end);
      end.addEventListener('pointerdown', (e) => startHoldDrag(id, e, end));
      end.addEventListener('keydown', (e) => holdKey(id, e));
      markers.prepend(bar);
      entry = { bar, end };
      holdById.set(id, entry);
    }
    const { bar, end } = entry;
    bar.hidden = hold <= 0 && !selected;
    bar.className = `hold-bar${hold > 0 ? '' : ' empty'}${selected ? ' selected' : ''}`;
    bar.style.left = percent(plays);
    bar.style.width = `${(hold / (range[1] - range[0])) * 100}%`;
    bar.dataset.testid = `timeline-hold-${label}`;
    bar.title = hold > 0 ? `Keyframe ${label} holds for ${formatSeconds(hold)}` : '';
    end.setAttribute('aria-label', `Hold of keyframe ${label}`);
    end.setAttribute('aria-valuenow', String(hold));
    end.setAttribute('aria-valuetext', formatSeconds(hold));
    end.title = `Hold of keyframe ${label}: ${formatSeconds(hold)} — drag to change (Alt: no frame snap)`;
  }
  return root;
}
