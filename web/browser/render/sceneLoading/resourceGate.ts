/**
 * The one door through which opening a glTF file may load anything: a three.js LoadingManager
 * whose URL modifier maps each relative URI the pre-flight check resolved to a blob: URL of the
 * chosen file, passes data: and blob: URLs (embedded data, GLTFLoader's own image blobs) and the
 * decoder files this site serves, and refuses every other URL — so a scene can never make the
 * page fetch from the network, even where the pre-flight check missed a reference. The
 * Content-Security-Policy in index.html (connect-src 'self' blob: data:) is the second door.
 */
import * as THREE from 'three';
import { isDecoderUrl } from './gltfDecoders';

export class ResourceGate {
  readonly manager = new THREE.LoadingManager();
  /** URLs refused so far (a loader asked for something the file did not declare). */
  readonly refused: string[] = [];
  private readonly blobs = new Map<string, string>();

  /** `files`: each relative URI of the scene and the chosen file it names. */
  constructor(files: ReadonlyMap<string, Blob>) {
    for (const [uri, file] of files) this.blobs.set(uri, URL.createObjectURL(file));
    this.manager.setURLModifier((url) => this.pass(url));
  }

  private pass(url: string): string {
    const blob = this.blobs.get(url);
    if (blob) return blob;
    if (/^(data|blob):/i.test(url) || isDecoderUrl(url)) return url;
    this.refused.push(url);
    throw new Error(`the editor refused to load "${url.slice(0, 120)}", which is not one of the chosen files`);
  }

  /** Releases the blob: URLs (after parsing, which has read every file). */
  dispose(): void {
    for (const url of this.blobs.values()) URL.revokeObjectURL(url);
    this.blobs.clear();
  }
}
