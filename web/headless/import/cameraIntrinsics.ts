/**
 * The field of view of a capture camera from its intrinsics: COLMAP's camera models (the
 * table of `src/colmap/sensor/models.h`, ids as `cameras.bin` stores them) and nerfstudio's
 * `fl_x`/`fl_y`/`w`/`h`.
 *
 * The editor's camera is a pinhole with the principal point at the image centre, so a camera
 * becomes its vertical FOV `2·atan(h / (2·f_y))` (f_y = f for the single-focal models) and the
 * aspect `w / h` of its image. Distortion parameters are not used: the pinhole of the same
 * focal length shows the undistorted image (nerfstudio and 3DGS train on undistorted images
 * too). Fisheye models keep that pinhole FOV (a note says so); an equirectangular camera has
 * none, and the editor's default is assumed with a note.
 */
import { DEFAULT_FOV } from '../model/document';
import { ImportError } from './recording';

export interface CameraModel {
  id: number;
  name: string;
  /** Parameters stored per camera. */
  params: number;
  /** Where the focal lengths are: one `f` (index 0), or `fx, fy` (indices 0, 1); none for equirectangular. */
  focal: 'f' | 'fxfy' | 'none';
  fisheye: boolean;
}

const model = (id: number, name: string, params: number, focal: CameraModel['focal'], fisheye = false): CameraModel => ({ id, name, params, focal, fisheye });

/** COLMAP 4's camera models (pycolmap 4.2.1 lists the same ids, names and parameter counts). */
export const COLMAP_CAMERA_MODELS: readonly CameraModel[] = [
  model(0, 'SIMPLE_PINHOLE', 3, 'f'),
  model(1, 'PINHOLE', 4, 'fxfy'),
  model(2, 'SIMPLE_RADIAL', 4, 'f'),
  model(3, 'RADIAL', 5, 'f'),
  model(4, 'OPENCV', 8, 'fxfy'),
  model(5, 'OPENCV_FISHEYE', 8, 'fxfy', true),
  model(6, 'FULL_OPENCV', 12, 'fxfy'),
  model(7, 'FOV', 5, 'fxfy', true),
  model(8, 'SIMPLE_RADIAL_FISHEYE', 4, 'f', true),
  model(9, 'RADIAL_FISHEYE', 5, 'f', true),
  model(10, 'THIN_PRISM_FISHEYE', 12, 'fxfy', true),
  model(11, 'RAD_TAN_THIN_PRISM_FISHEYE', 16, 'fxfy', true),
  model(12, 'SIMPLE_DIVISION', 4, 'f'),
  model(13, 'DIVISION', 5, 'fxfy'),
  model(14, 'SIMPLE_FISHEYE', 3, 'f', true),
  model(15, 'FISHEYE', 4, 'fxfy', true),
  model(16, 'EUCM', 6, 'fxfy', true),
  model(17, 'EQUIRECTANGULAR', 2, 'none'),
];

export function colmapModelById(id: number): CameraModel | undefined {
  return COLMAP_CAMERA_MODELS.find((m) => m.id === id);
}

export function colmapModelByName(name: string): CameraModel | undefined {
  return COLMAP_CAMERA_MODELS.find((m) => m.name === name);
}

/** What a capture camera shows, for the recording. */
export interface CameraView {
  /** Vertical FOV, radians, in (0, π). */
  vfov: number;
  /** Image width / height. */
  aspect: number;
  /** How the FOV was found, for the import notes (e.g. "PINHOLE 1920×1080, f_y 1500 px"). */
  describe: string;
  /** Set when the FOV is an approximation or an assumption. */
  caveat?: string;
}

function checkedSize(width: number, height: number, what: string): void {
  if (!(Number.isFinite(width) && Number.isFinite(height) && width > 0 && height > 0)) {
    throw new ImportError(`${what}: the image size ${width}×${height} is not positive`);
  }
}

/** The pinhole view of focal length `fy` (pixels) on a `width`×`height` image. */
export function pinholeView(fy: number, width: number, height: number, what: string): { vfov: number; aspect: number } {
  checkedSize(width, height, what);
  if (!(fy > 0 && Number.isFinite(fy))) throw new ImportError(`${what}: the focal length ${fy} is not a positive number`);
  return { vfov: 2 * Math.atan(height / (2 * fy)), aspect: width / height };
}

const round = (v: number) => Number(v.toPrecision(6));

/** The view of a COLMAP camera (`params` as the model stores them). Throws ImportError on a model it does not know. */
export function colmapCameraView(m: CameraModel, width: number, height: number, params: readonly number[], what: string): CameraView {
  if (params.length !== m.params) throw new ImportError(`${what}: a ${m.name} camera has ${m.params} parameters, this one ${params.length}`);
  const size = `${width}×${height}`;
  if (m.focal === 'none') {
    checkedSize(width, height, what);
    return {
      vfov: (DEFAULT_FOV * Math.PI) / 180,
      aspect: width / height,
      describe: `${m.name} ${size}`,
      caveat: `${m.name} cameras have no perspective field of view; assumed ${DEFAULT_FOV}° vertical`,
    };
  }
  const fy = m.focal === 'f' ? params[0]! : params[1]!;
  const view = pinholeView(fy, width, height, what);
  return {
    ...view,
    describe: `${m.name} ${size}, f${m.focal === 'f' ? '' : '_y'} ${round(fy)} px`,
    ...(m.fisheye ? { caveat: `${m.name} is a fisheye model: the FOV is that of the pinhole with its focal length (the undistorted centre of the image)` } : {}),
  };
}
