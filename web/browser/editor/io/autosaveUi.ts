/**
 * The editor's side of autosave (web/headless/model/autosave.ts): save after every committed
 * change, and while that fails — the storage is full, or an unreadable earlier autosave
 * that cannot be backed up is in the way — keep the autosave banner up with what helps:
 * Export JSON, and for a held autosave Download old autosave and Discard old autosave
 * (after an in-page confirm; autosave then resumes). Says so once when it works again.
 */

import type { Autosave, SaveOutcome } from '../../../headless/model/autosave';
import type { Editor, StatusAction } from '../editor';
import type { AutosaveBanner } from '../panels/autosaveBanner';
import { confirmDialog } from '../dialogs/confirmDialog';
import { downloadFile } from '../../ui/download';

export class AutosaveUi {
  /** The outcome of the last save. */
  last: SaveOutcome = { ok: true };

  constructor(
    private readonly autosave: Autosave,
    private readonly editor: Editor,
    private readonly banner: AutosaveBanner,
    private readonly exportJson: () => void,
    private readonly dialogHost: HTMLElement,
  ) {}

  /** Saves the current document; a failure shows the banner (and the status line once, when it starts). */
  save(): void {
    const outcome = this.autosave.save(this.editor.doc);
    if (!outcome.ok) {
      this.banner.show(outcome.message, this.actions(outcome));
      if (this.last.ok) this.editor.setStatus(outcome.message, 'error', this.actions(outcome));
    } else if (!this.last.ok) {
      this.banner.hide();
      this.editor.setStatus('Autosave works again.', 'success');
    }
    this.last = outcome;
  }

  /** The buttons that help with `outcome` (none when it succeeded). */
  actions(outcome: SaveOutcome = this.last): StatusAction[] {
    if (outcome.ok) return [];
    const exportJson: StatusAction = { label: 'Export JSON', run: this.exportJson };
    if (outcome.cause !== 'held') return [exportJson];
    const download: StatusAction = {
      label: 'Download old autosave',
      run: () => {
        const text = this.autosave.heldText();
        if (text !== null) downloadFile('optflowcam-unreadable-autosave.json', text, 'application/json');
      },
    };
    const discard: StatusAction = { label: 'Discard old autosave', run: () => void this.discard() };
    return [exportJson, download, discard];
  }

  private async discard(): Promise<void> {
    const yes = await confirmDialog(this.dialogHost, {
      title: 'Discard the unreadable autosave?',
      message: 'The earlier autosave cannot be opened and there is no room to back it up. Discarding it deletes it from this browser (download it first to keep a copy) and autosave resumes with your current document.',
      confirmLabel: 'Discard it',
      cancelLabel: 'Keep it',
    });
    if (!yes) return;
    this.autosave.discardHeld();
    this.save();
  }
}
