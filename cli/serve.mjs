// `npm run serve -- …` (after the editor's vite build): rebuilds cli/dist/serve.mjs when any
// source it bundles changed (cli/build.mjs decides from the bundler's own list of inputs),
// then starts the share server.
import { pathToFileURL } from 'node:url';
import { ensureCli } from './build.mjs';

let bundle;
try {
  bundle = await ensureCli('serve');
} catch (e) {
  console.error(`error: cannot build the share server: ${e instanceof Error ? e.message : e}`);
  process.exit(1);
}
const { main } = await import(pathToFileURL(bundle).href);
process.exitCode = await main(process.argv.slice(2));
