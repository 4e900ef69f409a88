// `npm run export -- …`: rebuilds cli/dist/main.mjs when any source it bundles changed
// (cli/build.mjs decides from the bundler's own list of inputs), then runs the exporter.
import { pathToFileURL } from 'node:url';
import { ensureCli } from './build.mjs';

let bundle;
try {
  bundle = await ensureCli('main');
} catch (e) {
  console.error(`error: cannot build the exporter: ${e instanceof Error ? e.message : e}`);
  process.exit(1);
}
const { main } = await import(pathToFileURL(bundle).href);
process.exitCode = main(process.argv.slice(2));
