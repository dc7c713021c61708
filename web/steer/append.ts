// The steering solvers' answers put into a design: entries appended to its history, the
// design's own keys (the state after its last entry) updated to match. One small place, to be
// switched to the design document's commit (engine/design-document.ts) once that owns every
// history change; it does not replay the history, it applies only the new entries.
import type { FieldState, HedgehogCore } from '../core/core.js';
import { afterEntry, makeParamsEntry, paramsOf, withParams } from '../design/params.js';
import type { Design, FieldEdit, ParamsEntry } from '../design/types.js';
import { designFields, editParams } from '../engine/editing.js';
import type { DesignFields } from '../engine/editing.js';
import { rows } from '../engine/fields.js';

/** A params entry of `set` made at the design's state (`from` filled); null: changes nothing. */
export function paramsEntryFor(design: Design, set: Record<string, unknown>): ParamsEntry | null {
  return makeParamsEntry(paramsOf(design), set, 'params');
}

type Shape = Pick<Design, 'samples' | 'degree' | 'fit'>;

/** One field edit on `fields`, fitted with its own λ (else `lambda`) and the design's prior. */
export function applyFieldEdit(
  core: HedgehogCore,
  design: Shape,
  fields: DesignFields,
  edit: FieldEdit,
  lambda: number,
): FieldState {
  const prior = design.fit.prior;
  return core.fitter(design.samples, design.degree, edit.lambda ?? lambda, prior).edit({
    op: edit.op,
    params: editParams(edit),
    indices: edit.indices,
    weights: edit.weights,
    coefficients: fields[edit.field].coefficients,
    arrows: fields[edit.field].arrows,
    originArrows: fields.originArrows[edit.field],
  });
}

/** The fields after `edits`, one after the other, from `fields` (not changed). */
export function fieldsAfter(
  core: HedgehogCore,
  design: Shape,
  fields: DesignFields,
  edits: readonly FieldEdit[],
  lambda: number,
): DesignFields {
  let out = fields;
  for (const edit of edits) {
    out = { ...out, [edit.field]: applyFieldEdit(core, design, out, edit, lambda) };
  }
  return out;
}

/**
 * The design with field edits, then at most one params entry, appended: coefficients refitted
 * by the edits (each with the design's λ, written into the entry, and its fit prior),
 * parameters set.
 */
export function appendEntries(
  core: HedgehogCore,
  design: Design,
  edits: readonly FieldEdit[],
  params: ParamsEntry | null,
): Design {
  const stamped = edits.map((e) => ({ ...structuredClone(e), lambda: e.lambda ?? design.lambda }));
  const fields = fieldsAfter(core, design, designFields(core, design), stamped, design.lambda);
  let out: Design = {
    ...structuredClone(design),
    force: { ...design.force, coefficients: rows(fields.force.coefficients) },
    torque: { ...design.torque, coefficients: rows(fields.torque.coefficients) },
  };
  out.history = [...out.history, ...stamped];
  if (params) {
    out = withParams(out, afterEntry(paramsOf(out), params));
    out.history.push(structuredClone(params));
  }
  return out;
}
