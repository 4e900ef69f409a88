import { expect, test } from 'vitest';
import { RateLimiter } from './rateLimit';

test('a bucket allows its burst, then refills at the hourly rate, per client', () => {
  let now = 0;
  const limiter = new RateLimiter({ burst: 3, perHour: 60 }, () => now);
  expect([1, 2, 3].map(() => limiter.take('a').ok)).toEqual([true, true, true]);
  expect(limiter.take('a')).toEqual({ ok: false, retryAfterSeconds: 60 });
  expect(limiter.take('b').ok).toBe(true);
  now += 30_000;
  expect(limiter.take('a')).toEqual({ ok: false, retryAfterSeconds: 30 });
  now += 30_000;
  expect(limiter.take('a').ok).toBe(true);
  expect(limiter.take('a').ok).toBe(false);
  now += 10 * 3_600_000;
  expect([1, 2, 3, 4].map(() => limiter.take('a').ok)).toEqual([true, true, true, false]);
});
