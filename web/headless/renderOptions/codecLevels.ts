/**
 * WebCodecs codec strings for a picture size, frame rate and bitrate: the
 * lowest level of each codec whose limits hold them, so a decoder knows what
 * it is in for and the encoder accepts the size (Chromium refuses H.264
 * frames larger than the level allows).
 *
 * H.264: High profile, `avc1.6400LL` (ITU-T H.264 Table A-1: frame size and
 * macroblock rate; the High profile's bitrate limit is 1.25 × MaxBR).
 * VP9: profile 0, 8 bit, `vp09.00.LL.08` (VP9 spec Annex A: picture size and
 * luma sample rate). AV1: Main profile, main tier, 8 bit, `av01.0.LLM.08`
 * (AV1 spec Annex A: MaxPicSize and MaxDisplayRate).
 */

export type VideoCodecId = 'avc' | 'vp9' | 'av1';

interface AvcLevel { idc: number; maxFrameMbs: number; maxMbPerSecond: number; maxKbps: number }
/** H.264 levels 3.0 … 6.2 (Table A-1). */
const AVC_LEVELS: readonly AvcLevel[] = [
  { idc: 30, maxFrameMbs: 1620, maxMbPerSecond: 40500, maxKbps: 10000 },
  { idc: 31, maxFrameMbs: 3600, maxMbPerSecond: 108000, maxKbps: 14000 },
  { idc: 32, maxFrameMbs: 5120, maxMbPerSecond: 216000, maxKbps: 20000 },
  { idc: 40, maxFrameMbs: 8192, maxMbPerSecond: 245760, maxKbps: 20000 },
  { idc: 41, maxFrameMbs: 8192, maxMbPerSecond: 245760, maxKbps: 50000 },
  { idc: 42, maxFrameMbs: 8704, maxMbPerSecond: 522240, maxKbps: 50000 },
  { idc: 50, maxFrameMbs: 22080, maxMbPerSecond: 589824, maxKbps: 135000 },
  { idc: 51, maxFrameMbs: 36864, maxMbPerSecond: 983040, maxKbps: 240000 },
  { idc: 52, maxFrameMbs: 36864, maxMbPerSecond: 2073600, maxKbps: 240000 },
  { idc: 60, maxFrameMbs: 139264, maxMbPerSecond: 4177920, maxKbps: 240000 },
  { idc: 61, maxFrameMbs: 139264, maxMbPerSecond: 8355840, maxKbps: 480000 },
  { idc: 62, maxFrameMbs: 139264, maxMbPerSecond: 16711680, maxKbps: 800000 },
];
/** The High profile may use 1.25 × the level's MaxBR (Table A-2, cpbBrVclFactor 1250 / 1000). */
const AVC_HIGH_BITRATE_FACTOR = 1.25;

interface PictureLevel { id: number; maxPicture: number; maxSampleRate: number }
/** VP9 levels 1 … 6.2 (luma picture size, luma samples per second). */
const VP9_LEVELS: readonly PictureLevel[] = [
  { id: 10, maxPicture: 36864, maxSampleRate: 829440 },
  { id: 11, maxPicture: 73728, maxSampleRate: 2764800 },
  { id: 20, maxPicture: 122880, maxSampleRate: 4608000 },
  { id: 21, maxPicture: 245760, maxSampleRate: 9216000 },
  { id: 30, maxPicture: 552960, maxSampleRate: 20736000 },
  { id: 31, maxPicture: 983040, maxSampleRate: 36864000 },
  { id: 40, maxPicture: 2228224, maxSampleRate: 83558400 },
  { id: 41, maxPicture: 2228224, maxSampleRate: 160432128 },
  { id: 50, maxPicture: 8912896, maxSampleRate: 311951360 },
  { id: 51, maxPicture: 8912896, maxSampleRate: 588251136 },
  { id: 52, maxPicture: 8912896, maxSampleRate: 1176502272 },
  { id: 60, maxPicture: 35651584, maxSampleRate: 1176502272 },
  { id: 61, maxPicture: 35651584, maxSampleRate: 2353004544 },
  { id: 62, maxPicture: 35651584, maxSampleRate: 4706009088 },
];
/** AV1 levels 2.0 … 6.3 by seq_level_idx (MaxPicSize, MaxDisplayRate). */
const AV1_LEVELS: readonly PictureLevel[] = [
  { id: 0, maxPicture: 147456, maxSampleRate: 4423680 },
  { id: 1, maxPicture: 278784, maxSampleRate: 8363520 },
  { id: 4, maxPicture: 665856, maxSampleRate: 19975680 },
  { id: 5, maxPicture: 1065024, maxSampleRate: 31950720 },
  { id: 8, maxPicture: 2359296, maxSampleRate: 70778880 },
  { id: 9, maxPicture: 2359296, maxSampleRate: 141557760 },
  { id: 12, maxPicture: 8912896, maxSampleRate: 267386880 },
  { id: 13, maxPicture: 8912896, maxSampleRate: 534773760 },
  { id: 14, maxPicture: 8912896, maxSampleRate: 1069547520 },
  { id: 15, maxPicture: 8912896, maxSampleRate: 1069547520 },
  { id: 16, maxPicture: 35651584, maxSampleRate: 1069547520 },
  { id: 17, maxPicture: 35651584, maxSampleRate: 2139095040 },
  { id: 18, maxPicture: 35651584, maxSampleRate: 4278190080 },
  { id: 19, maxPicture: 35651584, maxSampleRate: 4278190080 },
];

const hex2 = (n: number) => n.toString(16).padStart(2, '0');
const dec2 = (n: number) => String(n).padStart(2, '0');

function avcLevel(width: number, height: number, fps: number, bitrate: number): AvcLevel | undefined {
  const mbs = Math.ceil(width / 16) * Math.ceil(height / 16);
  return AVC_LEVELS.find((l) => {
    // A side may not exceed sqrt(8 · MaxFS) macroblocks (A.3.1 h/i).
    const maxSide = Math.sqrt(8 * l.maxFrameMbs);
    return mbs <= l.maxFrameMbs && Math.ceil(width / 16) <= maxSide && Math.ceil(height / 16) <= maxSide && mbs * fps <= l.maxMbPerSecond && bitrate <= l.maxKbps * 1000 * AVC_HIGH_BITRATE_FACTOR;
  });
}

function pictureLevel(levels: readonly PictureLevel[], width: number, height: number, fps: number): PictureLevel | undefined {
  const picture = width * height;
  return levels.find((l) => picture <= l.maxPicture && picture * fps <= l.maxSampleRate);
}

/**
 * The codec string for `codec` at `width`×`height`, `fps` frames per second and `bitrate`
 * bits per second, or null when no level of the codec holds them.
 */
export function codecString(codec: VideoCodecId, width: number, height: number, fps: number, bitrate: number): string | null {
  switch (codec) {
    case 'avc': {
      const level = avcLevel(width, height, fps, bitrate);
      return level ? `avc1.6400${hex2(level.idc)}` : null;
    }
    case 'vp9': {
      const level = pictureLevel(VP9_LEVELS, width, height, fps);
      return level ? `vp09.00.${dec2(level.id)}.08` : null;
    }
    case 'av1': {
      const level = pictureLevel(AV1_LEVELS, width, height, fps);
      return level ? `av01.0.${dec2(level.id)}M.08` : null;
    }
  }
}
