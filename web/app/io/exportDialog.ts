/**
 * The export dialog ("Export…"): one place for every camera-path format — glTF (.glb,
 * .gltf), baked cameras (CSV, JSON) and the Gaia Sky camera path (.gsc) — with the frame
 * count and fps, and for glTF the float32 precision warning of web/export with an
 * "Origin shift" checkbox when the warning applies.
 */

import type { ExportFormat } from '../../export/exportDocument';
import { frameCount, duration } from '../../model/time';
import type { Editor } from '../editor';
import { el } from '../dom';
import { downloadName } from './fileNames';
import { openModal } from '../dialogs/modal';
import { exportAndDownload, exportBlocker, tryExport } from './pathExport';

interface FormatChoice {
  format: ExportFormat;
  name: string;
  detail: string;
}

const CHOICES: readonly FormatChoice[] = [
  { format: 'glb', name: 'glTF binary (.glb)', detail: 'Animated camera with FOV (KHR_animation_pointer) for three.js, Blender and other glTF tools.' },
  { format: 'gltf', name: 'glTF embedded (.gltf)', detail: 'The same animation as JSON text with the buffer inside.' },
  { format: 'csv', name: 'Baked cameras, CSV', detail: 'One row per frame: time, eye, POI, up, quaternion, vertical FOV (full precision).' },
  { format: 'json', name: 'Baked cameras, JSON', detail: 'The same per-frame cameras as a JSON document.' },
  { format: 'gsc', name: 'Gaia Sky camera path (.gsc)', detail: 'For Gaia Sky’s camcorder: positions in internal units (scene metres × 10⁻⁹).' },
];

const isGltf = (f: ExportFormat) => f === 'glb' || f === 'gltf';

/** glTF precision outlook for the current path, computed once per dialog. */
interface PrecisionOutlook {
  /** The exporter's warning without an origin shift, or null when float32 is enough. */
  plain: string | null;
  /** The warning that remains with the origin shift, or null. */
  shifted: string | null;
}

function precisionOutlook(editor: Editor): PrecisionOutlook {
  const plain = tryExport(editor, 'glb')?.warnings[0] ?? null;
  const shifted = plain === null ? null : (tryExport(editor, 'glb', { originShift: true })?.warnings[0] ?? null);
  return { plain, shifted };
}

/** True when a glTF export of the current path would lose precision without an origin shift. */
export function gltfNeedsOriginShift(editor: Editor): boolean {
  return precisionOutlook(editor).plain !== null;
}

/** Opens the dialog with `initial` selected. */
export function openExportDialog(host: HTMLElement, editor: Editor, initial: ExportFormat = 'glb'): void {
  const blocker = exportBlocker(editor);
  if (blocker) {
    editor.setStatus(`Nothing to export: ${blocker}.`, 'error');
    return;
  }
  const doc = editor.doc;
  const outlook = precisionOutlook(editor);
  let format: ExportFormat = initial;

  const radios = CHOICES.map((c) => {
    const input = el('input', { type: 'radio', name: 'export-format', value: c.format, id: `export-format-${c.format}` });
    input.checked = c.format === initial;
    input.addEventListener('change', () => {
      if (input.checked) (format = c.format), update();
    });
    return el('label', { className: 'export-choice', for: input.id }, input, el('span', { className: 'export-choice-text' }, el('span', { className: 'export-choice-name', text: c.name }), el('span', { className: 'export-choice-detail', text: c.detail })));
  });

  const originShift = el('input', { type: 'checkbox', id: 'export-origin-shift' });
  originShift.checked = outlook.plain !== null;
  originShift.addEventListener('change', () => update());
  const warning = el('p', { className: 'export-warning' });
  const gltfOptions = el(
    'div',
    { className: 'export-gltf-options' },
    warning,
    el('label', { className: 'export-check', for: originShift.id }, originShift, el('span', { text: 'Origin shift' })),
    el('p', { className: 'export-hint', text: 'Subtracts the last POI from every eye; the camera hangs under an “origin” node, so world poses stay the same and the animated values stay precise.' }),
  );
  const fileName = el('span', { className: 'export-file-name' });
  const frames = frameCount(doc);
  const summary = el('p', { className: 'export-summary' }, `${frames} frames at ${doc.settings.fps} fps (${duration(doc).toFixed(2)} s), sampled as the camera view shows them.`);

  const modal = openModal(host, 'Export camera path', 'export-dialog', (close) => [
    summary,
    el('fieldset', { className: 'export-formats' }, el('legend', { text: 'Format' }), ...radios),
    gltfOptions,
    el(
      'div',
      { className: 'dialog-buttons export-buttons' },
      fileName,
      el('button', { type: 'button', className: 'btn btn-text', text: 'Cancel', onclick: close }),
      el('button', {
        type: 'button',
        className: 'btn btn-text btn-primary',
        text: 'Download',
        onclick: () => {
          const options = isGltf(format) ? { originShift: originShift.checked && outlook.plain !== null } : {};
          if (exportAndDownload(editor, format, options)) close();
        },
      }),
    ),
  ]);

  function update(): void {
    fileName.textContent = downloadName(doc, format);
    gltfOptions.hidden = !isGltf(format) || outlook.plain === null;
    const remaining = originShift.checked ? outlook.shifted : outlook.plain;
    warning.textContent = remaining
      ? `Precision warning (float32): ${remaining.replace(/^float32 precision:\s*/, '').replace(/; use the originShift option$/, '; use the origin shift below')}.`
      : 'With the origin shift, float32 is precise enough for this path.';
    warning.dataset.tone = remaining ? 'warning' : 'ok';
  }
  update();
  modal.dialog.querySelector<HTMLInputElement>('input[name="export-format"]:checked')?.focus();
}
