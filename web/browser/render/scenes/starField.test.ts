import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { buildStarField, GALACTIC_CENTRE, generateGalaxyStars, HOME_STARS, STAR_FIELD_COUNTS, temperatureColour } from './starField';

describe('star field', () => {
  it('is deterministic: two generations give the same stars', () => {
    const a = generateGalaxyStars();
    const b = generateGalaxyStars();
    expect(b.count).toBe(a.count);
    expect(Buffer.from(b.positions.buffer).equals(Buffer.from(a.positions.buffer))).toBe(true);
    expect(Buffer.from(b.colors.buffer).equals(Buffer.from(a.colors.buffer))).toBe(true);
  });

  it('colours stars by temperature: red dwarfs red, the Sun warm white, B stars blue', () => {
    const [r3, , b3] = temperatureColour(3000);
    expect(r3).toBeGreaterThan(b3 + 100);
    const sun = temperatureColour(5800);
    expect(Math.min(...sun)).toBeGreaterThan(200);
    const [r20, , b20] = temperatureColour(20000);
    expect(b20).toBeGreaterThan(r20);
  });

  it('builds about a million stars spanning the galaxy, picks the home star and a disc star, and disposes', () => {
    const content = buildStarField();
    let points = 0;
    let disposed = 0;
    let chunks = 0;
    content.root.traverse((o) => {
      if (o instanceof THREE.Points) {
        chunks++;
        points += o.geometry.getAttribute('position').count;
        o.geometry.addEventListener('dispose', () => disposed++);
      }
    });
    const c = STAR_FIELD_COUNTS;
    expect(points).toBeGreaterThan(0.95e6);
    expect(points).toBeLessThanOrEqual(c.neighbourhood + c.disc + c.bulge + c.clusters * c.clusterStars + HOME_STARS.length);
    expect(content.bounds.radius).toBeGreaterThan(5e4);
    expect(content.bounds.radius).toBeLessThan(2e5);
    // From 6 AU, the ray through the home star hits it, not a star behind it.
    const eye = new THREE.Vector3(-2.7e-5, 3.3e-5, 9e-5);
    const home = content.pick!(new THREE.Ray(eye, eye.clone().negate().normalize()), 1e-3);
    // Where the GPU draws it: its chunk's f64 origin plus a float32 offset, well under a pixel (1e-3 rad) off.
    expect(home!.length() / eye.length()).toBeLessThan(1e-4);
    // From far above the galactic centre, a ray straight down hits a bulge star within a few pixels.
    const above = new THREE.Vector3(GALACTIC_CENTRE[0], 1e5, GALACTIC_CENTRE[2]);
    const hit = content.pick!(new THREE.Ray(above, new THREE.Vector3(0, -1, 0)), 1e-3);
    expect(hit).not.toBeNull();
    expect(Math.hypot(hit!.x - above.x, hit!.z - above.z) / (above.y - hit!.y)).toBeLessThanOrEqual(4e-3 * 1.0001);
    content.dispose();
    expect(disposed).toBe(chunks);
  });
});
