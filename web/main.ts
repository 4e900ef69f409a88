/**
 * Browser entry: starts the camera-path editor inside #app. The editor is
 * imported dynamically so that even a module that fails to load ends in the
 * in-page error card instead of a blank page.
 */
import './app/styles.css';
import { runStartup, showErrorCard } from './app/errorCard';
import { errorMessage } from './model/errors';

const host = document.getElementById('app');
if (host) {
  import('./app/startEditor')
    .then(({ startEditor }) => runStartup(host, () => startEditor(host)))
    .catch((error: unknown) => {
      console.error(error);
      showErrorCard(host, 'The editor could not be loaded', errorMessage(error), 'Reload the page. If you run the editor from source, start it with npm start so the WebAssembly core is built first.');
    });
}
