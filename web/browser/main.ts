/**
 * Browser entry: starts the camera-path editor inside #app — or, for a player link
 * (`?player`), the player. Both are imported dynamically so that even a module that fails
 * to load ends in the in-page error card instead of a blank page.
 */
import './ui/styles.css';
import { runStartup, showErrorCard } from './ui/errorCard';
import { errorMessage } from '../headless/model/errors';

const host = document.getElementById('app');
if (host && new URLSearchParams(window.location.search).has('player')) {
  // A player link (web/browser/player): the shot alone, no editing panels.
  import('./player/playerPage')
    .then(({ startPlayerPage }) => runStartup(host, async () => void (await startPlayerPage(host))))
    .catch((error: unknown) => {
      console.error(error);
      showErrorCard(host, 'The player could not be loaded', errorMessage(error), 'Reload the page.');
    });
} else if (host) {
  import('./editor/startEditor')
    .then(({ startEditor }) => runStartup(host, () => startEditor(host)))
    .catch((error: unknown) => {
      console.error(error);
      showErrorCard(host, 'The editor could not be loaded', errorMessage(error), 'Reload the page. If you run the editor from source, start it with npm start so the WebAssembly core is built first.');
    });
}
