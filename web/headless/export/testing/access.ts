/**
 * Test-only bounds-checked element access, for tests compiled with `noUncheckedIndexedAccess`:
 * an index that is out of range fails the test with a message naming the index and the length,
 * instead of a `TypeError` on `undefined` further down (or a silent `undefined` in an assertion).
 */

/** Element `i` (0-based, non-negative) of `items`; throws a `RangeError` when out of range. */
export function at<T>(items: ArrayLike<T>, i: number, what = 'item'): T {
  if (!Number.isInteger(i) || i < 0 || i >= items.length) {
    throw new RangeError(`${what} ${i} is out of range (length ${items.length})`);
  }
  return items[i] as T;
}

/** The last element of `items`; throws a `RangeError` when `items` is empty. */
export function last<T>(items: ArrayLike<T>, what = 'item'): T {
  return at(items, items.length - 1, what);
}
