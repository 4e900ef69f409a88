/**
 * The Render video dialog: the form (renderForm.ts), **Render frame** (the
 * playhead's frame as a PNG), **Render** with a progress bar named "Render
 * progress" (frames done / total, frames per second, time left) and
 * **Cancel**, which stops a running render at once — nothing is downloaded —
 * or closes the dialog. The finished file downloads as `<scene>-<w>x<h>.<ext>`.
 *
 * The render draws a snapshot of the document taken when it starts; the
 * editor's document and navigation view are never touched.
 */
import './renderDialog.css';
import type { CameraDocument } from '../../../headless/model/document';
import { errorMessage } from '../../../headless/model/errors';
import type { Editor } from '../editor';
import { el } from '../../ui/dom';
import { openModal } from '../dialogs/modal';
import { downloadBlob } from '../../ui/download';
import { renderFileName } from '../io/fileNames';
import { exportBlocker } from '../io/pathExport';
import type { EditorShots } from './editorShots';
import { formatAvailability } from '../../render/shot/encoderSupport';
import { describeProgress, formatDuration, type RenderProgress } from '../../../headless/renderOptions/progressMeter';
import { RenderForm } from './renderForm';
import type { RenderRequest } from '../../../headless/renderOptions/renderRequest';
import { isCancelled } from '../../render/shot/renderShot';
import { rangeLength } from '../../../headless/renderOptions/renderOptions';
import { sampleCount } from '../../../headless/core/layout';
import { renderSettingsOf } from '../../../headless/model/renderSettings';

/** The file name of a render of `doc`. */
export function renderOutputName(doc: CameraDocument, request: RenderRequest): string {
  return renderFileName(doc, request.size, request.format.kind === 'png-zip' ? '-png.zip' : `.${request.format.extension}`);
}

/** The export frame nearest the playhead (playback time), 0 … frameCount − 1. */
export function playheadFrame(doc: CameraDocument, playhead: number, frameCount: number): number {
  const first = doc.keyframes[0]?.time ?? 0;
  return Math.min(frameCount - 1, Math.max(0, Math.round((playhead - first) * doc.settings.fps)));
}

function progressBar(): { element: HTMLElement; fill: HTMLElement; text: HTMLElement } {
  const fill = el('div', { className: 'render-progress-fill' });
  const text = el('div', { className: 'render-progress-text' });
  const element = el('div', { className: 'render-progress', role: 'progressbar', 'aria-label': 'Render progress', 'aria-valuemin': 0 }, el('div', { className: 'render-progress-track' }, fill), text);
  // Invisible but keeping its place (not `hidden`, which the page styles as display: none), so the
  // centred dialog does not jump when a render starts.
  element.style.visibility = 'hidden';
  return { element, fill, text };
}

/** Opens the dialog; reports in the status line when there is nothing to render. */
export function openRenderDialog(host: HTMLElement, editor: Editor, shots: EditorShots): void {
  const blocker = exportBlocker(editor);
  if (blocker) {
    editor.setStatus(`Nothing to render: ${blocker}.`, 'error');
    return;
  }
  let frames: Float64Array;
  try {
    frames = shots.frames(editor.doc);
  } catch (error) {
    editor.setStatus(`Nothing to render: ${errorMessage(error)}.`, 'error');
    return;
  }
  const { fps, aspect } = editor.doc.settings;
  const frameCount = sampleCount(frames);
  let running: AbortController | null = null;
  /** A render or a still is being made. */
  let busy = false;

  const form = new RenderForm({ frameCount, fps, aspect, ...(editor.doc.render ? { render: editor.doc.render } : {}) }, () => refresh());
  const progress = progressBar();
  const message = el('p', { className: 'render-message', role: 'status' });
  const fileName = el('span', { className: 'export-file-name' });
  const stillButton = el('button', { type: 'button', className: 'btn btn-text', text: 'Render frame', title: 'The frame at the playhead as a PNG at this resolution' });
  const renderButton = el('button', { type: 'button', className: 'btn btn-text btn-primary', text: 'Render' });
  const cancelButton = el('button', { type: 'button', className: 'btn btn-text', text: 'Cancel' });

  const modal = openModal(
    host,
    'Render video',
    'render-dialog',
    () => [form.element, progress.element, message, el('div', { className: 'dialog-buttons export-buttons' }, fileName, stillButton, cancelButton, renderButton)],
    () => {
      running?.abort();
      shots.showSafeFrame(undefined);
    },
    () => running !== null,
  );
  cancelButton.addEventListener('click', () => (running ? running.abort() : modal.close()));
  renderButton.addEventListener('click', () => void renderVideo());
  stillButton.addEventListener('click', () => void renderStill());

  function say(text: string, tone: 'info' | 'success' | 'error'): void {
    message.textContent = text;
    message.dataset.tone = tone;
    message.setAttribute('role', tone === 'error' ? 'alert' : 'status');
  }

  /** Saves the dialog's options as the document's render settings (one undo entry) when they changed. */
  function saveSettings(): void {
    const settings = form.settings();
    if (!settings || JSON.stringify(settings) === JSON.stringify(renderSettingsOf(editor.doc))) return;
    editor.history.apply('Change render settings', (d) => ({ ...d, render: settings }));
  }

  function refresh(): void {
    const request = form.request();
    const size = request?.size;
    shots.showSafeFrame(size && request.look.projection === 'perspective' ? { aspect: size.width / size.height, keep: request.look.aspectKeep } : null);
    fileName.textContent = request ? renderOutputName(editor.doc, request) : '';
    renderButton.disabled = stillButton.disabled = busy || request === null;
  }

  function showProgress(p: RenderProgress): void {
    progress.element.style.visibility = 'visible';
    progress.element.setAttribute('aria-valuemax', String(p.total));
    progress.element.setAttribute('aria-valuenow', String(p.done));
    const text = describeProgress(p);
    progress.element.setAttribute('aria-valuetext', text);
    progress.text.textContent = text;
    progress.fill.style.width = `${(100 * p.done) / Math.max(1, p.total)}%`;
  }

  async function renderVideo(): Promise<void> {
    const request = form.request();
    if (!request || running) return;
    saveSettings();
    const doc = editor.doc;
    const name = renderOutputName(doc, request);
    const controller = new AbortController();
    running = controller;
    busy = true;
    form.setBusy(true);
    refresh();
    say(`Rendering ${name}…`, 'info');
    showProgress({ done: 0, total: rangeLength(request.range), fps: 0, secondsLeft: null });
    const started = performance.now();
    try {
      const file = await shots.render(doc, request, controller.signal, showProgress);
      const seconds = (performance.now() - started) / 1000;
      downloadBlob(name, file);
      const frames = rangeLength(request.range);
      editor.setStatus(`Rendered ${name}: ${frames} frames, ${(file.size / 1e6).toFixed(1)} MB in ${formatDuration(seconds)} (${(frames / seconds).toFixed(1)} fps).`, 'success');
      running = null;
      busy = false;
      modal.close();
      return;
    } catch (error) {
      if (isCancelled(error)) {
        say('Render cancelled; nothing was saved.', 'info');
        editor.setStatus('Render cancelled; nothing was saved.', 'info');
      } else {
        say(`The render failed: ${errorMessage(error)}`, 'error');
        editor.setStatus(`The render failed: ${errorMessage(error)}`, 'error');
      }
    }
    running = null;
    busy = false;
    progress.element.style.visibility = 'hidden';
    form.setBusy(false);
    refresh();
  }

  async function renderStill(): Promise<void> {
    const request = form.request();
    if (!request || running) return;
    saveSettings();
    const doc = editor.doc;
    const frame = playheadFrame(doc, editor.state.playhead, frameCount);
    const name = renderFileName(doc, request.size, `-frame${String(frame).padStart(4, '0')}.png`);
    busy = true;
    refresh();
    try {
      downloadBlob(name, await shots.renderStill(doc, request, frame));
      say(`Saved ${name} (frame ${frame}, at the playhead).`, 'success');
      editor.setStatus(`Rendered ${name}.`, 'success');
    } catch (error) {
      say(`The frame could not be rendered: ${errorMessage(error)}`, 'error');
    }
    busy = false;
    refresh();
  }

  refresh();
  let maxDimension = 0;
  try {
    maxDimension = shots.frameRenderer().maxDimension();
  } catch (error) {
    say(`Rendering is not possible: ${errorMessage(error)}`, 'error');
  }
  // The selects are disabled until the encoder check answers, and a disabled select cannot
  // take the focus: the dialog itself holds it meanwhile (so Escape and Tab work at once).
  modal.dialog.tabIndex = -1;
  modal.dialog.focus();
  void formatAvailability(aspect, fps, maxDimension).then((availability) => {
    form.setAvailability(availability, maxDimension);
    // Resolution is what a user picks first (the projection row above it is rarely changed).
    if (document.activeElement === modal.dialog) (form.resolution.disabled ? modal.dialog.querySelector<HTMLSelectElement>('select:not(:disabled)') : form.resolution)?.focus();
  });
}
