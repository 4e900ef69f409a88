/**
 * The export dialog ("Export…"): one place for every camera-path format — glTF (.glb,
 * .gltf), baked cameras (CSV, JSON) and the Gaia Sky camera path (.gsc) — with the frame
 * count and fps, nerfstudio's camera_path.json (web/headless/export/nerfstudio.ts), and for glTF the float32 precision warning of web/export with an
 * "Origin shift" checkbox when the warning applies, and "Include scene" (the scene on
 * screen in the same file, web/headless/export/sceneMerge.ts). Opening it samples the path once
 * (web/headless/export's previewExport, bounded by MAX_EXPORT_FRAMES; an export over the limit is
 * explained, not sampled) and writes nothing.
 */

import type { ExportFormat } from '../../../headless/export/exportDocument';
import type { Editor } from '../editor';
import { el } from '../../ui/dom';
import { asSentence, errorMessage } from '../../../headless/model/errors';
import { downloadName } from './fileNames';
import { openModal } from '../dialogs/modal';
import { exportAndDownload, exportBlocker, exportPreview } from './pathExport';
import { sceneToGlb } from './sceneGlb';
import type { SceneContent } from '../../render/scenes/sceneContent';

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
  { format: 'nerfstudio', name: 'nerfstudio camera path', detail: 'camera_path.json for ns-render camera-path: every frame’s camera (1080 px high at the document’s aspect) and the keyframes, in the scene’s coordinates.' },
];

const isGltf = (f: ExportFormat) => f === 'glb' || f === 'gltf';

/** True when a glTF export of the current path would lose precision without an origin shift. */
export function gltfNeedsOriginShift(editor: Editor): boolean {
  const preview = exportPreview(editor);
  return preview !== null && preview.problem === null && preview.gltf.plain !== null;
}

/** Opens the dialog with `initial` selected; `scene` is the content on screen, for "Include scene" (null: none to include). */
export function openExportDialog(host: HTMLElement, editor: Editor, initial: ExportFormat = 'glb', scene: () => SceneContent | null = () => null): void {
  const blocker = exportBlocker(editor);
  const preview = exportPreview(editor);
  if (blocker || !preview) {
    editor.setStatus(`Nothing to export: ${blocker ?? 'the path cannot be sampled'}.`, 'error');
    return;
  }
  const doc = editor.doc;
  const outlook = preview.gltf;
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
  const content = scene();
  const includeScene = el('input', { type: 'checkbox', id: 'export-include-scene' });
  const sceneOptions = el(
    'div',
    { className: 'export-scene-options' },
    el('label', { className: 'export-check', for: includeScene.id }, includeScene, el('span', { text: 'Include scene' })),
    el('p', { className: 'export-hint', text: 'One .glb with the scene’s meshes, materials, textures and lights together with the animated camera, for Blender or a three.js app.' }),
  );
  const fileName = el('span', { className: 'export-file-name' });
  const frames = preview.frames.toLocaleString('en-US');
  const summary = el('p', { className: 'export-summary' }, `${frames} frames at ${doc.settings.fps} fps (${((preview.frames - 1) / doc.settings.fps).toFixed(2)} s), sampled as the camera view shows them.`);
  const refusal = preview.problem ? el('p', { className: 'export-warning', role: 'alert', 'data-tone': 'warning', text: `This path cannot be exported: ${asSentence(preview.problem)}` }) : null;

  const modal = openModal(host, 'Export camera path', 'export-dialog', (close) => [
    summary,
    ...(refusal ? [refusal] : []),
    el('fieldset', { className: 'export-formats' }, el('legend', { text: 'Format' }), ...radios),
    gltfOptions,
    sceneOptions,
    el(
      'div',
      { className: 'dialog-buttons export-buttons' },
      fileName,
      el('button', { type: 'button', className: 'btn btn-text', text: 'Cancel', onclick: close }),
      el('button', {
        type: 'button',
        className: 'btn btn-text btn-primary',
        text: 'Download',
        disabled: preview.problem !== null,
        onclick: (event: Event) => {
          const options = isGltf(format) ? { originShift: originShift.checked && outlook.plain !== null } : {};
          if (!(isGltf(format) && content && includeScene.checked)) {
            if (exportAndDownload(editor, format, options)) close();
            return;
          }
          const button = event.currentTarget as HTMLButtonElement;
          button.disabled = true;
          editor.setStatus('Writing the scene as glTF…');
          void sceneToGlb(content.root).then(
            (glb) => {
              if (exportAndDownload(editor, format, { ...options, scene: glb.bytes }, glb.warnings.map((w) => `Scene: ${w}`))) close();
              else button.disabled = false;
            },
            (error: unknown) => {
              editor.setStatus(`The export failed: ${errorMessage(error)}.`, 'error');
              button.disabled = false;
            },
          );
        },
      }),
    ),
  ]);

  function update(): void {
    fileName.textContent = downloadName(doc, format);
    sceneOptions.hidden = !isGltf(format) || content === null;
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
