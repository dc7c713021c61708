// A scene worker of the editor (a module Web Worker holding its own WebAssembly core): it
// prepares a scene (web/scene/run.ts prepareScene, as `hedgehog scene` does) or keeps one a
// sibling prepared, and simulates the objects it is sent with the scene runner's
// simulateObject, the code the CLI's worker threads run. Designs opened for a scene are
// cached by their text, so a change of the count or the wind does not replay their histories.
import createHedgehogCore from '../../build/wasm/hedgehog-core.mjs';
import wasmUrl from '../../build/wasm/hedgehog-core.wasm?url';
import { HedgehogCore } from '../core/core.js';
import type { Design } from '../design/types.js';
import { DesignDocument } from '../engine/design-document.js';
import { buildPreset } from '../engine/preset-library.js';
import type { PreparedScene } from '../scene/run.js';
import { prepareScene, simulateObjectFall } from '../scene/run.js';
import type { SceneDesign } from '../scene/scene.js';
import { parseScene } from '../scene/validate.js';
import { originFingerprint } from '../design/presets.js';
import { decodeLink, presetNameOf } from '../share/link.js';
import { FetchAssets } from '../worker/fetch-assets.js';
import type { SceneReply, SceneRequest } from './scene-protocol.js';

const scope = self as unknown as DedicatedWorkerGlobalScope;
const assets = new FetchAssets(`${scope.location.origin}/`);

async function loadCore(): Promise<HedgehogCore> {
  const wasm = await createHedgehogCore({ locateFile: () => wasmUrl });
  return new HedgehogCore(wasm);
}
const core = loadCore();
core.then(
  () => scope.postMessage({ type: 'ready', ok: true }),
  (error: unknown) => scope.postMessage({ type: 'ready', ok: false, error: String(error) }),
);

let prepared: PreparedScene | null = null;
/** Opened designs by their file text (a few scenes' worth). */
const opened = new Map<string, Design>();
const MAX_OPENED = 16;

async function openCached(c: HedgehogCore, entry: SceneDesign): Promise<SceneDesign> {
  const key = JSON.stringify(entry.input);
  let design = opened.get(key);
  if (!design) {
    design = (await DesignDocument.read(c, assets, entry.input)).document.designAt();
    if (opened.size >= MAX_OPENED) opened.delete(opened.keys().next().value!);
    opened.set(key, design);
  }
  return { ...entry, design, input: undefined };
}

async function handle(request: SceneRequest): Promise<unknown> {
  const c = await core;
  switch (request.type) {
    case 'prepare': {
      const { scene } = parseScene(request.file);
      const designs = await Promise.all(scene.designs.map((d) => openCached(c, d)));
      prepared = await prepareScene(c, assets, { ...scene, designs });
      return prepared;
    }
    case 'load':
      prepared = request.prepared;
      return null;
    case 'run':
      if (!prepared) throw new Error('no scene prepared');
      return simulateObjectFall(c, prepared, request.index);
    case 'preset':
      return buildPreset(c, assets, request.name);
    case 'openLinks':
      return Promise.all(
        request.links.map(async (link, i) => {
          const decoded = decodeLink(link);
          if (!decoded.ok) throw new Error(`designs[${i}]: ${decoded.message}`);
          const doc = await DesignDocument.fromLink(c, assets, decoded.content);
          return doc.document.designAt(undefined, true);
        }),
      );
    case 'presetOrigins':
      return Promise.all(
        request.designs.map(async (design) => {
          const name = presetNameOf(design);
          if (!name) return null;
          const preset = await buildPreset(c, assets, name);
          const fingerprint = originFingerprint(preset.origin);
          return originFingerprint(design.origin) === fingerprint ? { name, fingerprint } : null;
        }),
      );
  }
}

scope.onmessage = (event: MessageEvent<SceneRequest>) => {
  const request = event.data;
  void handle(request).then(
    (result) => {
      const reply: SceneReply = { id: request.id, ok: true, result };
      const frames = (result as { frames?: Float64Array } | null)?.frames;
      scope.postMessage(reply, frames ? [frames.buffer] : []);
    },
    (error: unknown) => {
      const e = error instanceof Error ? error : new Error(String(error));
      scope.postMessage({ id: request.id, ok: false, error: { name: e.name, message: e.message } });
    },
  );
};
