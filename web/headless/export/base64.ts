/**
 * Base64 (RFC 4648 §4, padded) and base64url (§5, unpadded) for byte arrays, identical in the
 * browser and in Node (no `btoa`/`Buffer` dependence, no string-length limits from
 * `String.fromCharCode(...bytes)`). The decoder is strict: it rejects any character outside
 * the alphabet and impossible lengths, returning `undefined` instead of throwing.
 */

const STD = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/';
const URL = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

function encode(bytes: Uint8Array, alphabet: string, pad: boolean): string {
  const out: string[] = [];
  let i = 0;
  for (; i + 2 < bytes.length; i += 3) {
    const n = (bytes[i]! << 16) | (bytes[i + 1]! << 8) | bytes[i + 2]!;
    out.push(alphabet.charAt(n >> 18), alphabet.charAt((n >> 12) & 63), alphabet.charAt((n >> 6) & 63), alphabet.charAt(n & 63));
  }
  const rest = bytes.length - i;
  if (rest === 1) {
    const n = bytes[i]! << 16;
    out.push(alphabet.charAt(n >> 18), alphabet.charAt((n >> 12) & 63), pad ? '==' : '');
  } else if (rest === 2) {
    const n = (bytes[i]! << 16) | (bytes[i + 1]! << 8);
    out.push(alphabet.charAt(n >> 18), alphabet.charAt((n >> 12) & 63), alphabet.charAt((n >> 6) & 63), pad ? '=' : '');
  }
  return out.join('');
}

function decode(text: string, alphabet: string): Uint8Array | undefined {
  const s = text.replace(/=+$/, '');
  if (s.length % 4 === 1) return undefined;
  const lookup = new Map<string, number>();
  for (let k = 0; k < 64; k++) lookup.set(alphabet.charAt(k), k);
  const out = new Uint8Array(Math.floor((s.length * 3) / 4));
  let acc = 0;
  let bits = 0;
  let o = 0;
  for (const ch of s) {
    const v = lookup.get(ch);
    if (v === undefined) return undefined;
    acc = ((acc << 6) | v) & 0xffffff;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out[o++] = (acc >> bits) & 0xff;
    }
  }
  return out;
}

export function bytesToBase64(bytes: Uint8Array): string {
  return encode(bytes, STD, true);
}

export function base64ToBytes(text: string): Uint8Array | undefined {
  return decode(text, STD);
}

export function bytesToBase64Url(bytes: Uint8Array): string {
  return encode(bytes, URL, false);
}

export function base64UrlToBytes(text: string): Uint8Array | undefined {
  return decode(text, URL);
}
