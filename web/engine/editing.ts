// Edits of a design's fields (model.md "Edits"): the arrows of a design's coefficients, and
// one field edit applied by the core's fit with the λ and prior in effect at its place in the
// history. The history itself (its replay, the parameters along it) is owned by
// design-document.ts. A design's arrows are computed from its coefficients at the sample
// directions; they do not depend on λ.
import type { EditRequest, FieldState, Fitter, HedgehogCore } from '../core/core.js';
import type { Design, FieldEdit, FitPrior } from '../design/types.js';
import { flat } from './fields.js';

export interface DesignFields {
  force: FieldState;
  torque: FieldState;
  /** The origin's arrows, which reset edits go back to. */
  originArrows: { force: Float64Array; torque: Float64Array };
}

/** The fit an edit is made with: λ and the prior (model.md "A smoother fit"). */
export interface FitChoice {
  lambda: number;
  prior: FitPrior;
}

type Shape = Pick<Design, 'degree' | 'samples'>;

export function arrowsOf(core: HedgehogCore, design: Shape, coefficients: Float64Array) {
  return core.fieldEval(design.degree, coefficients, core.samples(design.samples));
}

/** Both fields of the design's coefficients and the origin's arrows. */
export function designFields(core: HedgehogCore, design: Design): DesignFields {
  return fieldsOf(core, design, design.force.coefficients, design.torque.coefficients);
}

/** Both fields at the design's origin (where its history starts). */
export function originFields(core: HedgehogCore, design: Design): DesignFields {
  return fieldsOf(core, design, design.origin.force, design.origin.torque);
}

function fieldsOf(
  core: HedgehogCore,
  design: Design,
  force: number[][],
  torque: number[][],
): DesignFields {
  const state = (c: number[][]): FieldState => {
    const coefficients = flat(c);
    return { coefficients, arrows: arrowsOf(core, design, coefficients) };
  };
  return {
    force: state(force),
    torque: state(torque),
    originArrows: {
      force: state(design.origin.force).arrows,
      torque: state(design.origin.torque).arrows,
    },
  };
}

export function editParams(entry: FieldEdit): number[] {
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

/** The core's fitter for a design's shape and a fit choice. */
export function fitterFor(core: HedgehogCore, design: Shape, fit: FitChoice): Fitter {
  return core.fitter(design.samples, design.degree, fit.lambda, fit.prior);
}

/**
 * The new state of the entry's field after the edit (the fields are not changed), fitted with
 * the entry's own λ where it has one, else `fit`'s.
 */
export function applyEntry(
  core: HedgehogCore,
  design: Shape,
  fields: DesignFields,
  entry: FieldEdit,
  fit: FitChoice,
): FieldState {
  const request: EditRequest = {
    op: entry.op,
    params: editParams(entry),
    indices: entry.indices,
    weights: entry.weights,
    coefficients: fields[entry.field].coefficients,
    arrows: fields[entry.field].arrows,
    originArrows: fields.originArrows[entry.field],
  };
  return fitterFor(core, design, { ...fit, lambda: entry.lambda ?? fit.lambda }).edit(request);
}
