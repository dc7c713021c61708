// The editor's entry point: starts the core worker, builds the shell and opens the preset
// named in the URL (?preset=NAME) or the leaf.
import { isPresetName } from '../engine/preset-library.js';
import { CoreClient } from '../worker/client.js';
import { App } from './app.js';
import { describeError } from './messages.js';
import { installTestHook } from './test-hook.js';

async function main(): Promise<void> {
  const app = new App(() => CoreClient.start());
  const hook = installTestHook(app);
  const loading = document.getElementById('loading') as HTMLElement;
  try {
    await app.client.whenReady();
  } catch (error) {
    loading.textContent = `The aerodynamics core failed to start: ${describeError(error)}`;
    return;
  }
  const asked = new URLSearchParams(location.search).get('preset') ?? 'leaf';
  await app.loadPreset(isPresetName(asked) ? asked : 'leaf');
  loading.hidden = true;
  hook.ready = app.snapshot !== null;
}

void main();
