/**
 * The `.splat` layout (antimatter15's web viewer, read by Spark and most web viewers): no
 * header, 32 bytes a splat — position 3 × f32, linear scale 3 × f32, colour RGBA u8 (A the
 * opacity), rotation 4 × u8 (w x y z, each round(q·128 + 128)). No third-party writer of this
 * format is on npm without its viewer, so our fixtures use this one (tests state it).
 */
export function writeAntimatterSplat(set) {
  const out = new Uint8Array(set.count * 32);
  const v = new DataView(out.buffer);
  for (let i = 0; i < set.count; i++) {
    const o = i * 32;
    for (let c = 0; c < 3; c++) v.setFloat32(o + 4 * c, set.position[3 * i + c], true);
    for (let c = 0; c < 3; c++) v.setFloat32(o + 12 + 4 * c, set.scale[3 * i + c], true);
    for (let c = 0; c < 3; c++) out[o + 24 + c] = Math.round(255 * Math.min(1, Math.max(0, set.color[3 * i + c])));
    out[o + 27] = Math.round(255 * set.opacity[i]);
    const q = set.rotation.subarray(4 * i, 4 * i + 4);
    const len = Math.hypot(q[0], q[1], q[2], q[3]) || 1;
    for (let c = 0; c < 4; c++) out[o + 28 + c] = Math.min(255, Math.max(0, Math.round((q[c] / len) * 128 + 128)));
  }
  return out;
}
