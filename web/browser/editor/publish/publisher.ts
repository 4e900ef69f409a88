/**
 * The Publish action: turns the current shot into a short link on the share server that
 * served this page. A document made for the user's own glTF/GLB uploads that file first
 * (skipped when the server already holds it: scenes are stored by SHA-256); a sample scene
 * travels as its id. Without a share server (`npm start`, static hosting) the button stays
 * visible but disabled, and a click says how to get one.
 */
import { savedDocument, scenePartsOf, type CameraDocument } from '../../../headless/model/document';
import type { Editor } from '../editor';
import type { SceneController } from '../sceneController';
import { errorMessage } from '../../../headless/model/errors';
import { PublishDialog } from './publishDialog';
import { detectShareService, hasScene, publishDocument, ShareApiError, uploadScene, type PublishResult, type ShareServiceInfo } from '../../share/shareClient';

export const NO_SERVICE_REASON = 'Publishing needs the share server: start the editor with npm run serve (this page was started without it, e.g. by npm start).';
const CHECKING_REASON = 'Looking for the share server…';

const MB = 1e6;
const megabytes = (bytes: number) => `${(bytes / MB).toFixed(bytes < 10 * MB ? 1 : 0)} MB`;

export class Publisher {
  private info: ShareServiceInfo | null = null;
  private checked = false;
  /** Settles once the share server was looked for. */
  readonly ready: Promise<void>;

  constructor(
    private readonly editor: Editor,
    private readonly scenes: SceneController,
    private readonly dialogHost: HTMLElement,
  ) {
    this.ready = detectShareService().then((info) => {
      this.info = info;
      this.checked = true;
      editor.requestRefresh();
    });
  }

  /** The share server's limits, when there is one. */
  get service(): ShareServiceInfo | null {
    return this.info;
  }

  /** Why Publish cannot run in this page, or null when it can. */
  unavailableReason(): string | null {
    if (!this.checked) return CHECKING_REASON;
    if (!this.info) return NO_SERVICE_REASON;
    const parts = scenePartsOf(this.editor.doc.scene).length;
    if (parts > 0) return `Publish uploads a scene of one file, and this scene has ${parts} added file${parts === 1 ? '' : 's'} (Add to scene…). Remove ${parts === 1 ? 'it' : 'them'} under Scene parts to publish, or share the document with Export JSON and the files.`;
    return null;
  }

  async publish(): Promise<void> {
    const { editor } = this;
    const reason = this.unavailableReason();
    if (reason || !this.info) return editor.setStatus(reason ?? NO_SERVICE_REASON, 'warning');
    const doc = editor.doc;
    if (doc.keyframes.length === 0) return editor.setStatus('There is nothing to publish yet: add keyframes first (Add keyframe, K).', 'warning');
    const json = JSON.stringify(savedDocument(doc));
    const { maxDocumentBytes, maxSceneBytes } = this.info.limits;
    const documentBytes = new TextEncoder().encode(json).length;
    if (documentBytes > maxDocumentBytes) return editor.setStatus(`The document is ${megabytes(documentBytes)}; this share server accepts documents up to ${megabytes(maxDocumentBytes)}.`, 'error');
    const file = doc.scene.kind === 'file' ? this.scenes.fileFor(doc.scene.sha256) : null;
    if (file && file.size > maxSceneBytes) return editor.setStatus(`The scene "${file.name}" is ${megabytes(file.size)}; this share server accepts scenes up to ${megabytes(maxSceneBytes)} (its --max-upload).`, 'error');

    const dialog = new PublishDialog(this.dialogHost);
    try {
      const uploaded = await this.ensureScene(doc, file, dialog);
      dialog.progress('Publishing the camera document…');
      let result: PublishResult;
      try {
        result = await publishDocument(json, dialog.signal);
      } catch (error) {
        // The server collected the scene between the check and the publish: upload, then retry once.
        if (!(error instanceof ShareApiError && error.code === 'scene-missing' && file)) throw error;
        await this.upload(file, doc, dialog);
        result = await publishDocument(json, dialog.signal);
      }
      const absolute = (path: string) => new URL(path, window.location.origin).href;
      const sceneNote = doc.scene.kind === 'file' ? (uploaded ? `The scene "${doc.scene.name}" was uploaded with it.` : `The scene "${doc.scene.name}" was already on the server.`) : 'The sample scene travels as its name.';
      dialog.published({ url: absolute(result.url), playerUrl: absolute(result.playerUrl), deleteUrl: absolute(result.deleteUrl) }, `${sceneNote} Editing afterwards does not change it: publish again for a new link.`, copyText);
      editor.setStatus(`Published: ${absolute(result.url)}`, 'success');
    } catch (error) {
      if ((error as Error).name === 'AbortError' || !dialog.isOpen) {
        editor.setStatus('Publishing was cancelled; nothing was published.', 'info');
        return;
      }
      const message = errorMessage(error);
      dialog.failed(`Publishing failed: ${message}`);
      editor.setStatus(`Publishing failed: ${message}`, 'error');
    }
  }

  /** Makes sure the server holds the document's scene file; true when it was uploaded now. */
  private async ensureScene(doc: CameraDocument, file: File | null, dialog: PublishDialog): Promise<boolean> {
    if (doc.scene.kind !== 'file') return false;
    dialog.progress(`Checking whether the server has "${doc.scene.name}"…`);
    if (await hasScene(doc.scene.sha256)) return false;
    if (!file) {
      throw new ShareApiError(`This document was made for the scene file "${doc.scene.name}", which is neither open in this page nor on the server. Open it with Open scene…, then publish again.`, 0, 'scene-not-open');
    }
    await this.upload(file, doc, dialog);
    return true;
  }

  private async upload(file: File, doc: CameraDocument, dialog: PublishDialog): Promise<void> {
    if (doc.scene.kind !== 'file') return;
    const text = `Uploading the scene "${doc.scene.name}"…`;
    dialog.progress(text, 0, file.size);
    await uploadScene(file, doc.scene.sha256, (done, total) => dialog.progress(text, done, total), dialog.signal);
  }
}

async function copyText(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}
