// The editor once its code has loaded (main.ts started the core worker already): builds the
// shell and opens, in this order: the design of a share link (#d=…), the preset named in the
// URL (?preset=NAME), the autosaved design, or the leaf. A bad link opens the leaf with a
// message.
import { isPresetName } from '../design/presets.js';
import { CoreClient } from '../worker/client.js';
import { App } from './app.js';
import { Explore } from '../explore/explore.js';
import { installExploreHook } from '../explore/explore-hook.js';
import { describeError } from '../design/errors.js';
import { AUTOSAVE_KEY } from './share-actions.js';
import { installTestHook } from './test-hook.js';
import type { TestHook } from './test-hook.js';
import { linkFromFragment } from '../share/link.js';

/** Whether an autosaved design waits to be restored (unreadable storage: none). */
function hasAutosave(): boolean {
  try {
    return localStorage.getItem(AUTOSAVE_KEY) !== null;
  } catch {
    return false;
  }
}

/** Longest wait for the worker's script to arrive before the views are built, ms. */
const WORKER_FETCH_WAIT_MS = 250;

/**
 * Resolves once the browser has fetched the worker's script (its resource timing entry, which
 * the page records), or after `limitMs`. A worker starts only when the page's main thread
 * gives it turns: building the views first (the WebGL context alone blocks for 0.2-0.8 s in
 * software) would hold the core's start back by as long.
 */
function workerScriptFetched(limitMs: number): Promise<void> {
  return new Promise((resolve) => {
    const done = () => {
      observer.disconnect();
      clearTimeout(timer);
      resolve();
    };
    const observer = new PerformanceObserver((list) => {
      if (list.getEntries().some((e) => e.name.includes('core-worker'))) done();
    });
    const timer = setTimeout(done, limitMs);
    observer.observe({ type: 'resource', buffered: true });
  });
}

// Startup phases are marked (performance.mark 'hedgehog:…') for the benchmark's breakdown:
// editor-loaded (main.ts), worker-started, views-built, shaders-compiled, core-ready,
// design-loaded, then first-frame (app.ts).
export async function startEditor(worker: CoreClient): Promise<void> {
  // The worker fetches and compiles the core and factors the default fit while the views are
  // built and their shaders compile, instead of after them.
  let early: CoreClient | null = worker;
  const link = linkFromFragment(location.hash);
  const asked = new URLSearchParams(location.search).get('preset');
  const preset = asked !== null && isPresetName(asked) ? asked : 'leaf';
  // Without a link or an autosaved design to restore, the design is a preset: it is asked of
  // the worker now, so that the worker builds it as soon as it has booted (the request waits
  // in its queue) rather than after the views are built and the main thread has heard back.
  const presetFirst = link === null && (asked !== null || !hasAutosave());
  const firstPreset = presetFirst ? worker.loadPreset(preset) : undefined;
  firstPreset?.catch(() => undefined); // answered (or refused) to app.loadPreset below
  await workerScriptFetched(WORKER_FETCH_WAIT_MS);
  performance.mark('hedgehog:worker-started');
  const app = new App(() => {
    const client = early ?? CoreClient.start();
    early = null;
    return client;
  });
  performance.mark('hedgehog:views-built');
  void app.stage.compile().then(() => performance.mark('hedgehog:shaders-compiled'));
  // The tests' window on the editor: only in the test build (left out of production).
  const hook: TestHook | null = __HEDGEHOG_TEST_HOOKS__ ? installTestHook(app) : null;
  const share = app.share;
  const explore = new Explore(app);
  if (__HEDGEHOG_TEST_HOOKS__) installExploreHook(explore);
  app.onPresetLoaded = (name) => share.presetLoaded(name);
  const loading = document.getElementById('loading') as HTMLElement;
  try {
    await app.client.whenReady();
    performance.mark('hedgehog:core-ready');
  } catch (error) {
    loading.textContent = `The aerodynamics core failed to start: ${describeError(error)}`;
    return;
  }
  let opened = false;
  if (link !== null) {
    opened = await share.openLink(link);
    if (!opened) history.replaceState(null, '', location.pathname + location.search);
  } else if (asked === null) {
    opened = await share.restoreAutosave();
  }
  if (!opened) {
    const message = app.messages.current;
    await app.loadPreset(preset, firstPreset);
    // A refused link's message stays in view over the default design.
    if (message && !app.messages.current) app.messages.error(message);
  }
  performance.mark('hedgehog:design-loaded');
  // Autosave only from here on: a refused link or autosave is not written over yet.
  app.onSaved((design, cursor) => share.autosave(design, cursor));
  loading.hidden = true;
  // The scene mode's code (a tenth of the editor's) loads after the first design is shown.
  try {
    const { installSceneMode } = await import('../scene-mode/install.js');
    installSceneMode(app);
  } catch (error) {
    app.messages.error(`The scene mode failed to load: ${describeError(error)}`);
  }
  if (hook) hook.ready = app.snapshot !== null;
}
