import { describe, expect, test } from 'vitest';
import { deflateSync } from 'fflate';
import { DOCUMENT_VERSION, parseDocument } from '../model/document';
import { bytesToBase64Url } from './base64';
import {
  decodeShareFragment, encodeShareFragment, encodeShareLink, isShareFragment, MAX_FRAGMENT_CHARS, MAX_INFLATED_BYTES,
} from './share';
import { at } from './testing/access';
import { editorLikeDocument } from './testing/documents';
import { versionOneDocument } from '../model/testing';

const BASE = 'https://example.org/optflowcam/';
const fragmentOf = (bytes: Uint8Array) => `#doc=v1.${bytesToBase64Url(bytes)}`;
const deflateText = (text: string) => deflateSync(new TextEncoder().encode(text), { level: 9 });

function expectFailure(hash: string, pattern: RegExp): void {
  const r = decodeShareFragment(hash);
  expect(r.ok, `expected failure for ${hash.slice(0, 40)}…`).toBe(false);
  if (!r.ok) expect(r.message).toMatch(pattern);
}

/** Largest keyframe count whose link (BASE + fragment) is at most `limit` characters. */
function largestFitting(limit: number): number {
  let n = 2;
  while (encodeShareLink(editorLikeDocument(n + 1), BASE).url.length <= limit) n++;
  return n;
}

describe('share links', () => {
  test('round trip is deep-equal to what parseDocument gives', () => {
    for (const n of [0, 1, 3, 20]) {
      const doc = editorLikeDocument(n);
      const link = encodeShareLink(doc, `${BASE}#old`);
      expect(link.url.startsWith(`${BASE}#doc=v1.`)).toBe(true);
      expect(link.sceneFileRequired).toBeUndefined();
      const r = decodeShareFragment(new URL(link.url).hash);
      if (!r.ok) throw new Error(r.message);
      const expected = parseDocument(doc);
      if (!expected.ok) throw new Error('fixture invalid');
      expect(r.document).toEqual(expected.document);
      expect(r.document).toEqual(doc);
    }
  });

  test('a user file scene travels as a reference and is flagged on both ends', () => {
    const scene = { kind: 'file' as const, name: 'my scan.glb', sha256: 'a'.repeat(64) };
    const link = encodeShareLink(editorLikeDocument(3, scene), BASE);
    expect(link.sceneFileRequired).toEqual({ name: 'my scan.glb', sha256: 'a'.repeat(64) });
    const r = decodeShareFragment(link.fragment);
    expect(r).toMatchObject({ ok: true, sceneFileRequired: { name: 'my scan.glb' } });
  });

  test('measured link lengths (reported in docs/formats.md)', () => {
    const lengths = [3, 6, 20].map((n) => encodeShareLink(editorLikeDocument(n), BASE).url.length);
    const fit8 = largestFitting(8 * 1024);
    const fit32 = largestFitting(32 * 1024);
    console.log(`share link lengths with base "${BASE}" (${BASE.length} chars): 3 keys ${lengths[0]}, 6 keys ${lengths[1]}, 20 keys ${lengths[2]}; largest count within 8 KiB: ${fit8}, within 32 KiB: ${fit32}`);
    expect(at(lengths, 0)).toBeLessThan(at(lengths, 1));
    expect(at(lengths, 1)).toBeLessThan(at(lengths, 2));
    expect(fit8).toBeGreaterThanOrEqual(20);
    expect(fit32).toBeGreaterThan(fit8);
  });

  test('damaged, truncated and non-base64 links give clear messages', () => {
    const fragment = encodeShareFragment(editorLikeDocument(6));
    // Cut anywhere: a length of 4k+1 is impossible base64, others fail inside the inflater.
    for (const cut of [1, 2, 3, 4]) expectFailure(fragment.slice(0, fragment.length - 40 - cut), /damaged/);
    const deflated = deflateText(JSON.stringify(editorLikeDocument(6)));
    expectFailure(fragmentOf(deflated.slice(0, deflated.length >> 1)), /damaged or truncated/);
    const middle = Math.floor(fragment.length / 2);
    const flipped = fragment.slice(0, middle) + (fragment[middle] === 'A' ? 'B' : 'A') + fragment.slice(middle + 1);
    const r = decodeShareFragment(flipped);
    expect(r.ok).toBe(false); // either undecodable, not JSON or not a valid document: all are messages
    expectFailure('#doc=v1.abc$%^', /not valid base64url/);
    expectFailure('#doc=v1.', /not valid base64url/);
    expectFailure('#doc=v1.A', /not valid base64url/);
    expectFailure('#doc=v9.AAAA', /version "v9"/);
    expectFailure('#doc=', /version ""/);
    expectFailure('#section-2', /does not contain a shared document/);
    expectFailure(fragmentOf(deflateText('{"format": "optflowcam-document", "version": 1')), /not valid JSON/);
    expectFailure(fragmentOf(deflateSync(new Uint8Array([0xff, 0xfe, 0x80]))), /UTF-8/);
    expectFailure(fragmentOf(deflateText('{"format": "something-else"}')), /not valid/);
    expect(decodeShareFragment(undefined as unknown as string)).toEqual({ ok: false, message: 'The share link is not text.' });
    expect(isShareFragment('#doc=v1.x')).toBe(true);
    expect(isShareFragment('#top')).toBe(false);
  });

  test('oversized fragments and zip bombs are refused without inflating them', () => {
    expectFailure('#doc=v1.' + 'A'.repeat(MAX_FRAGMENT_CHARS), /too long/);
    const bomb = fragmentOf(deflateSync(new Uint8Array(16 * 1024 * 1024).fill(0x20), { level: 9 }));
    expect(bomb.length).toBeLessThan(MAX_FRAGMENT_CHARS);
    const started = performance.now();
    expectFailure(bomb, /larger than 1 MiB/);
    expect(performance.now() - started, 'stopping early should be fast').toBeLessThan(1000);
    // Just under the cap is fine as far as size goes (then rejected as content).
    expectFailure(fragmentOf(deflateSync(new Uint8Array(MAX_INFLATED_BYTES).fill(0x20))), /not valid JSON/);
  });

  test('script-bearing text: bad ids are rejected by name, other strings come back as inert data', () => {
    const doc = editorLikeDocument(3);
    at(doc.keyframes, 0).id = '<script>alert(1)</script>';
    const r = decodeShareFragment(encodeShareFragment(doc));
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.message).toMatch(/keyframes\[0\]\.id/);
    const name = '<img src=x onerror=alert(1)>.glb';
    const withFile = editorLikeDocument(3, { kind: 'file', name, sha256: 'b'.repeat(64) });
    const back = decodeShareFragment(encodeShareFragment(withFile));
    expect(back).toMatchObject({ ok: true, sceneFileRequired: { name } });
  });
});

describe('links from the version-1 editor', () => {
  test('still open: the absolute eyes migrate to eye offsets', () => {
    const v1 = versionOneDocument([
      { time: 0, eye: [0, 2, 8], poi: [0, 0, 0] },
      { time: 3, eye: [6, 1, 2], poi: [5, 0, 0], fov: 30, origin: 'inserted' },
    ]);
    const r = decodeShareFragment(fragmentOf(deflateText(JSON.stringify(v1))));
    if (!r.ok) throw new Error(r.message);
    expect(r.document.version).toBe(DOCUMENT_VERSION);
    expect(r.document.keyframes.map((k) => [k.id, k.poi, k.eyeOffset])).toEqual([['k1', [0, 0, 0], [0, 2, 8]], ['k2', [5, 0, 0], [1, 1, 2]]]);
  });
});
