import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { JsonScanner, KEPT_CHARS, MAX_DEPTH, type JsonPath, type JsonScalar } from './jsonScan';

/** Scans `text` fed in pieces of `piece` characters; the scalars seen, or the error message. */
function scan(text: string, piece = text.length || 1): { ok: true; scalars: [JsonPath, JsonScalar][] } | { ok: false; message: string } {
  const scalars: [JsonPath, JsonScalar][] = [];
  const scanner = new JsonScanner((path, value) => scalars.push([path, value]));
  try {
    for (let i = 0; i < text.length; i += piece) scanner.push(text.slice(i, i + piece));
    scanner.end();
    return { ok: true, scalars };
  } catch (error) {
    return { ok: false, message: (error as Error).message };
  }
}

function parses(text: string): boolean {
  try {
    JSON.parse(text);
    return true;
  } catch {
    return false;
  }
}

describe('JsonScanner', () => {
  test('accepts exactly what JSON.parse accepts, in any chunking', () => {
    fc.assert(
      fc.property(fc.json(), fc.integer({ min: 1, max: 7 }), (text, piece) => {
        expect(scan(text, piece).ok).toBe(true);
      }),
      // Found in CI: two equal pieces in a row (':"' then ':"') once shared their quote positions.
      // Seeded like the other property tests (80,000 random runs of both properties passed on 2026-12-20).
      { seed: 20261220, examples: [['{" ":4.182667445997273e-286,":":""}', 2]] },
    );
    expect(scan('{"a":"b",":":":"}', 2).ok).toBe(true);
    const pieces = fc.constantFrom('{', '}', '[', ']', ',', ':', '"a"', '"\\u00e9"', '"\\x"', '1', '-0.5e3', '01', 'true', 'nul', ' ', '\n', '"', '\\', '\u0001');
    fc.assert(
      fc.property(fc.array(pieces, { maxLength: 12 }), fc.integer({ min: 1, max: 5 }), (parts, piece) => {
        const text = parts.join('');
        expect(scan(text, piece).ok, JSON.stringify(text)).toBe(parses(text));
      }),
      { seed: 20261220, numRuns: 3000 },
    );
  });

  test('reports scalars with their paths; strings are kept up to KEPT_CHARS', () => {
    const long = 'x'.repeat(KEPT_CHARS + 10);
    const result = scan(JSON.stringify({ asset: { version: '2.0' }, buffers: [{ uri: 'data:,A' }, { uri: long, n: 3 }], ok: null, 'k\u00e9y': 'caf\\u00e9' }), 3);
    expect(result).toEqual({
      ok: true,
      scalars: [
        [['asset', 'version'], { kind: 'string', text: '2.0', cut: false }],
        [['buffers', 0, 'uri'], { kind: 'string', text: 'data:,A', cut: false }],
        [['buffers', 1, 'uri'], { kind: 'string', text: 'x'.repeat(KEPT_CHARS), cut: true }],
        [['buffers', 1, 'n'], { kind: 'number', text: '3', cut: false }],
        [['ok'], { kind: 'literal', text: 'null', cut: false }],
        [['k\u00e9y'], { kind: 'string', text: 'caf\\u00e9', cut: false }],
      ],
    });
    expect(scan('{"a": "\\u00e9\\n"}')).toMatchObject({ ok: true, scalars: [[['a'], { text: '\u00e9\n' }]] });
  });

  test('errors name what and where; nesting is bounded', () => {
    expect(scan('{"a": 1,}')).toEqual({ ok: false, message: 'a "}" where a member name was expected at character 9' });
    expect(scan('[1 2]')).toEqual({ ok: false, message: 'a "2" where "," or "]" was expected at character 4' });
    expect(scan('{"a": ')).toEqual({ ok: false, message: 'unexpected end of the JSON text at character 7' });
    expect(scan('[]]')).toMatchObject({ ok: false, message: expect.stringContaining('after the end of the JSON value') });
    expect(scan('['.repeat(MAX_DEPTH) + ']'.repeat(MAX_DEPTH)).ok).toBe(true);
    expect(scan('['.repeat(MAX_DEPTH + 1))).toMatchObject({ ok: false, message: expect.stringContaining(`nesting deeper than ${MAX_DEPTH}`) });
  });
});
