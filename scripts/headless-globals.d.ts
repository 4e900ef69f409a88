/**
 * The web-platform APIs that both browsers and Node (≥ 18) provide: the only
 * globals the headless layers (everything under web/headless/)
 * may use. tsconfig.headless.json type-checks those folders with this file and
 * no DOM library, so any use of `document`, `window`, a canvas or another
 * browser-only API there is a compile error (ARCHITECTURE.md, "Layers").
 */
declare class TextEncoder {
  encode(input?: string): Uint8Array;
}
declare class TextDecoder {
  constructor(label?: string, options?: { fatal?: boolean });
  decode(input?: ArrayBufferView | ArrayBuffer): string;
}
type BufferSource = ArrayBufferView | ArrayBuffer;
/** Only the feature check of web/headless/core/index.ts (coreLoadFailure). */
declare namespace WebAssembly {
  function validate(bytes: BufferSource): boolean;
}
/** Blob (Node ≥ 18 and browsers): web/headless/renderOptions/sphericalMetadata.ts edits finished video files as Blob slices. */
type BlobPart = BufferSource | Blob | string;
declare class Blob {
  constructor(parts?: BlobPart[], options?: { type?: string });
  readonly size: number;
  readonly type: string;
  slice(start?: number, end?: number, contentType?: string): Blob;
  arrayBuffer(): Promise<ArrayBuffer>;
}
/** structuredClone (Node ≥ 17 and browsers). */
declare function structuredClone<T>(value: T): T;
