/** Short, plain descriptions of untrusted values for issue messages. Never interprets strings. */

const MAX_SHOWN_STRING = 40;

/** e.g. `200`, `NaN`, `"abc"`, `an array`, `an object`, `nothing` (undefined). */
export function describeValue(value: unknown): string {
  if (value === undefined) return 'nothing';
  if (value === null) return 'null';
  if (typeof value === 'number') return String(value);
  if (typeof value === 'string') {
    const shown = value.length > MAX_SHOWN_STRING ? `${value.slice(0, MAX_SHOWN_STRING)}…` : value;
    return `the text ${JSON.stringify(shown)}`;
  }
  if (typeof value === 'boolean') return String(value);
  if (Array.isArray(value)) return `a list of ${value.length}`;
  if (typeof value === 'object') return 'an object';
  return `a ${typeof value}`;
}

/** A list of allowed strings for a message: `"a", "b" or "c"`. */
export function describeChoices(choices: readonly string[]): string {
  const quoted = choices.map((c) => JSON.stringify(c));
  if (quoted.length <= 1) return quoted.join('');
  return `${quoted.slice(0, -1).join(', ')} or ${quoted[quoted.length - 1]}`;
}

export function isPlainObject(value: unknown): value is Record<string, unknown> {
  return typeof value === 'object' && value !== null && !Array.isArray(value);
}
