import { describe, expect, it } from 'vitest';
import { bytesToBase64 } from '../export/base64';
import { dataUriSource } from './byteSource';
import { resolveRelative, uriKind } from './uri';

describe('uriKind', () => {
  it('tells embedded data, files beside the glTF and everything else apart', () => {
    expect(uriKind('data:application/octet-stream;base64,AAAA')).toBe('data');
    for (const uri of ['scene.bin', 'textures/wood.png', '../shared/a.bin', 'my%20file.bin', 'tex\\a.png']) expect(uriKind(uri)).toBe('relative');
    for (const uri of ['https://a.b/c', 'HTTP://a', '//host/x', '/abs/x', '\\\\server\\share', 'blob:x', 'file:///x', 'C:/x.png', 'javascript:alert(1)']) expect(uriKind(uri)).toBe('external');
  });
});

describe('resolveRelative', () => {
  it('decodes, normalises and stays inside the chosen folder', () => {
    expect(resolveRelative('my%20file.bin', '')).toBe('my file.bin');
    expect(resolveRelative('./textures/wood.png', 'model')).toBe('model/textures/wood.png');
    expect(resolveRelative('textures\\wood.png', '')).toBe('textures/wood.png');
    expect(resolveRelative('../shared/a.bin', 'model')).toBe('shared/a.bin');
    expect(resolveRelative('../a.bin', '')).toBeUndefined();
    expect(resolveRelative('%E0%A4%A', '')).toBeUndefined();
  });
});

describe('dataUriSource', () => {
  it('decodes any byte range of a base64 payload without decoding the rest', async () => {
    const bytes = Uint8Array.from({ length: 1000 }, (_v, i) => (i * 37 + 11) & 0xff);
    for (const n of [1000, 999, 998]) {
      const source = dataUriSource(`data:application/octet-stream;base64,${bytesToBase64(bytes.subarray(0, n))}`)!;
      expect(source.size).toBe(n);
      for (const [offset, length] of [[0, 10], [1, 2], [500, 33], [n - 5, 100], [0, n]] as const) {
        expect([...(await source.read(offset, length))]).toEqual([...bytes.subarray(offset, Math.min(n, offset + length))]);
      }
    }
  });

  it('reads percent-encoded payloads and refuses malformed ones', async () => {
    expect([...(await dataUriSource('data:,a%20b')!.read(0, 10))]).toEqual([97, 32, 98]);
    expect(dataUriSource('data:no-comma')).toBeUndefined();
    expect(dataUriSource('data:;base64,AAAAA')).toBeUndefined();
  });
});
