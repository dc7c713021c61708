// The shipped presets (public/presets/*.json with meshes in public/meshes/) read through an
// asset source, so the same code serves the CLI (files) and the browser (fetch). A preset's
// design comes from the build's precomputed file (preset-fitted.ts) when it was made from the
// same preset file and mesh, else it is computed here (sampled and fitted, ~0.2 s).
import type { HedgehogCore, TriangleMesh } from '../core/core.js';
import { InputError } from '../design/errors.js';
import { isPresetName, PRESET_NAMES } from '../design/presets.js';
import type { PresetName } from '../design/presets.js';
import type { Design } from '../design/types.js';
import { parseObj } from './obj-mesh.js';
import { PRESET_CODE_VERSION, presetDesign } from './preset.js';
import type { PresetSpec } from './preset.js';
import { fittedPresetPath, presetSourceHash, readFittedPreset } from './preset-fitted.js';

// The names live in design/presets.ts (links and scenes name presets without the builder).
export { isPresetName, PRESET_NAMES } from '../design/presets.js';
export type { PresetName } from '../design/presets.js';

/** Reads a text asset by its path relative to public/. */
export interface AssetSource {
  readText(path: string): Promise<string>;
}

function checkedName(name: string): PresetName {
  if (!isPresetName(name)) {
    throw new InputError(`unknown preset "${name}" (presets: ${PRESET_NAMES.join(', ')})`, '');
  }
  return name;
}

export async function loadPresetSpec(source: AssetSource, name: string): Promise<PresetSpec> {
  return JSON.parse(await source.readText(`presets/${checkedName(name)}.json`)) as PresetSpec;
}

export async function loadPresetMesh(source: AssetSource, spec: PresetSpec): Promise<TriangleMesh> {
  return parseObj(await source.readText(spec.mesh));
}

/** A preset's file, its mesh (as in the OBJ, not yet centred) and its design. */
export interface LoadedPreset {
  spec: PresetSpec;
  mesh: TriangleMesh;
  design: Design;
  /** Whether the design is the build's precomputed one (else computed just now). */
  precomputed: boolean;
}

/**
 * The preset's inputs and the hash that names them (preset-fitted.ts): the preset file, the
 * mesh and the version of the code that turns them into a design (PRESET_CODE_VERSION).
 */
export async function loadPresetSources(source: AssetSource, name: string) {
  const specText = await source.readText(`presets/${checkedName(name)}.json`);
  const spec = JSON.parse(specText) as PresetSpec;
  const meshText = await source.readText(spec.mesh);
  const hash = presetSourceHash(`preset-code ${PRESET_CODE_VERSION}\n${specText}`, meshText);
  return { spec, mesh: parseObj(meshText), hash };
}

/** A preset's design: the precomputed one where it matches its inputs, else computed. */
export async function loadPreset(
  core: HedgehogCore,
  source: AssetSource,
  name: string,
): Promise<LoadedPreset> {
  // The precomputed file is read while the preset file and its mesh are (three reads at once).
  const fittedText = source.readText(fittedPresetPath(checkedName(name))).catch(() => null);
  const { spec, mesh, hash } = await loadPresetSources(source, name);
  let fitted: Design | null = null;
  const text = await fittedText;
  try {
    if (text !== null) fitted = readFittedPreset(text, hash);
  } catch {
    fitted = null; // not a design of these inputs: computed below
  }
  // Not built (a fresh clone before the build), or made from other inputs: computed here.
  const design = fitted ?? presetDesign(core, spec, mesh);
  return { spec, mesh, design, precomputed: fitted !== null };
}

/**
 * Starts reading a preset's files (the preset, its mesh, its precomputed design) so that an
 * asset source that keeps what it read (FetchAssets) has them when loadPreset asks: the
 * browser's worker calls it on a request that arrives while the core is still compiling.
 */
export function prefetchPreset(source: AssetSource, name: string): void {
  if (!isPresetName(name)) return;
  const ignore = () => undefined;
  source.readText(fittedPresetPath(name)).catch(ignore);
  source
    .readText(`presets/${name}.json`)
    .then((text) => source.readText((JSON.parse(text) as PresetSpec).mesh))
    .catch(ignore);
}

export async function buildPreset(
  core: HedgehogCore,
  source: AssetSource,
  name: string,
): Promise<Design> {
  return (await loadPreset(core, source, name)).design;
}
