// The shipped presets by name, and a design's origin named by its preset instead of written
// out (share links, scene links): the names, the origin's fingerprint, and what a decoded
// link holds. Pure data: links (share/link.ts) and the document (engine/design-document.ts)
// read them without the preset builder.
import type { Design, Origin } from './types.js';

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

/** The origin named by a link instead of written in it: a shipped preset's fitted fields. */
export interface PresetOrigin {
  /** The preset's name (`leaf`), as in `body.mesh` = `preset:leaf`. */
  name: string;
  /** originFingerprint of the preset's origin when the link was made. */
  fingerprint: string;
}

/** What a link holds, validated. */
export interface LinkContent {
  /**
   * The design with its whole history (redo entries included). Its `force`/`torque`
   * coefficients are not in the link: here they are copies of the origin, and the history
   * must be replayed (restore.ts, or the worker's openDesign) to get them. Where
   * `presetOrigin` is set, `origin.force`/`origin.torque` are zero placeholders too, to be
   * replaced by the preset's fields.
   */
  design: Design;
  /** The origin is this preset's, rebuilt by the reader; null: the origin is in `design`. */
  presetOrigin: PresetOrigin | null;
  /** Entries applied (the undo cursor), 0 … design.history.length. */
  cursor: number;
  /**
   * Keys of PRESET_DEFAULT_KEYS the link's design does not hold although it names a preset
   * mesh (a link made before these keys): their preset's values apply (the reader puts them).
   */
  presetDefaulted: string[];
}

/**
 * A 64-bit fingerprint (16 hex digits) of an origin's numbers, from their IEEE-754 bytes:
 * two FNV-1a hashes with different offsets. Equal origins give equal fingerprints.
 */
export function originFingerprint(origin: Pick<Origin, 'force' | 'torque'>): string {
  let a = 0x811c9dc5;
  let b = 0x01000193 ^ 0x5bd1e995;
  const view = new DataView(new ArrayBuffer(8));
  for (const rows of [origin.force, origin.torque]) {
    for (const row of rows) {
      for (const x of row) {
        view.setFloat64(0, x, true);
        for (let i = 0; i < 8; i++) {
          const byte = view.getUint8(i);
          a = Math.imul(a ^ byte, 0x01000193);
          b = Math.imul(b ^ byte, 0x01000193) ^ (b >>> 15);
        }
      }
    }
  }
  const hex = (n: number) => (n >>> 0).toString(16).padStart(8, '0');
  return hex(a) + hex(b);
}
