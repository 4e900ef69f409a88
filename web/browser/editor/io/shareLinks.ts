/**
 * "Copy share link" and opening the editor with a `#doc=…` link (web/headless/export/share.ts).
 *
 * A link is hostile input: decoding never throws and never runs anything; its strings only
 * reach the page as text. Work the user has (an autosaved document) is never replaced
 * without an in-page confirm. Afterwards the fragment is removed from the address bar
 * (history.replaceState), so a reload does not ask again.
 */

import { decodeShareFragment, encodeShareLink, isShareFragment } from '../../../headless/export/share';
import type { CameraDocument } from '../../../headless/model/document';
import { confirmDialog } from '../dialogs/confirmDialog';
import { openLinkDialog } from '../dialogs/linkDialog';
import type { DocumentLoader } from './documentLoader';

/** The page's address with `?player` as its only query (the player's entry, web/browser/main.ts). */
export function playerUrl(href: string): string {
  const url = new URL(href);
  url.search = '?player';
  url.hash = '';
  return url.href;
}

/** Above this many characters some chat tools and browsers cut links off. */
export const LONG_LINK_CHARS = 8192;

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;

export class ShareLinks {
  constructor(
    private readonly loader: DocumentLoader,
    private readonly dialogHost: HTMLElement,
  ) {}

  private get editor() {
    return this.loader.editor;
  }

  /**
   * Encodes the document into a link and copies it; shows it in a dialog if the clipboard
   * refuses. `player`: the link opens the shot in the player (`?player`, web/player).
   */
  async copy(kind: 'share' | 'player' = 'share'): Promise<void> {
    const base = kind === 'player' ? playerUrl(window.location.href) : window.location.href;
    const link = encodeShareLink(this.editor.doc, base);
    const what = kind === 'player' ? 'Player link' : 'Share link';
    const notes = [`${link.url.length.toLocaleString('en-US')} characters`];
    if (link.url.length > LONG_LINK_CHARS) notes.push(`longer than ${LONG_LINK_CHARS.toLocaleString('en-US')}, which some apps cut off`);
    const fileNote = link.sceneFileRequired
      ? ` The scene file "${link.sceneFileRequired.name}" cannot travel in the link: only its name and checksum do, so the recipient must open the same file with Open scene….`
      : '';
    try {
      await navigator.clipboard.writeText(link.url);
      this.editor.setStatus(`${what} copied (${notes.join('; ')}).${fileNote}`, fileNote ? 'warning' : 'success');
    } catch {
      const message = `The clipboard is not available, so copy the link below (${notes.join('; ')}).${fileNote}`;
      this.editor.setStatus(`${what} ready (${notes.join('; ')}); copy it from the dialog.${fileNote}`, fileNote ? 'warning' : 'info');
      openLinkDialog(this.dialogHost, link.url, message);
    }
  }

  /**
   * Handles the page's fragment, if it is a share link. `hasWork`: the current document is
   * the user's (restored from autosave or edited), so replacing it needs their consent.
   */
  async openFromLocation(hasWork: boolean): Promise<void> {
    const hash = window.location.hash;
    if (!isShareFragment(hash)) return;
    try {
      await this.open(hash, hasWork);
    } finally {
      // Even a refused or broken link is dealt with: a reload must not ask again.
      if (window.location.hash === hash) history.replaceState(history.state, '', window.location.pathname + window.location.search);
    }
  }

  /** Re-reads the fragment when the user pastes a link into the open editor's address bar. */
  listenForHashChanges(): void {
    window.addEventListener('hashchange', () => void this.openFromLocation(true));
  }

  private async open(hash: string, hasWork: boolean): Promise<void> {
    const decoded = decodeShareFragment(hash);
    if (!decoded.ok) {
      this.editor.setStatus(`${decoded.message} Your current document was kept.`, 'error');
      return;
    }
    await this.offer(decoded.document, hasWork, 'link');
  }

  /**
   * Opens a document that came from outside — a share link, or a published shot with the
   * scene file it names — asking first when it would replace the user's work. Resolves true
   * when the document is open afterwards.
   */
  async offer(shared: CameraDocument, hasWork: boolean, source: 'link' | 'published', sceneFile: File | null = null, partFiles: readonly { file: File; sha256: string }[] = []): Promise<boolean> {
    const { editor, loader } = this;
    const what = source === 'link' ? 'shared document' : 'published shot';
    const provideScene = () => {
      if (sceneFile && shared.scene.kind === 'file') loader.provideSceneFile(sceneFile, shared.scene.sha256);
      for (const part of partFiles) loader.provideSceneFile(part.file, part.sha256);
    };
    if (sameDocument(shared, editor.doc)) {
      provideScene();
      if (sceneFile || partFiles.length > 0) await loader.showScene();
      editor.setStatus(`The ${what} is already open.`, 'info');
      return true;
    }
    const sceneName = loader.sceneName(shared.scene);
    if (hasWork && editor.doc.keyframes.length > 0) {
      const accept = await confirmDialog(this.dialogHost, {
        title: source === 'link' ? 'Open the shared camera path?' : 'Open the published shot?',
        message: `The ${source === 'link' ? 'link' : 'shot'} holds ${plural(shared.keyframes.length, 'keyframe')} for ${sceneName}. Opening it replaces your current work (${plural(editor.doc.keyframes.length, 'keyframe')}, autosaved in this browser); Undo brings your work back.`,
        confirmLabel: source === 'link' ? 'Open shared document' : 'Open published shot',
        cancelLabel: 'Keep my work',
      });
      if (!accept) {
        editor.setStatus(`Kept your work; the ${what} was not opened.`, 'info');
        return false;
      }
    }
    provideScene();
    await loader.replace(source === 'link' ? 'Open shared link' : 'Open published shot', shared, true);
    const opened = `Opened the ${what}`;
    const unshown = loader.unshownSceneFiles();
    if (unshown.length > 0) {
      const one = unshown.length === 1;
      const names = unshown.map((f) => `"${f.name}"`).join(', ');
      const how = shared.scene.kind === 'file' && unshown[0]!.sha256 === shared.scene.sha256 ? 'Open scene… (and Add to scene… for added files)' : 'Add to scene…';
      loader.report(`${opened} (${plural(shared.keyframes.length, 'keyframe')}). It was made for the scene file${one ? '' : 's'} ${names}, which ${source === 'link' ? 'links cannot carry' : 'this page does not have'}: open ${one ? 'it' : 'them'} with ${how} to see ${one ? 'it' : 'them'}.`, 'warning');
    } else if (shared.scene.kind === 'sample' && !loader.isKnownSample(shared.scene)) {
      loader.report(`${opened} (${plural(shared.keyframes.length, 'keyframe')}); its sample scene (${sceneName}) is not available in this editor.`, 'warning');
    } else {
      loader.report(`${opened}: ${plural(shared.keyframes.length, 'keyframe')} in ${sceneName}. Undo restores the previous document.`, 'success');
    }
    return true;
  }
}

/** Documents from parseDocument have a canonical key order, so their JSON compares them. */
function sameDocument(a: CameraDocument, b: CameraDocument): boolean {
  return JSON.stringify(a) === JSON.stringify(b);
}
