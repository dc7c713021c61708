#!/usr/bin/env node
// Precomputes every shipped preset's design (mass properties, sampled and fitted fields) from
// its preset file and mesh, into public/presets-fitted/NAME.json, so that the editor loads the
// fitted fields instead of computing them at startup (web/engine/preset-fitted.ts). Run by
// scripts/setup.sh and `npm run build` after the core and the CLI are compiled (it runs the
// compiled code of dist/ with the core of build/wasm/, the same code the CLI and the worker
// use). Each file records a hash of its inputs; the loader ignores a file whose inputs changed.
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { performance } from 'node:perf_hooks';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const load = (path) => import(new URL(`file://${join(root, 'dist', path)}`).href);

const { loadCore } = await load('web/core/load-node.js');
const { publicAssets } = await load('web/cli/io.js');
const { PRESET_NAMES, loadPresetSources } = await load('web/engine/preset-library.js');
const { presetDesign } = await load('web/engine/preset.js');
const { fittedPresetJson, fittedPresetPath } = await load('web/engine/preset-fitted.js');

const core = await loadCore();
const started = performance.now();
for (const name of PRESET_NAMES) {
  const { spec, mesh, hash } = await loadPresetSources(publicAssets, name);
  const file = join(root, 'public', fittedPresetPath(name));
  mkdirSync(dirname(file), { recursive: true });
  writeFileSync(file, fittedPresetJson(presetDesign(core, spec, mesh), hash));
}
const ms = Math.round(performance.now() - started);
console.log(`presets precomputed: ${PRESET_NAMES.length} in public/presets-fitted/ (${ms} ms)`);
