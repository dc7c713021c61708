// A link's design made whole with the core (CLI and Node tests; the app's worker opens links
// through the same design document): the preset's origin rebuilt where the link names one, the
// history replayed to give the coefficients, and the link of a design with its origin named
// where it can be.
import type { HedgehogCore } from '../core/core.js';
import type { Design, Origin } from '../design/types.js';
import { DesignDocument } from '../engine/design-document.js';
import type { AssetSource } from '../engine/preset-library.js';
import { buildPreset } from '../engine/preset-library.js';
import type { LinkContent, PresetOrigin } from '../design/presets.js';
import { originFingerprint } from '../design/presets.js';
import type { EncodeOptions } from './link.js';
import { encodeLink, presetNameOf } from './link.js';

export interface Restored {
  /** The design at the link's cursor (history up to it), its coefficients replayed. */
  design: Design;
  /** The whole history (redo entries included) with the cursor. */
  cursor: number;
  entries: Design['history'];
  /** Set when the preset has changed since the link was made (its edits replayed on today's). */
  warning: string | null;
}

/** Today's origin of a preset and its fingerprint. */
export async function presetOrigin(
  core: HedgehogCore,
  assets: AssetSource,
  name: string,
): Promise<{ origin: Origin; reference: PresetOrigin }> {
  const preset = await buildPreset(core, assets, name);
  const origin = { force: preset.origin.force, torque: preset.origin.torque };
  return { origin, reference: { name, fingerprint: originFingerprint(origin) } };
}

/**
 * The design at a link's cursor, its coefficients replayed (through the design document,
 * which also serves the worker's openLink): the CLI's and the tests' restore.
 */
export async function restoreLink(
  core: HedgehogCore,
  assets: AssetSource,
  content: LinkContent,
): Promise<Restored> {
  const { document, notes } = await DesignDocument.fromLink(core, assets, content);
  return {
    design: document.designAt(),
    cursor: document.cursor,
    entries: document.history(),
    warning: notes.length ? notes.join(' ') : null,
  };
}

/** The link of a design, naming its preset's origin when the design's origin is today's. */
export async function linkOfDesign(
  core: HedgehogCore,
  assets: AssetSource,
  design: Design,
  options: Omit<EncodeOptions, 'presetOrigin'> = {},
): Promise<string> {
  const name = presetNameOf(design);
  const reference = name ? (await presetOrigin(core, assets, name)).reference : undefined;
  return encodeLink(design, { ...options, presetOrigin: reference });
}
