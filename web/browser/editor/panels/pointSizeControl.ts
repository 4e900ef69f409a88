/**
 * "Point size" (toolbar, next to Scene): the smallest on-screen diameter of point-cloud points,
 * in CSS px — points grow with nearness up to POINT_CAP_FACTOR times it. A preference (saved,
 * not undoable); shown only while the scene holds a point cloud.
 */
import { POINT_SIZE_LIMITS } from '../../../headless/model/preferences';
import { containsPointCloud } from '../../render/points/pointCloudObject';
import { setPointSizePx } from '../../render/points/pointMaterial';
import type { Commands } from '../commands';
import { el } from '../../ui/dom';
import type { Viewport } from '../viewport/viewport';

export function createPointSizeControl(commands: Commands, viewport: Viewport): { element: HTMLElement; refresh(): void } {
  const editor = commands.editor;
  const input = el('input', {
    type: 'range',
    id: 'point-size',
    min: String(POINT_SIZE_LIMITS.min),
    max: String(POINT_SIZE_LIMITS.max),
    step: '0.5',
    'aria-label': 'Point size',
    title: 'Smallest on-screen size of a point (px); nearer points grow to 24× this',
  });
  // A plain span: an <output> is a live "status" region, and the status line is the editor's one.
  const value = el('span', { className: 'toolbar-field-value', 'aria-hidden': 'true' });
  const element = el('label', { className: 'toolbar-field', for: 'point-size' }, el('span', { className: 'toolbar-field-name', text: 'Point size' }), input, value);
  const show = (px: number) => {
    input.value = String(px);
    input.setAttribute('aria-valuetext', `${px} px`);
    value.textContent = `${px} px`;
  };
  input.addEventListener('input', () => {
    const px = Number(input.value);
    setPointSizePx(px);
    show(px);
    viewport.requestRender();
  });
  input.addEventListener('change', () => commands.setPreference('pointSize', Number(input.value)));
  setPointSizePx(editor.prefs.pointSize);
  show(editor.prefs.pointSize);
  return {
    element,
    refresh() {
      element.hidden = !(viewport.content && containsPointCloud(viewport.content.root));
      if (document.activeElement !== input) show(editor.prefs.pointSize);
    },
  };
}
