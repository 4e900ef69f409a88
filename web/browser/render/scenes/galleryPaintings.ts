/**
 * Nine procedural "paintings" for the gallery scene, each a function
 * (u, v) ∈ [0, 1]² → sRGB, v up. Painted in code, no image files.
 */
import { fractalNoise, mix, type Rgb } from './procedural';

export type Painting = (u: number, v: number) => Rgb;

const cream: Rgb = [0.95, 0.93, 0.87];

function mondrian(u: number, v: number): Rgb {
  const lines = [0.28, 0.62, 0.86];
  const rows = [0.35, 0.7];
  const onLine = lines.some((x) => Math.abs(u - x) < 0.014) || rows.some((y) => Math.abs(v - y) < 0.014);
  if (onLine) return [0.07, 0.07, 0.08];
  if (u < 0.28 && v > 0.7) return [0.82, 0.12, 0.1];
  if (u > 0.62 && u < 0.86 && v < 0.35) return [0.1, 0.22, 0.62];
  if (u > 0.86 && v > 0.35 && v < 0.7) return [0.96, 0.8, 0.1];
  return cream;
}

function sunset(u: number, v: number): Rgb {
  if (v > 0.38) {
    const sky = mix([0.98, 0.55, 0.25], [0.25, 0.2, 0.5], (v - 0.38) / 0.62);
    const d = Math.hypot(u - 0.5, v - 0.46);
    return d < 0.12 ? [1, 0.86, 0.55] : mix([1, 0.75, 0.4], sky, Math.min(1, (d - 0.12) / 0.1 + 0.6));
  }
  const ripple = Math.sin(v * 140 + Math.sin(u * 18) * 2) * 0.5 + 0.5;
  const glow = Math.max(0, 1 - Math.abs(u - 0.5) * 5) * ripple;
  return mix([0.12, 0.16, 0.34], [1, 0.7, 0.4], glow * 0.8);
}

function target(u: number, v: number): Rgb {
  const r = Math.hypot(u - 0.5, v - 0.5);
  const palette: Rgb[] = [[0.85, 0.3, 0.2], [0.95, 0.85, 0.6], [0.15, 0.35, 0.55], [0.95, 0.7, 0.2], [0.2, 0.2, 0.25]];
  return palette[Math.floor(r * 18) % palette.length] ?? cream;
}

function mountains(u: number, v: number): Rgb {
  let color: Rgb = mix([0.75, 0.85, 0.95], [0.45, 0.62, 0.85], v);
  for (let layer = 0; layer < 4; layer++) {
    const ridge = 0.65 - layer * 0.14 + 0.12 * fractalNoise(u * (3 + layer), layer * 7.3, 5, 40 + layer);
    if (v < ridge) color = mix([0.3, 0.42, 0.55], [0.12, 0.2, 0.22], layer / 3);
  }
  return color;
}

function waves(u: number, v: number): Rgb {
  const phase = Math.sin((u * 10 + Math.sin(v * 12) * 0.6) * Math.PI);
  return phase > 0 ? [0.08, 0.08, 0.1] : [0.96, 0.95, 0.92];
}

function checker(u: number, v: number): Rgb {
  const x = u - 0.5;
  const y = v - 0.5;
  const r = Math.hypot(x, y);
  const bulge = 1 / (0.6 + r * 1.6);
  const cell = (Math.floor(x * 14 * bulge + 100) + Math.floor(y * 14 * bulge + 100)) % 2;
  return cell === 0 ? [0.85, 0.2, 0.35] : [0.98, 0.9, 0.85];
}

function swirl(u: number, v: number): Rgb {
  const a = Math.atan2(v - 0.62, u - 0.55);
  const r = Math.hypot(u - 0.55, v - 0.62);
  const s = Math.sin(a * 3 + r * 30 + fractalNoise(u * 5, v * 5, 3, 7) * 4);
  const sky = mix([0.1, 0.18, 0.45], [0.35, 0.55, 0.85], s * 0.5 + 0.5);
  if (r < 0.07) return [0.98, 0.88, 0.4];
  if (v < 0.22 + 0.06 * Math.sin(u * 9)) return [0.1, 0.12, 0.15];
  return sky;
}

function colorField(u: number, v: number): Rgb {
  const soft = (x: number, lo: number, hi: number): number =>
    Math.min(1, Math.max(0, Math.min(x - lo, hi - x) / 0.04));
  const grain = fractalNoise(u * 30, v * 30, 3, 99) * 0.06;
  const top = soft(u, 0.1, 0.9) * soft(v, 0.55, 0.9);
  const bottom = soft(u, 0.1, 0.9) * soft(v, 0.1, 0.47);
  let c: Rgb = [0.45, 0.12, 0.12];
  c = mix(c, [0.92, 0.48, 0.18], top);
  c = mix(c, [0.25, 0.08, 0.12], bottom);
  return [c[0] + grain, c[1] + grain, c[2] + grain];
}

function dots(u: number, v: number): Rgb {
  const n = 16;
  const cx = (Math.floor(u * n) + 0.5) / n;
  const cy = (Math.floor(v * n) + 0.5) / n;
  const size = 0.45 * (0.3 + 0.7 * Math.abs(Math.sin(cx * 5 + cy * 3)));
  const inside = Math.hypot(u - cx, v - cy) * n < size;
  return inside ? mix([0.1, 0.55, 0.6], [0.95, 0.45, 0.3], cy) : [0.97, 0.96, 0.9];
}

/** The nine paintings in hanging order: west wall (south→north), north wall (west→east), east wall (north→south). */
export const GALLERY_PAINTINGS: readonly Painting[] = [mondrian, sunset, target, mountains, waves, checker, swirl, colorField, dots];
