/**
 * Everything that moves a camera path in or out of the editor, composed once for the action
 * registry: project JSON (export, import, drop), path exports (glTF, baked cameras, Gaia Sky)
 * share links, and Publish with its shot links.
 */

import type { ExportFormat } from '../../../headless/export/exportDocument';
import type { Editor } from '../editor';
import type { SceneController } from '../sceneController';
import type { SceneListing } from '../../render/sceneLoading/sceneCatalog';
import { DocumentLoader } from './documentLoader';
import { gltfNeedsOriginShift, openExportDialog } from './exportDialog';
import { exportAndDownload, exportBlocker } from './pathExport';
import { ProjectFiles } from './projectFiles';
import { ShareLinks } from './shareLinks';
import { Publisher } from '../publish/publisher';
import { ShotLinks } from '../publish/shotLinks';

export class EditorIo {
  readonly files: ProjectFiles;
  readonly shares: ShareLinks;
  /** Publish to the share server, and opening its shot links. */
  readonly publisher: Publisher;
  readonly shots: ShotLinks;
  /** Replacing the document and naming scenes (sceneName). */
  readonly loader: DocumentLoader;

  constructor(
    private readonly editor: Editor,
    private readonly scenes: SceneController,
    listings: readonly SceneListing[],
    private readonly dialogHost: HTMLElement,
  ) {
    const loader = new DocumentLoader(editor, scenes, listings);
    this.loader = loader;
    this.files = new ProjectFiles(loader, dialogHost);
    this.shares = new ShareLinks(loader, dialogHost);
    this.publisher = new Publisher(editor, scenes, dialogHost);
    this.shots = new ShotLinks(editor, this.publisher, this.shares, dialogHost);
  }

  /** True when the path can be sampled and written (≥ 2 keyframes, core loaded, no error). */
  canExportPath(): boolean {
    return exportBlocker(this.editor) === null;
  }

  openExportDialog(format: ExportFormat = 'glb'): void {
    openExportDialog(this.dialogHost, this.editor, format, () => this.scenes.includableContent());
  }

  /**
   * "Export glTF": downloads the .glb at once when float32 is precise enough; otherwise
   * opens the export dialog on glTF with the warning and the origin shift offered.
   */
  exportGltf(): void {
    if (this.canExportPath() && gltfNeedsOriginShift(this.editor)) {
      this.editor.setStatus('This path loses precision in glTF’s float32: choose the origin shift or a 64-bit format.', 'warning');
      this.openExportDialog('glb');
      return;
    }
    exportAndDownload(this.editor, 'glb');
  }
}
