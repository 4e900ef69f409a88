/** Runs @playcanvas/splat-transform's CLI (a devDependency) on the CPU: `in` → `out`. */
import { execFileSync } from 'node:child_process';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';

const require = createRequire(import.meta.url);
const cli = join(dirname(require.resolve('@playcanvas/splat-transform')), '../bin/cli.mjs');

export function splatTransform(input, output, extra = []) {
  // -g cpu: no GPU on CI machines (SOG's k-means then runs on the CPU); -w: overwrite.
  execFileSync(process.execPath, [cli, '-q', '-w', '-g', 'cpu', ...extra, input, output], { stdio: ['ignore', 'inherit', 'inherit'] });
}
