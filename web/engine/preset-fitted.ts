// The presets' designs computed at build time (scripts/build-presets.mjs writes
// public/presets-fitted/NAME.json), so that the editor loads a preset's fitted fields instead
// of sampling and fitting them at startup. Each file names the inputs it was computed from by
// a hash of the preset file's and the mesh's text: a file whose inputs changed since is
// ignored (the preset is computed afresh), never used stale.
import type { Design } from '../design/types.js';
import { designToJson } from '../design/serialize.js';
import { parseDesign } from '../design/validate.js';

export const FITTED_FORMAT = 'hedgehog-preset-fitted';
export const FITTED_VERSION = 1;

/** Where the precomputed design of a preset lives, relative to public/. */
export function fittedPresetPath(name: string): string {
  return `presets-fitted/${name}.json`;
}

/**
 * A 64-bit FNV-1a hash (hex) of the preset file's and the mesh's text, separated by a NUL:
 * the identity of the inputs a precomputed design was made from.
 */
export function presetSourceHash(specText: string, meshText: string): string {
  let hash = 0xcbf29ce484222325n;
  const prime = 0x100000001b3n;
  const mask = (1n << 64n) - 1n;
  const text = `${specText}\u0000${meshText}`;
  for (let i = 0; i < text.length; i++) {
    hash = ((hash ^ BigInt(text.charCodeAt(i))) * prime) & mask;
  }
  return hash.toString(16).padStart(16, '0');
}

/** The file written by the build: the design and the hash of its inputs. */
export function fittedPresetJson(design: Design, source: string): string {
  const header = JSON.stringify({ format: FITTED_FORMAT, version: FITTED_VERSION, source });
  return `${header.slice(0, -1)},"design":${designToJson(design)}}\n`;
}

/** The precomputed design if the file is one and was made from these inputs, else null. */
export function readFittedPreset(text: string, source: string): Design | null {
  let file: unknown;
  try {
    file = JSON.parse(text);
  } catch {
    return null;
  }
  if (typeof file !== 'object' || file === null) return null;
  const f = file as Record<string, unknown>;
  if (f.format !== FITTED_FORMAT || f.version !== FITTED_VERSION || f.source !== source) {
    return null;
  }
  return parseDesign(f.design);
}
