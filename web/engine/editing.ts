// Edits of a design (model.md "Edits"): one history entry applied by the core's fit, and the
// whole history replayed from the origin. A design's arrows are computed from its
// coefficients at the sample directions; they do not depend on λ.
import type { EditRequest, FieldState, HedgehogCore } from '../core/core.js';
import type { Design, FieldName, HistoryEntry } from '../design/types.js';
import { flat, rows } from './fields.js';

export interface DesignFields {
  force: FieldState;
  torque: FieldState;
  /** The origin's arrows, which reset edits go back to. */
  originArrows: { force: Float64Array; torque: Float64Array };
}

export function arrowsOf(core: HedgehogCore, design: Design, coefficients: Float64Array) {
  return core.fieldEval(design.degree, coefficients, core.samples(design.samples));
}

export function designFields(core: HedgehogCore, design: Design): DesignFields {
  const state = (c: number[][]): FieldState => {
    const coefficients = flat(c);
    return { coefficients, arrows: arrowsOf(core, design, coefficients) };
  };
  return {
    force: state(design.force.coefficients),
    torque: state(design.torque.coefficients),
    originArrows: {
      force: state(design.origin.force).arrows,
      torque: state(design.origin.torque).arrows,
    },
  };
}

export function editParams(entry: HistoryEntry): number[] {
  switch (entry.op) {
    case 'scale':
      return [entry.factor as number];
    case 'rotate':
      return [...(entry.axis as number[]), entry.angle as number];
    case 'set':
      return [...(entry.vector as number[])];
    case 'smooth':
      return [entry.strength as number];
    case 'reset':
      return [];
  }
}

/** The new state of the entry's field after the edit (the fields are not changed). */
export function applyEntry(
  core: HedgehogCore,
  design: Design,
  fields: DesignFields,
  entry: HistoryEntry,
): FieldState {
  const field: FieldName = entry.field;
  const lambda = entry.lambda ?? design.lambda;
  const request: EditRequest = {
    op: entry.op,
    params: editParams(entry),
    indices: entry.indices,
    weights: entry.weights,
    coefficients: fields[field].coefficients,
    arrows: fields[field].arrows,
    originArrows: fields.originArrows[field],
  };
  return core.fitter(design.samples, design.degree, lambda).edit(request);
}

/** The design with one more edit: its field's coefficients refitted, the entry appended. */
export function applyEdit(core: HedgehogCore, design: Design, entry: HistoryEntry): Design {
  const fields = designFields(core, design);
  const state = applyEntry(core, design, fields, entry);
  return {
    ...design,
    [entry.field]: { ...design[entry.field], coefficients: rows(state.coefficients) },
    history: [...design.history, structuredClone(entry)],
  };
}

/** Replays the history from the origin: the coefficients it gives, flat K x 3 per field. */
export function replayHistory(core: HedgehogCore, design: Design): DesignFields {
  const start: Design = {
    ...design,
    force: { coefficients: design.origin.force },
    torque: { coefficients: design.origin.torque },
  };
  const fields = designFields(core, start);
  for (const entry of design.history) {
    fields[entry.field] = applyEntry(core, design, fields, entry);
  }
  return fields;
}
