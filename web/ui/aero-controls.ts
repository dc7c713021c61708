// The parameters panel's rows for the terms beyond OmniAD (model.md): added mass on/off and
// ×scale, rotational lift and rotational drag ×scale (term-scales.ts: a view over the design's
// values against the origin's estimate), and the wind: its mean vector, the gusts (seed,
// σh and σv, band) and the gusts' clock (sim.start). Every change is one params entry.
import { layoutField, numberText, rangeText } from '../design/sim-layout.js';
import type { Term } from '../design/term-scales.js';
import {
  maxScale,
  restoreScale,
  scaledSet,
  scaleText,
  termScale,
  termValues,
  TERMS,
} from '../design/term-scales.js';
import type { ParameterView } from '../design/view-model.js';
import { valueAt } from '../design/layout-values.js';
import type { Field, PanelContext, Row, RowGroup, Toggle } from './param-rows.js';
import { component, row, scalar } from './param-rows.js';

const current = (term: Term, view: ParameterView) => termValues(term, (key) => valueAt(view, key));

/** The term's scale now, null where its values are not a multiple of the estimate. */
function scaleNow(term: Term, view: ParameterView, ctx: PanelContext): number | null {
  return termScale(current(term, view), ctx.estimates[term.name]);
}

/** The scale an off term comes back at (term-scales.ts restoreScale). */
const restoredScale = (term: Term, view: ParameterView, ctx: PanelContext) =>
  restoreScale(term, ctx.entries, ctx.cursor, ctx.estimates[term.name], current(term, view));

const noEstimate = (term: Term, ctx: PanelContext) =>
  termScale(ctx.estimates[term.name], ctx.estimates[term.name]) === null;

/** Shown scales: three significant digits (as the history list says them). */
const scaleFormat = (x: number) => String(+x.toPrecision(3));

function scaleField(term: Term, why: string): Field {
  const off = (view: ParameterView, ctx: PanelContext) =>
    term.toggle && scaleNow(term, view, ctx) === 0;
  return {
    id: `${term.name}-scale`,
    key: term.keys[0],
    step: 0.1,
    min: 0,
    placeholder: 'custom',
    format: scaleFormat,
    get: (view, ctx) => {
      const s = scaleNow(term, view, ctx);
      return s === 0 && term.toggle ? restoredScale(term, view, ctx) : s;
    },
    set: (_, value, ctx) => scaledSet(term, ctx.estimates[term.name], value),
    range: (_, ctx) => ({ min: 0, max: +maxScale(term, ctx.estimates[term.name]).toPrecision(6) }),
    check: (value, _, ctx) => {
      const max = maxScale(term, ctx.estimates[term.name]);
      if (value >= 0 && value <= max) return null;
      const f = layoutField(term.keys[0]);
      return (
        `${term.label} scale: ${numberText(value)} is out of range, must be in ` +
        `[0, ${numberText(+max.toPrecision(6))}] (${term.keys.join(', ')}: ` +
        `${f ? rangeText(f) : ''}; ×1 is the mesh's estimate)`
      );
    },
    disabled: (view, ctx) =>
      noEstimate(term, ctx)
        ? `No estimate to scale: this design's ${term.label} was zero at its origin (${why})`
        : off(view, ctx)
          ? `${term.label} is off: turn it on to scale it (it comes back at ${scaleText(
              restoredScale(term, view, ctx),
            )})`
          : null,
  };
}

function termToggle(term: Term): Toggle {
  return {
    id: `${term.name}-on`,
    tooltip: `${term.label} on or off (off: zero; on: the scale times the mesh's estimate)`,
    get: (view, ctx) => scaleNow(term, view, ctx) !== 0,
    set: (view, on, ctx) =>
      scaledSet(term, ctx.estimates[term.name], on ? restoredScale(term, view, ctx) : 0),
    disabled: (_, ctx) =>
      noEstimate(term, ctx)
        ? `No estimate: this design's ${term.label} was zero at its origin`
        : null,
  };
}

const wind = (axis: 'x' | 'y' | 'z', i: number): Row =>
  row(
    `Wind ${axis}`,
    'm/s',
    `Mean wind along world ${axis} (the gusts travel with it)`,
    component(`wind-${i}`, 'air.wind', i, 0.1),
  );

const seed: Field = {
  ...scalar('gustSeed-0', 'air.gust.seed', 1),
  format: (x) => String(x),
};

export const AERO_GROUPS: RowGroup[] = [
  {
    title: 'Aerodynamics',
    rows: [
      {
        label: 'Added mass',
        unit: '×',
        tooltip:
          'The air the body carries along (translational and rotational tensors, model.md): ' +
          "on/off and a scale of the mesh's estimate (×1: as the preset or import computed it)",
        toggle: termToggle(TERMS.addedMass),
        fields: [scaleField(TERMS.addedMass, 'a design without a mesh')],
      },
      row(
        'Rot. lift',
        '×',
        "Rotational lift: the lift the body's own rotation makes (c_R), a scale of the mesh's " +
          'strip estimate (0: none)',
        scaleField(TERMS.rotationalLift, 'solids have none'),
      ),
      row(
        'Rot. drag',
        '×',
        "Rotational drag: damping of the body's rotation (c_rot), a scale of the design's value " +
          'at its origin',
        scaleField(TERMS.rotationalDrag, 'none was set'),
      ),
    ],
  },
  {
    title: 'Wind & gusts',
    rows: [
      wind('x', 0),
      wind('y', 1),
      wind('z', 2),
      {
        label: 'Gusts σh, σv',
        unit: 'm/s',
        tooltip: 'Gust intensity: horizontal and vertical standard deviations (0: steady wind)',
        fields: [
          component('gustIntensity-0', 'air.gust.intensity', 0, 0.1, 'σh: horizontal gusts'),
          component('gustIntensity-1', 'air.gust.intensity', 1, 0.1, 'σv: vertical gusts'),
        ],
      },
      {
        label: 'Gust band',
        unit: 'Hz',
        tooltip: 'The gusts’ frequencies, low to high (0 < low < high ≤ 50 Hz)',
        fields: [
          component('gustBand-0', 'air.gust.band', 0, 0.05, 'Lowest gust frequency'),
          component('gustBand-1', 'air.gust.band', 1, 0.1, 'Highest gust frequency'),
        ],
      },
      row('Gust seed', '', 'Which gusts (an integer): another seed, another wind', seed),
      row(
        'Start time',
        's',
        "Scene time of the fall's first frame: the gusts' clock (sim.start)",
        scalar('simStart-0', 'sim.start', 0.5),
      ),
    ],
  },
];
