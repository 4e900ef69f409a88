/**
 * A COLMAP model (colmapModel.ts) as recordings: its registered images in name order
 * (captureRecording.ts), FOV and aspect from each image's camera (cameraIntrinsics.ts).
 * A COLMAP 4 rig of several cameras offers one recording per camera of the rig (their
 * images interleaved would jump between viewpoints), then all images together.
 */
import { colmapCameraView } from './cameraIntrinsics';
import { readColmapModel, type ColmapFiles, type ColmapImage, type ColmapModel } from './colmapModel';
import { captureRecording, fromOpenCvWorldToCamera, rotationOfWxyz, type CaptureCamera } from './captureRecording';
import { ImportError, type Recording } from './recording';

export interface ColmapChoice {
  label: string;
  /** The camera ids whose images this recording holds; null: all. */
  cameraIds: number[] | null;
}

export function colmapChoices(model: ColmapModel): ColmapChoice[] {
  const count = (ids: number[]) => model.images.filter((im) => ids.includes(im.cameraId)).length;
  const all: ColmapChoice = { label: `All ${model.images.length} images`, cameraIds: null };
  const perCamera = model.rigs.flatMap((rig, r) => rig.map((id) => ({ label: `Rig ${r + 1}, camera ${id} (${count([id])} images)`, cameraIds: [id] })));
  return perCamera.length > 0 ? [...perCamera, all] : [all];
}

function cameraOf(model: ColmapModel, image: ColmapImage): CaptureCamera & { describe: string; caveat?: string } {
  const camera = model.cameras.get(image.cameraId);
  if (!camera) throw new ImportError(`image "${image.name}" uses camera ${image.cameraId}, which the cameras file does not list`);
  const view = colmapCameraView(camera.model, camera.width, camera.height, camera.params, `camera ${camera.id}`);
  const pose = fromOpenCvWorldToCamera(rotationOfWxyz(image.q), image.t);
  return { name: image.name, ...pose, vfov: view.vfov, aspect: view.aspect, describe: view.describe, ...(view.caveat ? { caveat: view.caveat } : {}) };
}

/** Reads recording `choice` of `model` (see colmapChoices). */
export function recordColmap(model: ColmapModel, choice: ColmapChoice, name: string, fps?: number): Recording {
  const images = choice.cameraIds ? model.images.filter((im) => choice.cameraIds!.includes(im.cameraId)) : model.images;
  if (images.length === 0) throw new ImportError('the COLMAP model has no registered images');
  const cameras = images.map((im) => cameraOf(model, im));
  const used = [...new Set(images.map((im) => im.cameraId))];
  const first = cameras[0]!;
  const notes = [
    `COLMAP model (${model.encoding}): ${images.length} registered images, ${used.length} camera${used.length === 1 ? '' : 's'}; FOV from the camera model (${first.describe}${used.length > 1 ? ', first image' : ''}).`,
    ...new Set(cameras.flatMap((c) => (c.caveat ? [`${c.caveat}.`] : []))),
  ];
  return captureRecording(cameras, { format: 'colmap', name, fps, notes });
}

/** Opens the model once; `record(i)` reads choice i. */
export function openColmap(files: ColmapFiles, name: string): { choices: ColmapChoice[]; record(i: number, fps?: number): Recording } {
  const model = readColmapModel(files);
  const choices = colmapChoices(model);
  const recording = (i: number, fps?: number) => recordColmap(model, choices[i]!, name, fps);
  return { choices, record: recording };
}
