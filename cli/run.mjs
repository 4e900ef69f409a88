// The one launcher of the command-line tools: `node cli/run.mjs <command> args…`
// (`npm run export|import|render|serve -- …`). Rebuilds cli/dist/<command>.mjs, the bundle of
// cli/<command>/main.ts (see COMMANDS in cli/build.mjs), when any source it bundles changed,
// then runs its main(argv); the exit code is what main returns (or resolves to).
import { pathToFileURL } from 'node:url';
import { COMMANDS, ensureCli } from './build.mjs';

const [command = '', ...argv] = process.argv.slice(2);
if (!Object.hasOwn(COMMANDS, command)) {
  console.error(`error: ${command ? `unknown command "${command}"` : 'no command given'} (known: ${Object.keys(COMMANDS).join(', ')}); usage: node cli/run.mjs <command> [options…]`);
  process.exit(1);
}
let bundle;
try {
  bundle = await ensureCli(command);
} catch (e) {
  console.error(`error: cannot build the ${COMMANDS[command]}: ${e instanceof Error ? e.message : e}`);
  process.exit(1);
}
const { main } = await import(pathToFileURL(bundle).href);
process.exitCode = await main(argv);
