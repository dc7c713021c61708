// The editor's entry point: starts the core worker, builds the shell and opens, in this
// order: the design of a share link (#d=…), the preset named in the URL (?preset=NAME), the
// autosaved design, or the leaf. A bad link opens the leaf with a message.
import { isPresetName } from '../engine/preset-library.js';
import { CoreClient } from '../worker/client.js';
import { App } from './app.js';
import { describeError } from './messages.js';
import { ShareActions } from './share-actions.js';
import { installTestHook } from './test-hook.js';
import { linkFromFragment } from '../share/link.js';

// Startup phases are marked (performance.mark 'hedgehog:…') for the benchmark's breakdown:
// views-built, core-ready, design-loaded, then first-frame (app.ts).
async function main(): Promise<void> {
  // The worker first, and a task's pause: it fetches and compiles the core while the views
  // (three WebGL contexts) are built, instead of after them.
  let early: CoreClient | null = CoreClient.start();
  await new Promise((resolve) => setTimeout(resolve, 0));
  const app = new App(() => {
    const client = early ?? CoreClient.start();
    early = null;
    return client;
  });
  performance.mark('hedgehog:views-built');
  const hook = installTestHook(app);
  const share = new ShareActions(app);
  app.onPresetLoaded = (name) => share.presetLoaded(name);
  const loading = document.getElementById('loading') as HTMLElement;
  try {
    await app.client.whenReady();
    performance.mark('hedgehog:core-ready');
  } catch (error) {
    loading.textContent = `The aerodynamics core failed to start: ${describeError(error)}`;
    return;
  }
  const link = linkFromFragment(location.hash);
  const asked = new URLSearchParams(location.search).get('preset');
  let opened = false;
  if (link !== null) {
    opened = await share.openLink(link);
    if (!opened) history.replaceState(null, '', location.pathname + location.search);
  } else if (asked === null) {
    opened = await share.restoreAutosave();
  }
  if (!opened) {
    const message = app.messages.current;
    await app.loadPreset(asked !== null && isPresetName(asked) ? asked : 'leaf');
    // A refused link's message stays in view over the default design.
    if (message && !app.messages.current) app.messages.error(message);
  }
  performance.mark('hedgehog:design-loaded');
  // Autosave only from here on: a refused link or autosave is not written over yet.
  app.onSaved = (design, cursor) => share.autosave(design, cursor);
  loading.hidden = true;
  hook.ready = app.snapshot !== null;
}

void main();
