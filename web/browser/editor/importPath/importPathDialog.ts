/**
 * The "Import camera path" dialog: docked beside the viewport (not modal: the user orbits
 * around the fitted path, blue/red as always, and the recorded path, a white ghost), with
 * the recording, its notes, the POI rule in words, the tolerance (log slider, in metric units
 * and in pixels of a 1920-pixel-wide frame) and the live keyframe count and worst deviation,
 * and how far the fitted path departs from the raw poses (worst, where, mean). A capture's
 * cameras (COLMAP, transforms.json) have no times: an "Images per second" field sets them.
 * Escape or Cancel leaves the document as it was; Import keeps the fit (one undo step).
 */
import { LIMITS } from '../../../headless/model/document';
import { el, replaceChildren } from '../../ui/dom';
import type { ImportSession, SessionView } from './importSession';
import type { Recording, RecordingFormat } from '../../../headless/import/recording';
import type { KeyframeFit } from '../../../headless/core/fit';

/** Width (px) of the frame the tolerance is shown for: one metric unit is a pan by the view's width. */
export const REFERENCE_WIDTH_PX = 1920;
/** The tolerance slider's range, log10 of metric units. */
const LOG_TOLERANCE_MIN = -6;
const LOG_TOLERANCE_MAX = -1;

const FORMAT_NAMES: Record<RecordingFormat, string> = {
  gltf: 'glTF camera animation', gsc: 'Gaia Sky camera path', csv: 'baked cameras (CSV)', json: 'baked cameras (JSON)',
  colmap: 'COLMAP model (capture cameras)', transforms: 'nerfstudio transforms.json (capture cameras)', nerfstudio: 'nerfstudio camera path',
};

function pixels(metric: number): string {
  const px = metric * REFERENCE_WIDTH_PX;
  return `${px < 0.01 ? px.toExponential(1) : px.toPrecision(2)} px`;
}

/** How far the fitted path departs from the raw poses: worst and mean, and where the worst is. */
export function departureText(rec: Recording, fit: KeyframeFit, smoothing = 0): string {
  const d = fit.deviations;
  const mean = d.reduce((a, b) => a + b, 0) / Math.max(1, d.length);
  const worst = rec.frames[fit.worstIndex];
  const where = worst ? ` at ${worst.image ? `image ${worst.image}` : `frame ${fit.worstIndex + 1}`} (${worst.time.toFixed(2)} s)` : '';
  const smoothed = smoothing > 0 ? ` Fitted to the poses smoothed over ±${3 * smoothing} images (fewer keyframes within the tolerance).` : '';
  return `The path departs from the raw poses by at most ${fit.worst.toExponential(2)} (≈ ${pixels(fit.worst)})${where}, on average ${mean.toExponential(2)} (≈ ${pixels(mean)}).${smoothed}`;
}

function numberField(label: string, value: number, min: number, max: number, onChange: (v: number) => void): HTMLElement {
  const input = el('input', { type: 'number', min: String(min), max: String(max), step: 'any', value: String(value), 'aria-label': label });
  input.addEventListener('change', () => {
    const v = Number(input.value);
    if (Number.isFinite(v) && v >= min && v <= max) onChange(v);
    else input.value = String(value);
  });
  return el('label', { className: 'import-field' }, el('span', { text: label }), input);
}

/** Opens the dialog for `session` in `host`. */
export function openImportDialog(host: HTMLElement, session: ImportSession): void {
  const previousFocus = document.activeElement as HTMLElement | null;
  const s = session.settings;
  const recordingInfo = el('div', { className: 'import-recording' });
  const poiInfo = el('p', { className: 'import-poi' });
  const summary = el('p', { className: 'import-summary', 'aria-live': 'polite', 'data-testid': 'import-fit' });
  const departure = el('p', { className: 'import-departure', 'data-testid': 'import-departure' });
  const toleranceText = el('span', { className: 'import-tolerance-value' });
  const slider = el('input', {
    type: 'range', min: String(LOG_TOLERANCE_MIN), max: String(LOG_TOLERANCE_MAX), step: '0.05',
    value: String(Math.log10(s.tolerance)), 'aria-label': 'Tolerance',
  });
  const importButton = el('button', { type: 'button', className: 'btn btn-text btn-primary', text: 'Import' });
  const cancelButton = el('button', { type: 'button', className: 'btn btn-text', text: 'Cancel' });

  const show = (view: SessionView) => {
    const rec = view.recording;
    if (rec) {
      const first = rec.frames[0]!.time;
      const last = rec.frames[rec.frames.length - 1]!.time;
      replaceChildren(
        recordingInfo,
        el('p', { text: `${rec.frames.length} frames at ${Number(rec.fps.toFixed(3))} fps, ${first.toFixed(2)}–${last.toFixed(2)} s (${(last - first).toFixed(2)} s)${rec.aspect ? `, aspect ${rec.aspect.toFixed(3)}` : ''}.` }),
        rec.notes.length > 0 ? el('ul', { className: 'import-notes' }, ...rec.notes.map((n) => el('li', { text: n }))) : null,
      );
    } else {
      replaceChildren(recordingInfo);
    }
    poiInfo.textContent = view.poi ? `${view.poi.description} The fit may slide a keyframe's POI along its view ray; the image stays the same.` : '';
    toleranceText.textContent = `${s.tolerance.toExponential(2)} (≈ ${pixels(s.tolerance)} on a ${REFERENCE_WIDTH_PX}-px-wide frame)`;
    if (view.problem) {
      summary.textContent = `Cannot import: ${view.problem}`;
      summary.dataset.tone = 'error';
    } else if (view.fit) {
      const tolerance = view.precision?.tolerance ?? s.tolerance;
      const within = view.fit.worst <= tolerance;
      const gaps = view.fit.gaps > 0 ? ` ${view.fit.gaps} gap(s) remain.` : '';
      summary.textContent = `${view.fit.keys.length} keyframes · worst deviation ${view.fit.worst.toExponential(2)} (≈ ${pixels(view.fit.worst)})` +
        (within ? '' : ` — above the tolerance: the keyframe limit stopped the fit.`) + gaps + (view.precision ? ` ${view.precision.message}` : '');
      summary.dataset.tone = within && view.fit.gaps === 0 ? 'ok' : 'warning';
    } else {
      summary.textContent = '';
    }
    departure.textContent = view.fit && rec ? departureText(rec, view.fit, view.smoothing) : '';
    importButton.disabled = view.fit === null;
  };

  const choices = session.source.choices;
  const cameraSelect = choices.length > 1
    ? el('label', { className: 'import-field' }, el('span', { text: 'Camera' }),
      (() => {
        const select = el('select', { 'aria-label': 'Camera' }, ...choices.map((c, i) => el('option', { value: String(i), text: c })));
        select.addEventListener('change', () => {
          s.choice = Number(select.value);
          show(session.prepare());
        });
        return select;
      })())
    : null;
  const gscFields = session.source.format === 'gsc'
    ? el('div', { className: 'import-gsc' },
      numberField('Field of view (vertical °)', s.fovDeg, LIMITS.fovMin, LIMITS.fovMax, (v) => ((s.fovDeg = v), show(session.prepare()))),
      numberField('Scene units per Gaia Sky unit', s.unitsPerIu, Number.MIN_VALUE, Number.MAX_VALUE, (v) => ((s.unitsPerIu = v), show(session.prepare()))))
    : null;
  // A capture has no times: image i at i / fps.
  const captureFields = session.source.capture
    ? el('div', { className: 'import-capture' },
      numberField('Images per second', s.fps, LIMITS.fpsMin, LIMITS.fpsMax, (v) => ((s.fps = v), show(session.prepare()))))
    : null;

  // Live while dragging: one fit per animation frame at most.
  let pending = false;
  slider.addEventListener('input', () => {
    s.tolerance = 10 ** Number(slider.value);
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      show(session.refit());
    });
  });

  const dialog = el(
    'div',
    { className: 'dialog import-dialog', role: 'dialog', 'aria-modal': 'false', 'aria-labelledby': 'import-title' },
    el('h2', { id: 'import-title', text: 'Import camera path' }),
    el('p', { className: 'import-source', text: `"${session.fileName}" — ${FORMAT_NAMES[session.source.format]}` }),
    cameraSelect,
    gscFields,
    captureFields,
    recordingInfo,
    poiInfo,
    el('label', { className: 'import-tolerance' }, el('span', { text: 'Tolerance' }), slider, toleranceText),
    numberField('At most keyframes', s.maxKeys, 2, LIMITS.maxKeyframes, (v) => ((s.maxKeys = Math.round(v)), show(session.refit()))),
    summary,
    departure,
    el('p', { className: 'import-legend', text: 'In the viewport: the fitted path in blue (eye) and red (POI), the recorded eye path in white.' }),
    el('div', { className: 'dialog-buttons' }, cancelButton, importButton),
  );
  dialog.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape') return;
    event.stopPropagation();
    event.preventDefault();
    session.cancel();
  });
  session.onClose = () => {
    dialog.remove();
    previousFocus?.focus?.();
  };
  cancelButton.addEventListener('click', () => session.cancel());
  importButton.addEventListener('click', () => session.commit());
  host.appendChild(dialog);
  show(session.prepare());
  slider.focus();
}
