// Deterministic benchmark keyframes (the same generator as core-rs/benches/spline.rs):
// a tour with zooms by up to 30× and turns, one FOV (45°), 2 s apart.
export function tour(n) {
  let seed = 12345;
  const rnd = () => {
    seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
    return seed / 4294967296;
  };
  return Array.from({ length: n }, (_, i) => {
    const poi = [rnd() * 20 - 10, rnd() * 4, rnd() * 20 - 10];
    const dist = 0.5 * 30 ** rnd();
    const az = rnd() * 2 * Math.PI;
    const el = 0.1 + rnd() * 0.9;
    const dir = [Math.cos(az) * Math.cos(el), Math.sin(el), Math.sin(az) * Math.cos(el)];
    rnd(); // (the FOV draw; the benchmark paths keep one FOV, the common case)
    const fov = 45;
    return { id: `k${i}`, time: i * 2, poi, eyeOffset: dir.map((d) => d * dist), up: [0, 1, 0], fov, origin: 'user' };
  });
}
