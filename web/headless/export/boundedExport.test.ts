/**
 * Exports do bounded work and never write a non-finite number: the frame limit is checked
 * before anything is allocated or sampled, long paths come out in parts, glTF of 150k frames
 * does not overflow the call stack, and a sampler that returns NaN is refused with a message
 * naming where — for every format.
 */
import { describe, expect, test } from 'vitest';
import { createDocument, type CameraDocument, type Keyframe, type Settings } from '../model/document';
import { testKey } from '../model/testing';
import type { CorePath } from '../core/index';
import { bakedPath, bakedCsvParts, bakedJsonParts, writeBakedCsv } from './baked';
import { EXPORT_FORMATS, exportDocument, exportLimitProblem, MAX_EXPORT_FRAMES, previewExport, type PathSampler } from './exportDocument';
import { lookAtSamples } from './testing/samples';
import { SAMPLES_PER_PART, SAMPLE_STRIDE } from './pose';

function docWithKeys(times: number[], fps = 30): CameraDocument {
  const doc = createDocument({ kind: 'none' });
  return { ...doc, settings: { ...doc.settings, fps }, keyframes: times.map((t, i) => testKey(`k${i + 1}`, t)) };
}

/** The JSON chunk of a .glb (glTF 2.0 §4.4: 12-byte header, then the JSON chunk). */
function glbJson(bytes: Uint8Array): Record<string, unknown> {
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(12, true);
  return JSON.parse(new TextDecoder().decode(bytes.subarray(20, 20 + length))) as Record<string, unknown>;
}

/** A sampler that must not be called. */
const untouchable: PathSampler = {
  samplePath: () => {
    throw new Error('the exporter sampled a path it should have refused');
  },
};

/** Samples on a look-at helix at the requested times (no wasm needed). */
const helixSampler: PathSampler = {
  samplePath: (_keys: readonly Keyframe[], _settings: Settings, times: Float64Array) => {
    const out = lookAtSamples({ frames: times.length });
    for (let i = 0; i < times.length; i++) out[i * SAMPLE_STRIDE] = times[i]!;
    return out;
  },
};

describe('the frame limit is checked before any work', () => {
  const huge = docWithKeys([0, 1e6], 240); // valid: 1e6 s at 240 fps = 240,000,001 frames

  test.each(EXPORT_FORMATS)('%s of 240 million frames is refused at once, naming the limit', (format) => {
    expect(() => exportDocument(huge, untouchable, format)).toThrow(/240,000,001 frames.*at most 1,000,000 frames; lower the frame rate or shorten the path/);
  });

  test('the export dialog\'s preview says so without sampling', () => {
    expect(previewExport(huge, untouchable)).toEqual({
      frames: 240_000_001,
      fps: 240,
      problem: expect.stringContaining(`at most ${MAX_EXPORT_FRAMES.toLocaleString('en-US')} frames`),
      gltf: { plain: null, shifted: null },
    });
  });

  test('an export exactly at the limit is allowed', () => {
    const fps = 100;
    expect(exportLimitProblem(docWithKeys([0, (MAX_EXPORT_FRAMES - 1) / fps], fps), fps)).toBeNull();
    expect(previewExport(docWithKeys([0, MAX_EXPORT_FRAMES / fps], fps), untouchable).problem).toMatch(/1,000,001 frames/);
  });
});

describe('long paths', () => {
  test('glb (and so gltf, the same builder) of 150,000 frames (Math.min(...poses) used to overflow the stack at ~130k)', () => {
    const doc = docWithKeys([0, 5000]); // 150,001 frames at 30 fps
    const glb = exportDocument(doc, helixSampler, 'glb');
    expect(glb.frames).toBe(150_001);
    const json = glbJson([...glb.parts()][0] as Uint8Array);
    expect((json.accessors as { count: number }[])[0]!.count).toBe(150_001);
    expect((json.cameras as { perspective: { znear: number } }[])[0]!.perspective.znear).toBeGreaterThan(0);
  });

  test('CSV, baked JSON and .gsc come in parts of a thousand frames that join to the whole file', () => {
    const samples = lookAtSamples({ frames: 2500 });
    const csv = [...bakedCsvParts(samples, 30)];
    expect(csv.map((p) => p.split('\n').length - 1)).toEqual([1, SAMPLES_PER_PART, SAMPLES_PER_PART, 500]);
    expect(csv.join('')).toBe(writeBakedCsv(samples, 30));
    expect([...bakedJsonParts(samples, 30)].join('')).toBe(`${JSON.stringify(bakedPath(samples, 30), null, 1)}\n`);
    const empty = new Float64Array(0);
    expect([...bakedJsonParts(empty, 30)].join('')).toBe(`${JSON.stringify(bakedPath(empty, 30), null, 1)}\n`);
    const gsc = [...exportDocument(docWithKeys([0, 2499 / 30]), helixSampler, 'gsc').parts()];
    expect(gsc.length).toBe(4);
    expect(Math.max(...gsc.map((p) => (p as string).length))).toBeLessThan(250_000);
  });
});

describe('never a non-finite camera in an export', () => {
  /** The path of three keyframes at 0, 1e-5 and 1 s with NaN cameras after 0.6 s, as the core once returned. */
  const uneven = docWithKeys([0, 1e-5, 1]);
  const nanSampler: PathSampler = {
    samplePath: (keys, settings, times) => {
      const out = helixSampler.samplePath(keys, settings, times);
      for (let i = 0; i < times.length; i++) if (times[i]! > 0.6) out.fill(Number.NaN, i * SAMPLE_STRIDE + 1, (i + 1) * SAMPLE_STRIDE);
      return out;
    },
  };

  test.each(EXPORT_FORMATS)('%s is refused, naming the time and the keyframes around it', (format) => {
    expect(() => exportDocument(uneven, nanSampler, format)).toThrow(/no valid camera at 0\.633 s, between keyframes B and C.*space them more evenly/);
  });

  test('with constant-speed timing too', () => {
    const retimed = { ...uneven, settings: { ...uneven.settings, timing: { mode: 'constant-speed' as const, ease: 'in-out' as const } } };
    // A path whose arc length grows as its time (speed 1), sampled by nanSampler.
    const keyTimes = Float64Array.from(retimed.keyframes.map((k) => k.time));
    const ones = new Float64Array(keyTimes.length - 1).fill(1);
    const path = {
      sampleAt: (times: Float64Array) => nanSampler.samplePath(retimed.keyframes, retimed.settings, times),
      arcLengthTable: () => ({ times: keyTimes, lengths: keyTimes, total: keyTimes[keyTimes.length - 1]!, chordSpeeds: ones, startSpeeds: ones, endSpeeds: ones }),
      free: () => {},
    } as unknown as CorePath;
    const sampler: PathSampler = { ...nanSampler, path: () => path };
    expect(() => exportDocument(retimed, sampler, 'csv')).toThrow(/no valid camera/);
  });

  test('a zero quaternion counts as no camera', () => {
    const zeroRotation: PathSampler = {
      samplePath: (keys, settings, times) => {
        const out = helixSampler.samplePath(keys, settings, times);
        out.fill(0, 7, 11);
        return out;
      },
    };
    expect(() => exportDocument(uneven, zeroRotation, 'glb')).toThrow(/no valid camera at 0\.000 s, between keyframes A and B/);
  });
});
