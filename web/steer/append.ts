// The steering solvers' answers put into a design through its one owner
// (engine/design-document.ts): the entries committed at the end of its history (one undo
// step where there are several), the design's own keys those of the state after them. The
// solvers' trial fields are made by the owner's edit (editing.ts applyEntry), so a trial is
// the fall its entries give once committed.
import type { HedgehogCore } from '../core/core.js';
import { makeParamsEntry, paramsOf } from '../design/params.js';
import type { Design, FieldEdit, ParamsEntry } from '../design/types.js';
import { DesignDocument } from '../engine/design-document.js';
import { applyEntry } from '../engine/editing.js';
import type { DesignFields } from '../engine/editing.js';

/** A params entry of `set` made at the design's state (`from` filled); null: changes nothing. */
export function paramsEntryFor(design: Design, set: Record<string, unknown>): ParamsEntry | null {
  return makeParamsEntry(paramsOf(design), set, 'params');
}

type Shape = Pick<Design, 'samples' | 'degree' | 'fit' | 'lambda'>;

/**
 * The fields after `edits`, one after the other, from `fields` (not changed), each fitted as
 * a committed entry at the design's end would be: its own λ, else the design's, and the
 * design's prior.
 */
export function fieldsAfter(
  core: HedgehogCore,
  design: Shape,
  fields: DesignFields,
  edits: readonly FieldEdit[],
): DesignFields {
  const fit = { lambda: design.lambda, prior: design.fit.prior };
  let out = fields;
  for (const edit of edits) {
    out = { ...out, [edit.field]: applyEntry(core, design, out, edit, fit) };
  }
  return out;
}

/**
 * The design with field edits, then at most one params entry, committed at the end of its
 * history (engine/design-document.ts: each checked, field edits given the λ in effect,
 * several entries one undo step).
 */
export function appendEntries(
  core: HedgehogCore,
  design: Design,
  edits: readonly FieldEdit[],
  params: ParamsEntry | null,
): Design {
  const document = DesignDocument.fromDesign(core, design);
  document.commit(params ? [...edits, params] : edits);
  return document.designAt();
}
