// The shipped presets (public/presets/*.json with meshes in public/meshes/) read through an
// asset source, so the same code serves the CLI (files) and the browser (fetch).
import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import { InputError } from '../design/errors.js';
import type { Design } from '../design/types.js';
import { parseObj } from './obj-mesh.js';
import { presetDesign } from './preset.js';
import type { PresetSpec } from './preset.js';

/** Reads a text asset by its path relative to public/. */
export interface AssetSource {
  readText(path: string): Promise<string>;
}

export const PRESET_NAMES = [
  'leaf',
  'paper',
  'card',
  'umbrella',
  'hat',
  'maple-seed',
  'sphere',
] as const;
export type PresetName = (typeof PRESET_NAMES)[number];

export function isPresetName(name: string): name is PresetName {
  return (PRESET_NAMES as readonly string[]).includes(name);
}

export async function loadPresetSpec(source: AssetSource, name: string): Promise<PresetSpec> {
  if (!isPresetName(name)) {
    throw new InputError(`unknown preset "${name}" (presets: ${PRESET_NAMES.join(', ')})`, '');
  }
  return JSON.parse(await source.readText(`presets/${name}.json`)) as PresetSpec;
}

export async function loadPresetMesh(source: AssetSource, spec: PresetSpec): Promise<TriangleMesh> {
  return parseObj(await source.readText(spec.mesh));
}

export async function buildPreset(
  core: HedgehogCore,
  source: AssetSource,
  name: string,
): Promise<Design> {
  const spec = await loadPresetSpec(source, name);
  return presetDesign(core, spec, await loadPresetMesh(source, spec));
}
