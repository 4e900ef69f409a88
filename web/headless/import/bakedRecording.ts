/**
 * Our baked cameras (web/headless/export/baked.ts: CSV or JSON, one camera per frame) as a recording.
 * They carry the POI, which the import keeps. The CSV has no fps column: its rate is the
 * median spacing of the times.
 */
import { parseBakedCsv, parseBakedJson, type BakedFrame } from '../export/baked';
import { ImportError, rateOf, type RecordedFrame, type Recording } from './recording';
import { cameraForward } from '../export/pose';
import { orthonormalView } from './vec';

function framesOf(baked: readonly BakedFrame[]): RecordedFrame[] {
  return baked.map((f, i) => {
    const view = orthonormalView(cameraForward(f.quaternion), f.up);
    if (!view) throw new ImportError(`frame ${i + 1}: the quaternion's view direction is parallel to up`);
    const vfov = (f.vfovDeg * Math.PI) / 180;
    if (!(vfov > 0 && vfov < Math.PI)) throw new ImportError(`frame ${i + 1}: the field of view ${f.vfovDeg}° is outside (0°, 180°)`);
    if (i > 0 && !(f.time > baked[i - 1]!.time)) throw new ImportError(`frame ${i + 1}: time ${f.time} s is not after ${baked[i - 1]!.time} s`);
    return { time: f.time, eye: f.eye, ...view, vfov, poi: f.poi };
  });
}

export function recordBaked(text: string, name: string, format: 'csv' | 'json'): Recording {
  const parsed = format === 'csv' ? parseBakedCsv(text) : parseBakedJson(text);
  if (!parsed.ok) throw new ImportError(parsed.message);
  const baked = 'frames' in parsed ? parsed.frames : parsed.path.frames;
  if (baked.length < 2) throw new ImportError(`the file has ${baked.length} frame${baked.length === 1 ? '' : 's'}; a path needs at least 2`);
  const frames = framesOf(baked);
  const fps = 'path' in parsed ? parsed.path.fps : rateOf(frames.map((f) => f.time));
  if (fps === null) throw new ImportError('the frames all have the same time');
  return { format, name, frames, fps, fovFromFile: true, notes: [`${frames.length} baked cameras at ${Number(fps.toFixed(3))} fps, with their POI.`] };
}
