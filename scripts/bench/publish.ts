/**
 * publish_roundtrip_5mb: publishing a shot with a 5 MB scene and opening it again, on
 * localhost, through the share server's HTTP API exactly as the editor does it — hash the
 * file (node:crypto here, crypto.subtle in the browser), check the server (HEAD), upload it (PUT), publish the document (POST), then read the
 * shot (GET), download the scene and check its hash. Every repetition uses a new scene (a
 * scene already on the server would skip the upload). Bundled and run by scripts/bench.mjs;
 * prints one JSON object (ms, median of 21 after 3 warm-up runs).
 */
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { defaultConfig } from '../../server/config';
import { startShareServer } from '../../server/server';
import { medianRoundTrip } from './publishRoundTrip';

const dataRoot = mkdtempSync(join(tmpdir(), 'optflowcam-bench-share-'));
const config = { ...defaultConfig(dataRoot), dataDir: join(dataRoot, 'data'), staticDir: null, port: 0 };
config.limits = { ...config.limits, publish: { burst: 1000, perHour: 1000 }, upload: { burst: 1000, perHour: 1000 } };
const server = await startShareServer(config);
try {
  console.log(JSON.stringify({ publish_roundtrip_5mb: await medianRoundTrip(server.url) }));
} finally {
  await server.close();
  rmSync(dataRoot, { recursive: true, force: true });
}
