/**
 * nerfstudio's `camera_path.json` (web/headless/export/nerfstudio.ts reads and writes the schema) as
 * recordings: its baked `camera_path` (one camera per rendered frame; frame *i* at *i* / fps
 * with ns-render's rate, frames / `seconds`) and, when it has two or more, its `keyframes` at
 * the viewer's times (the running sum of their transitions). Cameras are OpenGL
 * camera-to-world (captureRecording.ts `fromOpenGlCameraToWorld`).
 */
import { keyframeTimes, parseNerfstudioCameraPath, type NerfstudioCameraPath } from '../export/nerfstudio';
import { fromOpenGlCameraToWorld } from './captureRecording';
import { ImportError, type RecordedFrame, type Recording } from './recording';
import { orthonormalView } from './vec';

const rows = (m: readonly number[]) => [m.slice(0, 4), m.slice(4, 8), m.slice(8, 12)];

function frame(m: readonly number[], fovDeg: number, time: number, what: string): RecordedFrame {
  const pose = fromOpenGlCameraToWorld(rows(m));
  const view = orthonormalView(pose.forward, pose.up);
  if (!view) throw new ImportError(`${what}: the matrix is not a camera rotation`);
  const vfov = (fovDeg * Math.PI) / 180;
  if (!(vfov > 0 && vfov < Math.PI)) throw new ImportError(`${what}: the field of view ${fovDeg}° is outside (0°, 180°)`);
  return { time, eye: pose.eye, ...view, vfov };
}

export interface NerfstudioPathSource {
  choices: string[];
  record(i: number): Recording;
}

function baked(path: NerfstudioCameraPath, name: string): Recording {
  const n = path.camera_path.length;
  if (n < 2) throw new ImportError(`the camera_path has ${n} camera${n === 1 ? '' : 's'}; a path needs at least 2`);
  // ns-render plays the cameras at len(camera_path) / seconds frames per second.
  const rate = n / path.seconds;
  const fps = Math.abs(rate - Math.round(rate)) < 1e-9 * rate ? Math.round(rate) : rate;
  const frames = path.camera_path.map((c, i) => frame(c.camera_to_world, c.fov, i / fps, `camera_path[${i}]`));
  return {
    format: 'nerfstudio', name, frames, fps, aspect: path.camera_path[0]!.aspect, fovFromFile: true,
    notes: [`nerfstudio camera path: ${n} baked cameras over ${path.seconds} s (${Number(fps.toFixed(3))} fps, as ns-render plays them), ${path.render_width}×${path.render_height}.`],
  };
}

function keyed(path: NerfstudioCameraPath, name: string): Recording {
  const times = keyframeTimes(path);
  const frames = path.keyframes.map((k, i) => frame(k.matrix, k.fov, times[i]!, `keyframes[${i}]`));
  return {
    format: 'nerfstudio', name, frames, fps: path.fps, aspect: path.keyframes[0]!.aspect, fovFromFile: true,
    notes: [
      `nerfstudio keyframes: ${frames.length}, at the viewer's transition times (0–${times[times.length - 1]!.toFixed(2)} s).`,
      ...(path.is_cycle ? ['The path is a loop in nerfstudio; the import ends at the last keyframe.'] : []),
    ],
  };
}

export function openNerfstudioPath(text: string, name: string): NerfstudioPathSource {
  const parsed = parseNerfstudioCameraPath(text);
  if (!parsed.ok) throw new ImportError(parsed.message);
  const path = parsed.path;
  const recorders = [
    { label: `Baked camera path (${path.camera_path.length} cameras)`, record: () => baked(path, name) },
    ...(path.keyframes.length >= 2 ? [{ label: `Keyframes (${path.keyframes.length})`, record: () => keyed(path, name) }] : []),
  ];
  recorders[0]!.record(); // a file that is no usable path is refused before any dialog
  return { choices: recorders.map((r) => r.label), record: (i) => recorders[i]!.record() };
}
