/**
 * Per-client rate limits: one token bucket per (client, kind of request). A bucket holds up
 * to `burst` requests and refills at `perHour` requests an hour, so a client may publish in
 * bursts (a team pasting many shots) but not flood the server. Idle buckets are forgotten,
 * so memory stays bounded by the clients seen in the last refill period.
 */

export interface RateRule {
  /** Requests allowed at once. */
  burst: number;
  /** Sustained requests per hour. */
  perHour: number;
}

export type RateVerdict = { ok: true } | { ok: false; retryAfterSeconds: number };

const HOUR_MS = 3_600_000;
/** Above this many buckets, full (idle) ones are dropped before adding another. */
const PRUNE_ABOVE = 10_000;

interface Bucket {
  tokens: number;
  at: number;
}

export class RateLimiter {
  private readonly buckets = new Map<string, Bucket>();

  constructor(
    private readonly rule: RateRule,
    private readonly now: () => number = Date.now,
  ) {}

  /** Takes one request from `client`'s bucket. */
  take(client: string): RateVerdict {
    const { burst, perHour } = this.rule;
    const t = this.now();
    let bucket = this.buckets.get(client);
    if (!bucket) {
      if (this.buckets.size >= PRUNE_ABOVE) this.prune(t);
      bucket = { tokens: burst, at: t };
      this.buckets.set(client, bucket);
    }
    bucket.tokens = Math.min(burst, bucket.tokens + ((t - bucket.at) * perHour) / HOUR_MS);
    bucket.at = t;
    if (bucket.tokens >= 1) {
      bucket.tokens -= 1;
      return { ok: true };
    }
    const waitMs = ((1 - bucket.tokens) * HOUR_MS) / perHour;
    return { ok: false, retryAfterSeconds: Math.max(1, Math.ceil(waitMs / 1000)) };
  }

  /** Drops buckets that have refilled completely (they behave exactly like new ones). */
  private prune(t: number): void {
    const { burst, perHour } = this.rule;
    for (const [client, b] of this.buckets) {
      if (b.tokens + ((t - b.at) * perHour) / HOUR_MS >= burst) this.buckets.delete(client);
    }
  }
}
