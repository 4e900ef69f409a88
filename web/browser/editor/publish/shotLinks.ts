/**
 * Opening shot links at startup: `/s/<id>` loads the published shot (document and scene
 * file) and opens it through ShareLinks.offer, which asks before replacing the user's
 * autosaved work; `/s/<id>#delete=<token>` asks whether to delete the shot and does so with
 * the token. Afterwards the address bar shows the plain editor address, so a reload neither
 * asks again nor keeps a delete token on screen.
 */
import type { Editor } from '../editor';
import type { ShareLinks } from '../io/shareLinks';
import { confirmDialog } from '../dialogs/confirmDialog';
import { errorMessage } from '../../../headless/model/errors';
import { loadPublishedShot, shotIdFromPath } from '../../share/publishedShot';
import type { Publisher } from './publisher';
import { deleteShot, fetchShot } from '../../share/shareClient';

const DELETE_PREFIX = '#delete=';

const plural = (n: number, word: string) => `${n} ${word}${n === 1 ? '' : 's'}`;
const messageOf = errorMessage;

export class ShotLinks {
  constructor(
    private readonly editor: Editor,
    private readonly publisher: Publisher,
    private readonly shares: ShareLinks,
    private readonly dialogHost: HTMLElement,
  ) {}

  /** Handles the page's address when it is a shot link. `hasWork`: as for ShareLinks.openFromLocation. */
  async openFromLocation(hasWork: boolean): Promise<void> {
    const id = shotIdFromPath(window.location.pathname);
    if (!id) return;
    const hash = window.location.hash;
    // Whatever happens next, the address becomes the editor's own (no token left on screen).
    history.replaceState(history.state, '', '/');
    await this.publisher.ready;
    if (!this.publisher.service) {
      this.editor.setStatus('This is a link to a published shot, but this page runs without the share server (npm run serve), so it cannot be opened here.', 'warning');
      return;
    }
    if (hash.startsWith(DELETE_PREFIX)) await this.offerDelete(id, hash.slice(DELETE_PREFIX.length));
    else await this.open(id, hasWork);
  }

  private async open(id: string, hasWork: boolean): Promise<void> {
    const { editor } = this;
    editor.setStatus('Opening the published shot…');
    try {
      const shot = await loadPublishedShot(id, (done, total) => editor.setStatus(`Loading the published shot's scene… ${Math.floor((100 * done) / Math.max(1, total))} %`));
      await this.shares.offer(shot.document, hasWork, 'published', shot.sceneFile, shot.partFiles);
    } catch (error) {
      editor.setStatus(`Could not open the published shot: ${messageOf(error)}${hasWork ? ' Your document was kept.' : ''}`, 'error');
    }
  }

  private async offerDelete(id: string, token: string): Promise<void> {
    const { editor } = this;
    let summary: string;
    try {
      const shot = await fetchShot(id);
      const doc = shot.document as { keyframes?: unknown[]; scene?: { kind?: string; name?: string; id?: string } };
      const scene = doc.scene?.kind === 'file' ? `"${doc.scene.name}"` : doc.scene?.kind === 'sample' ? `the ${doc.scene.id} sample` : 'no scene';
      summary = `${plural(doc.keyframes?.length ?? 0, 'keyframe')} in ${scene}, published ${new Date(shot.createdAt).toLocaleString()}`;
    } catch (error) {
      editor.setStatus(`Nothing to delete: ${messageOf(error)}`, 'error');
      return;
    }
    const confirmed = await confirmDialog(this.dialogHost, {
      title: 'Delete the published shot?',
      message: `This removes the shot ${id} (${summary}) from the share server: its links stop working for everyone. Your own document in this editor is not affected. This cannot be undone.`,
      confirmLabel: 'Delete shot',
      cancelLabel: 'Keep it',
    });
    if (!confirmed) {
      editor.setStatus('The published shot was kept.', 'info');
      return;
    }
    try {
      await deleteShot(id, token);
      editor.setStatus(`The published shot ${id} was deleted; its links no longer open it.`, 'success');
    } catch (error) {
      editor.setStatus(`The shot was not deleted: ${messageOf(error)}`, 'error');
    }
  }
}
