/** The part of the `gltf-validator` npm package (no bundled types) that the export tests use. */
declare module 'gltf-validator' {
  export interface ValidatorMessage { code: string; message: string; severity: number; pointer?: string }
  export interface ValidationReport {
    issues: { numErrors: number; numWarnings: number; numInfos: number; numHints: number; messages: ValidatorMessage[]; truncated: boolean };
  }
  export function validateBytes(data: Uint8Array, options?: Record<string, unknown>): Promise<ValidationReport>;
  const validator: { validateBytes: typeof validateBytes };
  export default validator;
}
