/**
 * Free TCP ports on 127.0.0.1 for the servers the tests start (PostgreSQL, SeaweedFS, share
 * servers in child processes), which need a port number before they start. With
 * OPTFLOWCAM_TEST_PORT_BASE set, ports come from [base, base + 900) (a machine shared by
 * several developers gives each a range); otherwise from 20000–30000. `withGrpc` also
 * checks port + 10000, which SeaweedFS takes for gRPC.
 */
import { createServer } from 'node:net';
import { fileURLToPath } from 'node:url';

/** The checkout (OPTFLOWCAM_ROOT when this module runs bundled elsewhere, as in npm run bench). */
export const REPO_ROOT = process.env.OPTFLOWCAM_ROOT ?? fileURLToPath(new URL('../..', import.meta.url));

const taken = new Set<number>();

function isFree(port: number): Promise<boolean> {
  return new Promise((resolve) => {
    const probe = createServer();
    probe.once('error', () => resolve(false));
    probe.listen(port, '127.0.0.1', () => probe.close(() => resolve(true)));
  });
}

export async function freePorts(count: number, withGrpc = false): Promise<number[]> {
  const base = Number(process.env.OPTFLOWCAM_TEST_PORT_BASE) || 0;
  const [from, span] = base > 0 ? [base, 900] : [20000, 10000];
  const out: number[] = [];
  let start = Math.floor(Math.random() * span);
  for (let tried = 0; tried < span && out.length < count; tried++) {
    const port = from + ((start + tried) % span);
    if (taken.has(port) || (withGrpc && taken.has(port + 10000))) continue;
    if (!(await isFree(port)) || (withGrpc && !(await isFree(port + 10000)))) continue;
    taken.add(port);
    if (withGrpc) taken.add(port + 10000);
    out.push(port);
  }
  if (out.length < count) throw new Error(`no ${count} free ports in ${from}–${from + span}`);
  start += count;
  return out;
}

/** True when the tests must not skip for a missing tool (CI=true, as .ci/run sets it). */
export const IN_CI = process.env.CI === 'true' || process.env.CI === '1';

/** Polls `probe` until it resolves true, or throws after `timeoutMs` with `what`. */
export async function waitFor(what: string, probe: () => Promise<boolean>, timeoutMs = 60_000): Promise<void> {
  const until = Date.now() + timeoutMs;
  for (;;) {
    if (await probe().catch(() => false)) return;
    if (Date.now() > until) throw new Error(`timed out after ${timeoutMs} ms waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 200));
  }
}
