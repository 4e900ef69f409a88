/**
 * Property tests (fast-check, fixed seeds and run counts; a failure prints its seed and
 * the shrunk counterexample): random documents — valid ones over twenty orders of
 * magnitude with very uneven times, and mutated ones — go through validation, the real
 * wasm core and every exporter. Never a non-finite number in any output (nor a null where
 * a number belongs), never an untyped exception: only a CoreError, a NonFiniteCameraError,
 * an ExportLimitError or a RangeError, each with a message.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { loadTestCore } from '../analysis/testing';
import { CoreError } from '../core/index';
import { NonFiniteCameraError, checkFiniteSamples } from '../core/finiteSamples';
import { parseDocument, type CameraDocument } from '../model/document';
import { base64ToBytes } from './base64';
import { parseBakedCsv, parseBakedJson } from './baked';
import { EXPORT_FORMATS, ExportLimitError, exportDocument, previewExport, type ExportFormat, type ExportResult } from './exportDocument';
import { parseGsc } from './gsc';
import { parseNerfstudioCameraPath } from './nerfstudio';
import { documentData, mutate, mutation } from './testing/arbitraries';

const core = loadTestCore();
const SEED = 20_250_610;

/** True for the errors an export may refuse with. */
function isTypedRefusal(error: unknown): boolean {
  const typed = error instanceof CoreError || error instanceof NonFiniteCameraError || error instanceof ExportLimitError || error instanceof RangeError;
  return typed && (error as Error).message.length > 0 && (error as Error).message.length < 1000;
}

/** Every number in a JSON value, failing on null (JSON's spelling of NaN and Infinity). */
function jsonNumbers(value: unknown, where: string, out: string[]): void {
  if (value === null) out.push(`${where} is null`);
  else if (typeof value === 'number' && !Number.isFinite(value)) out.push(`${where} = ${value}`);
  else if (Array.isArray(value)) value.forEach((v, i) => jsonNumbers(v, `${where}[${i}]`, out));
  else if (typeof value === 'object') for (const [k, v] of Object.entries(value as object)) jsonNumbers(v, `${where}.${k}`, out);
}

function float32Problems(bin: Uint8Array, where: string, out: string[]): void {
  const floats = new Float32Array(bin.buffer.slice(bin.byteOffset, bin.byteOffset + (bin.byteLength & ~3)));
  const bad = floats.findIndex((x) => !Number.isFinite(x));
  if (bad >= 0) out.push(`${where} float ${bad} = ${floats[bad]}`);
}

/** What is wrong with an export's content (empty when every number is finite and it parses back). */
function outputProblems(format: ExportFormat, result: ExportResult): string[] {
  const problems: string[] = [];
  const parts = [...result.parts()];
  if (format === 'glb') {
    const bytes = parts[0] as Uint8Array;
    const view = new DataView(bytes.buffer, bytes.byteOffset);
    const jsonLength = view.getUint32(12, true);
    jsonNumbers(JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + jsonLength))), 'glb', problems);
    float32Problems(bytes.subarray(20 + jsonLength + 8), 'glb BIN', problems);
    return problems;
  }
  const text = parts.join('');
  if (format === 'gltf') {
    const json = JSON.parse(text) as { buffers: { uri: string }[] };
    jsonNumbers(json, 'gltf', problems);
    const bin = base64ToBytes(json.buffers[0]!.uri.split(',')[1]!);
    if (!bin) problems.push('gltf buffer is not base64');
    else float32Problems(bin, 'gltf buffer', problems);
  } else if (format === 'csv') {
    const csv = parseBakedCsv(text);
    if (!csv.ok) problems.push(`csv: ${csv.message}`);
    else if (csv.frames.length !== result.frames) problems.push(`csv has ${csv.frames.length} rows for ${result.frames} frames`);
  } else if (format === 'json') {
    const baked = parseBakedJson(text);
    if (!baked.ok) problems.push(`json: ${baked.message}`);
    jsonNumbers(JSON.parse(text), 'json', problems);
  } else if (format === 'nerfstudio') {
    const path = parseNerfstudioCameraPath(text);
    if (!path.ok) problems.push(`nerfstudio: ${path.message}`);
    else if (path.path.camera_path.length !== result.frames) problems.push(`nerfstudio has ${path.path.camera_path.length} cameras for ${result.frames} frames`);
    jsonNumbers(JSON.parse(text), 'nerfstudio', problems);
  } else {
    const gsc = parseGsc(text);
    if (!gsc.ok) problems.push(`gsc: ${gsc.message}`);
  }
  return problems;
}

/** Exports `doc` in every format; returns what went wrong (untyped errors, non-finite output). */
function exportProblems(doc: CameraDocument): string[] {
  const problems: string[] = [];
  const preview = previewExport(doc, core);
  if (preview.problem !== null && preview.problem.length === 0) problems.push('an empty refusal');
  for (const format of EXPORT_FORMATS) {
    try {
      problems.push(...outputProblems(format, exportDocument(doc, core, format)).map((p) => `${format}: ${p}`));
    } catch (error) {
      if (!isTypedRefusal(error)) problems.push(`${format} threw ${error instanceof Error ? `${error.name}: ${error.message}` : String(error)}`);
    }
  }
  // The editor's display path: samples are drawn only when every camera is finite.
  try {
    checkFiniteSamples(core.sampleUniform(doc.keyframes, doc.settings, 200), doc.keyframes);
  } catch (error) {
    if (!isTypedRefusal(error)) problems.push(`display sampling threw ${String(error)}`);
  }
  return problems;
}

describe('random documents → validation → core → every exporter', () => {
  it('never write a non-finite number and never throw an untyped exception', () => {
    let exported = 0;
    fc.assert(
      fc.property(documentData, (data) => {
        const read = parseDocument(JSON.parse(JSON.stringify(data)));
        if (!read.ok) {
          expect(read.issues.every((i) => typeof i.path === 'string' && i.message.length > 0)).toBe(true);
          return;
        }
        if (read.document.keyframes.length >= 2) exported++;
        expect(exportProblems(read.document)).toEqual([]);
      }),
      { seed: SEED, numRuns: 40 },
    );
    // The generator mostly makes valid documents, so the exporters really ran.
    expect(exported).toBeGreaterThan(20);
  });

  it('mutated documents are refused with messages, or read as valid documents that export safely', () => {
    fc.assert(
      fc.property(documentData, fc.array(mutation, { minLength: 1, maxLength: 3 }), (data, mutations) => {
        const input = mutations.reduce<unknown>((d, m) => mutate(d, m), data);
        const read = parseDocument(input);
        if (!read.ok) {
          expect(read.issues.length).toBeGreaterThan(0);
          for (const issue of read.issues) {
            expect(typeof issue.path).toBe('string');
            expect(issue.message.length).toBeGreaterThan(0);
            expect(issue.message.length).toBeLessThan(400);
          }
          return;
        }
        // Whatever was accepted is a valid document: it reads back unchanged, and exports safely.
        expect(parseDocument(JSON.parse(JSON.stringify(read.document)))).toEqual({ ok: true, document: read.document });
        if (read.document.keyframes.length >= 2) expect(exportProblems(read.document)).toEqual([]);
      }),
      { seed: SEED + 1, numRuns: 40 },
    );
  });
});
