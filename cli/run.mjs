// `npm run export -- …` / `npm run import -- …`: `node cli/run.mjs [--bundle NAME] args…`
// rebuilds cli/dist/NAME.mjs (default "main", the exporter; "import", the importer; see
// ENTRIES in cli/build.mjs) when any source it bundles changed, then runs it.
import { pathToFileURL } from 'node:url';
import { ENTRIES, ensureCli } from './build.mjs';

let argv = process.argv.slice(2);
let name = 'main';
if (argv[0] === '--bundle') {
  name = argv[1] ?? '';
  argv = argv.slice(2);
}
if (!Object.hasOwn(ENTRIES, name)) {
  console.error(`error: unknown command-line bundle "${name}" (known: ${Object.keys(ENTRIES).join(', ')})`);
  process.exit(1);
}
let bundle;
try {
  bundle = await ensureCli(name);
} catch (e) {
  console.error(`error: cannot build the command-line tool: ${e instanceof Error ? e.message : e}`);
  process.exit(1);
}
const { main } = await import(pathToFileURL(bundle).href);
process.exitCode = main(argv);
