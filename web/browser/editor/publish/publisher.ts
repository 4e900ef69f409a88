/**
 * The Publish action: turns the current shot into a short link on the share server that
 * served this page. A document made for the user's own glTF/GLB, splat or point cloud uploads
 * that file first, and every file added to the scene (Add to scene…) — each skipped when the
 * server already holds it: scenes are stored by SHA-256; a sample scene travels as its id. Without a share server (`npm start`, static hosting) the button stays
 * visible but disabled, and a click says how to get one.
 */
import { savedDocument, sceneFilesOf, type CameraDocument } from '../../../headless/model/document';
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
    return this.info ? null : NO_SERVICE_REASON;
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
    // The scene file and every file added to it, each uploaded on its own (the limit is per file).
    const files: SceneUpload[] = sceneFilesOf(doc.scene).map((f) => ({ ...f, file: this.scenes.fileFor(f.sha256) }));
    const tooBig = files.find((f) => f.file && f.file.size > maxSceneBytes);
    if (tooBig?.file) return editor.setStatus(`The scene "${tooBig.name}" is ${megabytes(tooBig.file.size)}; this share server accepts scene files up to ${megabytes(maxSceneBytes)} each (its --max-upload).`, 'error');

    const dialog = new PublishDialog(this.dialogHost);
    try {
      const uploaded: string[] = [];
      for (const f of files) if (await this.ensureScene(f, dialog)) uploaded.push(f.name);
      dialog.progress('Publishing the camera document…');
      let result: PublishResult;
      try {
        result = await publishDocument(json, dialog.signal);
      } catch (error) {
        // The server collected a scene file between the check and the publish: upload, then retry once.
        if (!(error instanceof ShareApiError && error.code === 'scene-missing')) throw error;
        for (const f of files) if (f.file && !(await hasScene(f.sha256))) await this.upload(f, dialog);
        result = await publishDocument(json, dialog.signal);
      }
      const absolute = (path: string) => new URL(path, window.location.origin).href;
      dialog.published({ url: absolute(result.url), playerUrl: absolute(result.playerUrl), deleteUrl: absolute(result.deleteUrl) }, `${sceneNote(doc, files, uploaded)} Editing afterwards does not change it: publish again for a new link.`, copyText);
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

  /** Makes sure the server holds one of the document's scene files; true when it was uploaded now. */
  private async ensureScene(f: SceneUpload, dialog: PublishDialog): Promise<boolean> {
    dialog.progress(`Checking whether the server has "${f.name}"…`);
    if (await hasScene(f.sha256)) return false;
    if (!f.file) {
      throw new ShareApiError(`This document was made for the scene file "${f.name}", which is neither open in this page nor on the server. Open it with Open scene… (or Add to scene… for an added file), then publish again.`, 0, 'scene-not-open');
    }
    await this.upload(f, dialog);
    return true;
  }

  private async upload(f: SceneUpload, dialog: PublishDialog): Promise<void> {
    if (!f.file) return;
    const text = `Uploading the scene "${f.name}"…`;
    dialog.progress(text, 0, f.file.size);
    await uploadScene(f.file, f.sha256, (done, total) => dialog.progress(text, done, total), dialog.signal);
  }
}

/** One of the document's scene files and this page's copy of it (null when the page does not have it). */
interface SceneUpload {
  name: string;
  sha256: string;
  file: File | null;
}

/** What the dialog says about the scene: which files were uploaded, which the server had. */
function sceneNote(doc: CameraDocument, files: readonly SceneUpload[], uploaded: readonly string[]): string {
  if (files.length === 0) return 'The sample scene travels as its name.';
  const quoted = (names: readonly string[]) => names.map((n) => `"${n}"`).join(', ');
  const had = files.map((f) => f.name).filter((n) => !uploaded.includes(n));
  const sample = doc.scene.kind === 'sample' ? 'The sample scene travels as its name. ' : '';
  if (files.length === 1) return `${sample}The scene${sample ? ' file' : ''} ${quoted([files[0]!.name])} ${uploaded.length > 0 ? 'was uploaded with it' : 'was already on the server'}.`;
  return `${sample}${uploaded.length > 0 ? `Uploaded with it: ${quoted(uploaded)}.` : ''}${uploaded.length > 0 && had.length > 0 ? ' ' : ''}${had.length > 0 ? `Already on the server: ${quoted(had)}.` : ''}`;
}
async function copyText(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}
