/**
 * Shot ids and delete tokens, both from the operating system's CSPRNG (node:crypto
 * randomBytes), encoded as base64url. Only a token's SHA-256 is stored, so a copy of the
 * database does not let anyone delete shots; tokens are compared in constant time.
 */
import { createHash, randomBytes, timingSafeEqual } from 'node:crypto';

/** 96 random bits: 16 base64url characters, far beyond guessing even for a busy server. */
export const SHOT_ID_BYTES = 12;
/** 256 random bits: 43 base64url characters. */
export const DELETE_TOKEN_BYTES = 32;

export const SHOT_ID_PATTERN = /^[A-Za-z0-9_-]{16}$/;
export const SHA256_HEX_PATTERN = /^[0-9a-f]{64}$/;

export function newShotId(): string {
  return randomBytes(SHOT_ID_BYTES).toString('base64url');
}

export function newDeleteToken(): string {
  return randomBytes(DELETE_TOKEN_BYTES).toString('base64url');
}

/** Lowercase hex SHA-256 of a token, as stored. */
export function tokenDigest(token: string): string {
  return createHash('sha256').update(token, 'utf8').digest('hex');
}

/** True when `token` hashes to `digest`, compared in constant time. */
export function tokenMatches(token: string, digest: string): boolean {
  const a = Buffer.from(tokenDigest(token), 'hex');
  const b = Buffer.from(digest, 'hex');
  return a.length === b.length && timingSafeEqual(a, b);
}
