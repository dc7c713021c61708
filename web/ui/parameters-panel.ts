// The parameters panel: drop height, duration, mass, air, initial state; then the terms beyond
// OmniAD (added mass, rotational lift and drag) and the wind with its gusts (aero-controls.ts).
// Each input has its unit and the allowed range of the one limits table (design/sim-layout.ts)
// as its min and max. Every change is one `params` history entry (key paths of formats.md):
// while a value is typed or a spinner held, previews are shown; it is committed once, when the
// input is left, Enter is pressed or the value has rested for a moment, so a drag is one undo
// step. A value that is not a number, or a scale out of its range, is refused here with a
// message; every other check is the worker's (the design document's), whose refusal the app
// shows; either way the design is unchanged and the inputs show it again.
import { valueAt } from '../design/layout-values.js';
import { eulerDegreesFromQuaternion, quaternionFromEulerDegrees } from '../design/orientation.js';
import type { TermName, TermValues } from '../design/term-scales.js';
import { termEstimate, termValues, TERMS } from '../design/term-scales.js';
import type { HistoryView, ParameterView } from '../design/view-model.js';
import { AERO_GROUPS } from './aero-controls.js';
import type { Field, PanelContext, ParamSet, Row, RowGroup, Toggle } from './param-rows.js';
import { component, row, shownRange } from './param-rows.js';

export type { ParamSet };

function tilt(i: number, axis: string): Row {
  return row(
    `Tilt ${axis}`,
    '°',
    `Initial orientation: rotation about the ${axis} axis (applied x, then y, then z)`,
    {
      id: `initialTiltDegrees-${i}`,
      key: 'initial.orientation',
      step: 5,
      min: -360,
      max: 360,
      get: (view) => eulerDegreesFromQuaternion(view.initial.orientation)[i],
      set: (view, value) => {
        const euler = eulerDegreesFromQuaternion(view.initial.orientation);
        euler[i] = value;
        return { 'initial.orientation': quaternionFromEulerDegrees(euler) };
      },
    },
  );
}

const FALL: RowGroup = {
  title: null,
  rows: [
    row('Drop height', 'm', 'Height of the centre of mass above the ground at release', {
      id: 'dropHeight-0',
      key: 'initial.position',
      step: 0.1,
      min: 0,
      get: (view) => view.initial.position[1] - view.sim.ground,
      set: (view, value) => {
        const [x, , z] = view.initial.position;
        return { 'initial.position': [x, view.sim.ground + value, z] };
      },
    }),
    row('Duration', 's', 'Longest fall simulated (it ends earlier on touching the ground)', {
      id: 'duration-0',
      key: 'sim.duration',
      step: 0.5,
      get: (view) => view.sim.duration,
      set: (_, value) => ({ 'sim.duration': value }),
    }),
    row('Mass', 'g', 'Mass of the body (the inertia scales with it, as for the same shape)', {
      id: 'mass-0',
      key: 'body.mass',
      step: 0.1,
      scale: 1000,
      get: (view) => view.body.mass,
      set: (view, value) => {
        const k = value / view.body.mass;
        const inertia = view.body.inertia.map((r) => r.map((x) => x * k));
        // A mass the table refuses is refused by the worker with its range: send it as typed.
        return Number.isFinite(k) && k > 0
          ? { 'body.mass': value, 'body.inertia': inertia }
          : { 'body.mass': value };
      },
    }),
    row('Air density', 'kg/m³', 'ρ; 1.225 at sea level (up to 1500: water)', {
      id: 'airDensity-0',
      key: 'air.density',
      step: 0.05,
      get: (view) => view.air.density,
      set: (_, value) => ({ 'air.density': value }),
    }),
    ...(['x', 'y', 'z'] as const).map((axis, i) => tilt(i, axis)),
    ...(['x', 'y', 'z'] as const).map((axis, i) =>
      row(
        `Spin ${axis}`,
        'rad/s',
        `Initial angular velocity about the body's ${axis} axis`,
        component(`initialSpin-${i}`, 'initial.angularVelocity', i, 0.5),
      ),
    ),
    ...(['x', 'z'] as const).map((axis) =>
      row(
        `Throw ${axis}`,
        'm/s',
        `Initial horizontal velocity along world ${axis}`,
        component(
          `initialVelocity-${axis === 'x' ? 0 : 2}`,
          'initial.velocity',
          axis === 'x' ? 0 : 2,
          0.1,
        ),
      ),
    ),
  ],
};

const GROUPS: RowGroup[] = [FALL, ...AERO_GROUPS];

/** A typed value rests this long (ms) before it is committed (a held spinner keeps it moving). */
export const COMMIT_DELAY_MS = 600;

/** The panel's context at a cursor: the history and each term's estimate (term-scales.ts). */
function panelContext(view: ParameterView, history: HistoryView): PanelContext {
  const estimates = {} as Record<TermName, TermValues>;
  for (const term of Object.values(TERMS)) {
    const now = termValues(term, (key) => valueAt(view, key));
    estimates[term.name] = termEstimate(term, history.entries, now);
  }
  return { entries: history.entries, cursor: history.cursor, estimates };
}

export class ParametersPanel {
  private readonly inputs = new Map<HTMLInputElement, { field: Field; row: Row }>();
  private readonly toggles = new Map<HTMLInputElement, Toggle>();
  private view: ParameterView | null = null;
  /** The history shown with `view` (a refused value shows both again). */
  private history: HistoryView = { entries: [], cursor: 0 };
  private ctx: PanelContext | null = null;
  /** The input whose change waits to be committed, and its timer. */
  private pending: { input: HTMLInputElement; timer: number } | null = null;
  /** The last value committed, so that the change event that follows it is not sent again. */
  private committed: { input: HTMLInputElement; value: string } | null = null;

  constructor(
    form: HTMLFormElement,
    /** One change of parameters: `preview` while it is under way, then once committed. */
    private readonly onChange: (set: ParamSet, preview: boolean) => void,
    /** A value refused here (not a number, a scale out of range): the message to show. */
    private readonly onRefused: (message: string) => void = () => undefined,
  ) {
    for (const group of GROUPS) {
      if (group.title) {
        const heading = document.createElement('h3');
        heading.className = 'param-group';
        heading.textContent = group.title;
        form.append(heading);
      }
      for (const r of group.rows) this.addRow(form, r);
    }
    form.addEventListener('submit', (e) => e.preventDefault());
  }

  private addRow(form: HTMLFormElement, r: Row): void {
    const label = document.createElement('label');
    label.htmlFor = `param-${r.fields[0].id}`;
    label.textContent = r.label;
    label.title = r.tooltip;
    const cell = document.createElement('span');
    cell.className = r.fields.length > 1 ? 'cell pair' : r.toggle ? 'cell toggled' : 'cell';
    if (r.toggle) {
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.id = `param-${r.toggle.id}`;
      box.title = r.toggle.tooltip;
      box.setAttribute('aria-label', `${r.label} on`);
      box.addEventListener('change', () => this.toggled(r.toggle!, box));
      cell.append(box);
      this.toggles.set(box, r.toggle);
    }
    for (const field of r.fields) {
      const input = document.createElement('input');
      input.type = 'number';
      input.id = `param-${field.id}`;
      input.step = String(field.step);
      const { min, max } = shownRange(field);
      if (min !== undefined) input.min = String(min);
      if (max !== undefined) input.max = String(max);
      input.title = field.tooltip ?? r.tooltip;
      if (field.placeholder) input.placeholder = field.placeholder;
      if (r.fields.length > 1) input.setAttribute('aria-label', field.tooltip ?? r.label);
      input.dataset.key = field.key;
      input.addEventListener('input', () => this.edited(input));
      input.addEventListener('change', () => this.edited(input));
      input.addEventListener('blur', () => this.commitPending());
      input.addEventListener('keydown', (event) => {
        if (event.key === 'Enter') this.commitPending();
      });
      cell.append(input);
      this.inputs.set(input, { field, row: r });
    }
    const unit = document.createElement('span');
    unit.className = 'unit';
    unit.textContent = r.unit;
    cell.append(unit);
    form.append(label, cell);
  }

  /**
   * Shows the parameters at the history's cursor (an input being typed in keeps its text);
   * `history` gives the terms' estimates (without it: the values now are the estimates).
   */
  show(view: ParameterView, history: HistoryView = { entries: [], cursor: 0 }): void {
    this.view = view;
    this.history = history;
    const ctx = (this.ctx = panelContext(view, history));
    this.committed = null;
    for (const [input, { field, row: r }] of this.inputs) {
      if (field.range) {
        const { min, max } = field.range(view, ctx);
        input.min = min === undefined ? '' : String(min);
        input.max = max === undefined || !Number.isFinite(max) ? '' : String(max);
      }
      const why = field.disabled?.(view, ctx) ?? null;
      input.disabled = why !== null;
      input.title = why ?? field.tooltip ?? r.tooltip;
      if (document.activeElement === input && this.pending?.input === input) continue;
      const x = field.get(view, ctx);
      const shown = x === null ? null : x * (field.scale ?? 1);
      input.value =
        shown === null ? '' : field.format ? field.format(shown) : String(+shown.toPrecision(4));
    }
    for (const [box, toggle] of this.toggles) {
      box.checked = toggle.get(view, ctx);
      const why = toggle.disabled?.(view, ctx) ?? null;
      box.disabled = why !== null;
      box.title = why ?? toggle.tooltip;
    }
  }

  /** Commits the change under way now (Enter, leaving the input, or before an undo). */
  commitPending(): boolean {
    const pending = this.pending;
    if (!pending) return false;
    clearTimeout(pending.timer);
    this.pending = null;
    this.committed = { input: pending.input, value: pending.input.value };
    return this.send(pending.input, false);
  }

  private toggled(toggle: Toggle, box: HTMLInputElement): void {
    this.commitPending();
    if (!this.view || !this.ctx) return;
    this.onChange(toggle.set(this.view, box.checked, this.ctx), false);
  }

  private edited(input: HTMLInputElement): void {
    // The change event after Enter or leaving the input: that value is committed already.
    if (!this.pending && this.committed?.input === input && this.committed.value === input.value) {
      return;
    }
    if (this.pending && this.pending.input !== input) this.commitPending();
    if (this.pending) clearTimeout(this.pending.timer);
    const timer = window.setTimeout(() => this.commitPending(), COMMIT_DELAY_MS);
    this.pending = { input, timer };
    this.send(input, true);
  }

  /** Sends the input's value; refuses (committing) what is not a number or out of its range. */
  private send(input: HTMLInputElement, preview: boolean): boolean {
    const entry = this.inputs.get(input);
    const view = this.view;
    const ctx = this.ctx;
    if (!entry || !view || !ctx) return false;
    const { field, row: r } = entry;
    const text = input.value.trim();
    const shown = Number(text);
    const scale = field.scale ?? 1;
    const refusal =
      input.validity.badInput || text === '' || !Number.isFinite(shown)
        ? `${r.label}: ${text === '' ? 'no number given' : `"${text}" is not a number`}`
        : (field.check?.(shown / scale, view, ctx) ?? null);
    if (refusal !== null) {
      if (preview) return false;
      this.onRefused(`${refusal}; the design is unchanged`);
      this.show(view, this.history);
      return false;
    }
    this.onChange(field.set(view, shown / scale, ctx), preview);
    return true;
  }
}
