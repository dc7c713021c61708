// What a row of the parameters panel is: a label, one or more number inputs (each a view over
// design keys: how it reads the parameters at the cursor, what params entry a typed value
// makes), an optional on/off switch, and the allowed range of the one limits table
// (design/sim-layout.ts) as each input's min and max.
import type { LayoutValue } from '../design/layout-values.js';
import { valueAt } from '../design/layout-values.js';
import { layoutField } from '../design/sim-layout.js';
import type { TermName, TermValues } from '../design/term-scales.js';
import type { HistoryEntry } from '../design/types.js';
import type { ParameterView } from '../design/view-model.js';

/** A params entry's `set`: parameter key paths and their new values. */
export type ParamSet = Record<string, unknown>;

/** What a row may need beyond the parameters: the history (for the terms' estimates). */
export interface PanelContext {
  entries: readonly HistoryEntry[];
  cursor: number;
  estimates: Record<TermName, TermValues>;
}

export interface Field {
  /** The input's id after `param-` (names the tests use). */
  id: string;
  /** The design key whose SIM_FIELDS range bounds the input (a key of the value it sets). */
  key: string;
  step: number;
  /** The input's own tooltip where not the row's. */
  tooltip?: string;
  /** Shown value per design value (1000: kg shown in g). */
  scale?: number;
  /** Bounds of the shown value where not the table's. */
  min?: number;
  max?: number;
  /** The shown value; null: none to show (`placeholder` says why). */
  get(view: ParameterView, ctx: PanelContext): number | null;
  set(view: ParameterView, value: number, ctx: PanelContext): ParamSet;
  /** Why a value is refused before it is sent (a value with no key of its own), or null. */
  check?(value: number, view: ParameterView, ctx: PanelContext): string | null;
  /** Why the input is off now (shown as its tooltip), or null. */
  disabled?(view: ParameterView, ctx: PanelContext): string | null;
  /** The current bounds where they depend on the design (a scale's). */
  range?(view: ParameterView, ctx: PanelContext): { min?: number; max?: number };
  placeholder?: string;
  /** Text of a shown value (default: four significant digits). */
  format?(x: number): string;
}

/** An on/off switch before a row's inputs: one params entry per click. */
export interface Toggle {
  id: string;
  tooltip: string;
  get(view: ParameterView, ctx: PanelContext): boolean;
  set(view: ParameterView, on: boolean, ctx: PanelContext): ParamSet;
  disabled?(view: ParameterView, ctx: PanelContext): string | null;
}

export interface Row {
  label: string;
  unit: string;
  tooltip: string;
  fields: Field[];
  toggle?: Toggle;
}

/** A group of rows under a heading (none for the first). */
export interface RowGroup {
  title: string | null;
  rows: Row[];
}

/** A row of one input. */
export function row(label: string, unit: string, tooltip: string, field: Field): Row {
  return { label, unit, tooltip, fields: [field] };
}

/** Component i of a vector key: shown as it is, set with the other components kept. */
export function component(
  id: string,
  key: string,
  i: number,
  step: number,
  tooltip?: string,
): Field {
  const read = (view: ParameterView) => valueAt(view, key) as number[];
  return {
    id,
    key,
    step,
    tooltip,
    get: (view) => read(view)[i],
    set: (view, value) => {
      const v = [...read(view)];
      v[i] = value;
      return { [key]: v };
    },
  };
}

/** A scalar key as it is. */
export function scalar(id: string, key: string, step: number): Field {
  return {
    id,
    key,
    step,
    get: (view) => valueAt(view, key) as number,
    set: (_, value) => ({ [key]: value as LayoutValue }),
  };
}

/** The shown range of a field: its own, else the limits table's (times the shown scale). */
export function shownRange(field: Field): { min?: number; max?: number } {
  const f = layoutField(field.key);
  const scale = field.scale ?? 1;
  const table =
    f && (f.check === 'scalar' || f.check === 'vector' || f.check === 'integer')
      ? { min: f.min * scale, max: f.max * scale }
      : f && f.check === 'norm'
        ? { min: -f.max * scale, max: f.max * scale }
        : f && f.check === 'band'
          ? { min: 0, max: f.max * scale }
          : {};
  return { min: field.min ?? table.min, max: field.max ?? table.max };
}
