// A link's design made whole with the core (CLI and Node tests; the app does the same through
// its worker): the preset's origin rebuilt where the link names one, the history replayed to
// give the coefficients, and the link of a design with its origin named where it can be.
import type { HedgehogCore } from '../core/core.js';
import type { Design, Origin } from '../design/types.js';
import { replayHistory } from '../engine/editing.js';
import { rows } from '../engine/fields.js';
import type { AssetSource } from '../engine/preset-library.js';
import { buildPreset } from '../engine/preset-library.js';
import type { EncodeOptions, LinkContent, PresetOrigin } from './link.js';
import { encodeLink, originFingerprint, presetNameOf } from './link.js';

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
 * The design of a link's content with `origin` put in (where the link names a preset) and the
 * coefficients at the cursor replayed. A fingerprint that differs from `origin`'s gives a
 * warning, not a refusal.
 */
export function completeDesign(
  content: LinkContent,
  origin: Origin | null,
): { design: Design; warning: string | null } {
  const design = structuredClone(content.design);
  let warning: string | null = null;
  if (content.presetOrigin) {
    if (!origin) throw new Error('completeDesign: the preset origin is needed');
    design.origin = { ...design.origin, force: origin.force, torque: origin.torque };
    if (originFingerprint(origin) !== content.presetOrigin.fingerprint) {
      warning =
        `The preset "${content.presetOrigin.name}" has changed since this link was made; ` +
        'its edits were replayed on the preset as it is now.';
    }
  }
  design.force = { ...design.force, coefficients: design.origin.force.map((r) => [...r]) };
  design.torque = { ...design.torque, coefficients: design.origin.torque.map((r) => [...r]) };
  return { design, warning };
}

export async function restoreLink(
  core: HedgehogCore,
  assets: AssetSource,
  content: LinkContent,
): Promise<Restored> {
  const origin = content.presetOrigin
    ? (await presetOrigin(core, assets, content.presetOrigin.name)).origin
    : null;
  const { design: whole, warning } = completeDesign(content, origin);
  const entries = whole.history;
  const atCursor: Design = { ...whole, history: entries.slice(0, content.cursor) };
  const fields = replayHistory(core, atCursor);
  atCursor.force = { ...atCursor.force, coefficients: rows(fields.force.coefficients) };
  atCursor.torque = { ...atCursor.torque, coefficients: rows(fields.torque.coefficients) };
  return { design: atCursor, cursor: content.cursor, entries, warning };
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
