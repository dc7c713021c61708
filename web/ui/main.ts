// The editor's entry point, kept small: it starts the core worker first, then loads the
// editor's code (three.js and the views, most of the page) while the worker boots. A worker
// starts only when the page's main thread gives it turns, so starting it after parsing and
// running the whole editor would hold the core back by as long.
import { CoreClient } from '../worker/client.js';

const worker = CoreClient.start();
import('./start-editor.js').then(
  ({ startEditor }) => {
    performance.mark('hedgehog:editor-loaded');
    return startEditor(worker);
  },
  (error: unknown) => {
    const loading = document.getElementById('loading');
    if (loading) loading.textContent = `The editor failed to load: ${String(error)}`;
  },
);
