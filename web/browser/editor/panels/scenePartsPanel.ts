/**
 * "Scene parts" (left side, above the keyframes): the scene and the files added to it with Add
 * to scene…, each added file with a Remove button (one undo step; the viewport follows the
 * document). Shown only while the scene has added files.
 */
import { scenePartsOf } from '../../../headless/model/document';
import type { Editor } from '../editor';
import { el, replaceChildren } from '../../ui/dom';
import { icon } from '../../ui/icons';

export function createScenePartsPanel(editor: Editor, sceneName: () => string, remove: (sha256: string) => void): HTMLElement {
  const count = el('span', { className: 'panel-count' });
  const list = el('ul', { className: 'scene-parts-list', 'aria-label': 'Scene parts' });
  const root = el('section', { className: 'panel scene-parts-panel', 'aria-label': 'Scene parts panel', hidden: true }, el('header', { className: 'panel-header' }, el('h2', { text: 'Scene parts' }), count), list);
  let shown = '';
  editor.onRefresh(() => {
    const parts = scenePartsOf(editor.doc.scene);
    const key = JSON.stringify([sceneName(), parts, editor.history.inTransaction]);
    root.hidden = parts.length === 0;
    if (key === shown) return;
    shown = key;
    count.textContent = String(parts.length + 1);
    const base = el('li', { className: 'scene-part scene-part-base' }, el('span', { className: 'scene-part-name', text: sceneName(), title: 'The scene itself (Open scene… or Scene replaces it)' }));
    const items = parts.map((part) => {
      const button = el('button', { type: 'button', className: 'btn btn-icon', 'aria-label': `Remove ${part.name} from the scene`, title: `Remove ${part.name} from the scene (Undo brings it back)`, disabled: editor.history.inTransaction });
      button.append(icon('trash'));
      button.addEventListener('click', () => remove(part.sha256));
      return el('li', { className: 'scene-part' }, el('span', { className: 'scene-part-name', text: part.name, title: `${part.name} · SHA-256 ${part.sha256}` }), button);
    });
    replaceChildren(list, base, ...items);
  });
  return root;
}
