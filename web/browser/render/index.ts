/** Scale-safe rendering helpers: renderer setup, per-frame clip planes, camera-relative paths, screen-size glyphs. */
export { createRenderer, SHOT_BACKGROUND } from './renderer';
export { clipPlanesFor, updateClipPlanes, NEAR_FRACTION, FAR_MULTIPLE, type ClipPlanes, type ClipScene } from './clipPlanes';
export { CameraRelativePath, REANCHOR_FRACTION, type PathStyle } from './cameraRelativePath';
export { worldSizeForPixels, keepScreenSize } from './screenSize';
export { installScaleInvariantLogDepth, LOG_DEPTH_MAX_RANGE } from './logDepth';
