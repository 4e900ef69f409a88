// `npm run render -- …`: rebuilds cli/dist/render.mjs when any source it bundles changed
// (cli/build.mjs decides from the bundler's own list of inputs), then renders.
import { pathToFileURL } from 'node:url';
import { ensureCli } from './build.mjs';

let bundle;
try {
  bundle = await ensureCli('render');
} catch (e) {
  console.error(`error: cannot build the renderer's command line: ${e instanceof Error ? e.message : e}`);
  process.exit(1);
}
const { main } = await import(pathToFileURL(bundle).href);
process.exitCode = await main(process.argv.slice(2));
