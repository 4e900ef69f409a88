import { it } from 'vitest';
import { generateGalaxyStars } from './star-field';
import { buildPointTree } from '../points/pointIndex';
it('time', () => {
  let t0 = performance.now();
  const s = generateGalaxyStars();
  console.log('gen ms', performance.now() - t0, s.count);
  t0 = performance.now();
  const p = s.positions.slice(0, 3 * s.count);
  buildPointTree(p, s.count, []);
  console.log('tree no attr ms', performance.now() - t0);
  t0 = performance.now();
  const p2 = s.positions.slice(0, 3 * s.count);
  buildPointTree(p2, s.count, [{ array: s.colors, itemSize: 3 }, { array: s.sizes, itemSize: 1 }]);
  console.log('tree attr ms', performance.now() - t0);
});
