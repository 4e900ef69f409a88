/** Scale-safe rendering helpers: renderer setup, per-frame clip planes, camera-relative paths, screen-size glyphs. */
export { createRenderer, SHOT_BACKGROUND } from './renderer';
export { clipPlanesFor, updateClipPlanes, NEAR_FRACTION, FAR_MULTIPLE, type ClipPlanes, type ClipScene } from './clip-planes';
export { CameraRelativePath, REANCHOR_FRACTION, type PathStyle } from './camera-relative-path';
export { worldSizeForPixels, keepScreenSize } from './screen-size';
export { installScaleInvariantLogDepth, LOG_DEPTH_MAX_RANGE } from './log-depth';
