// The parameters panel: drop height, duration, mass, air, initial state, each with its unit
// and the allowed range of the one limits table (design/sim-layout.ts) as the input's min and
// max. Every change is one `params` history entry (key paths of formats.md): while a value is
// typed or a spinner held, previews are shown; it is committed once, when the input is left,
// Enter is pressed or the value has rested for a moment, so a drag is one undo step.
import { eulerDegreesFromQuaternion, quaternionFromEulerDegrees } from '../design/orientation.js';
import { layoutField } from '../design/sim-layout.js';
import type { Vec3 } from '../design/types.js';
import type { ParameterView } from '../design/view-model.js';

/** A params entry's `set`: parameter key paths and their new values. */
export type ParamSet = Record<string, unknown>;

interface Field {
  /** The input's id after `param-` (names the tests and older pages used). */
  id: string;
  label: string;
  unit: string;
  step: number;
  tooltip: string;
  /** The design key it changes, whose SIM_FIELDS range bounds the input. */
  key: string;
  /** Shown value per design value (1000: kg shown in g). */
  scale?: number;
  /** Bounds of the shown value where not the table's. */
  min?: number;
  max?: number;
  get(view: ParameterView): number;
  set(view: ParameterView, value: number): ParamSet;
}

/** A vector key's component i: shown as it is, set with the other components kept. */
function component(
  id: string,
  label: string,
  unit: string,
  step: number,
  key: 'initial.velocity' | 'initial.angularVelocity' | 'air.wind',
  i: number,
  tooltip: string,
): Field {
  const read = (view: ParameterView): Vec3 =>
    key === 'air.wind'
      ? view.air.wind
      : key === 'initial.velocity'
        ? view.initial.velocity
        : view.initial.angularVelocity;
  return {
    id,
    label,
    unit,
    step,
    tooltip,
    key,
    get: (view) => read(view)[i],
    set: (view, value) => {
      const v = [...read(view)];
      v[i] = value;
      return { [key]: v };
    },
  };
}

function tilt(i: number, axis: string): Field {
  return {
    id: `initialTiltDegrees-${i}`,
    label: `Tilt ${axis}`,
    unit: '°',
    step: 5,
    tooltip: `Initial orientation: rotation about the ${axis} axis (applied x, then y, then z)`,
    key: 'initial.orientation',
    min: -360,
    max: 360,
    get: (view) => eulerDegreesFromQuaternion(view.initial.orientation)[i],
    set: (view, value) => {
      const euler = eulerDegreesFromQuaternion(view.initial.orientation);
      euler[i] = value;
      return { 'initial.orientation': quaternionFromEulerDegrees(euler) };
    },
  };
}

const FIELDS: Field[] = [
  {
    id: 'dropHeight-0',
    label: 'Drop height',
    unit: 'm',
    step: 0.1,
    min: 0,
    tooltip: 'Height of the centre of mass above the ground at release',
    key: 'initial.position',
    get: (view) => view.initial.position[1] - view.sim.ground,
    set: (view, value) => {
      const [x, , z] = view.initial.position;
      return { 'initial.position': [x, view.sim.ground + value, z] };
    },
  },
  {
    id: 'duration-0',
    label: 'Duration',
    unit: 's',
    step: 0.5,
    tooltip: 'Longest fall simulated (it ends earlier on touching the ground)',
    key: 'sim.duration',
    get: (view) => view.sim.duration,
    set: (_, value) => ({ 'sim.duration': value }),
  },
  {
    id: 'mass-0',
    label: 'Mass',
    unit: 'g',
    step: 0.1,
    scale: 1000,
    tooltip: 'Mass of the body (the inertia scales with it, as for the same shape)',
    key: 'body.mass',
    get: (view) => view.body.mass,
    set: (view, value) => {
      const k = value / view.body.mass;
      const inertia = view.body.inertia.map((row) => row.map((x) => x * k));
      // A mass the table refuses is refused by the worker with its range: send it as typed.
      return Number.isFinite(k) && k > 0
        ? { 'body.mass': value, 'body.inertia': inertia }
        : { 'body.mass': value };
    },
  },
  {
    id: 'airDensity-0',
    label: 'Air density',
    unit: 'kg/m³',
    step: 0.05,
    tooltip: 'ρ; 1.225 at sea level (up to 1500: water)',
    key: 'air.density',
    get: (view) => view.air.density,
    set: (_, value) => ({ 'air.density': value }),
  },
  ...(['x', 'y', 'z'] as const).map((axis, i) => tilt(i, axis)),
  ...(['x', 'y', 'z'] as const).map((axis, i) =>
    component(
      `initialSpin-${i}`,
      `Spin ${axis}`,
      'rad/s',
      0.5,
      'initial.angularVelocity',
      i,
      `Initial angular velocity about the body's ${axis} axis`,
    ),
  ),
  ...(['x', 'z'] as const).map((axis) =>
    component(
      `initialVelocity-${axis === 'x' ? 0 : 2}`,
      `Throw ${axis}`,
      'm/s',
      0.1,
      'initial.velocity',
      axis === 'x' ? 0 : 2,
      `Initial horizontal velocity along world ${axis}`,
    ),
  ),
  ...(['x', 'z'] as const).map((axis) =>
    component(
      `wind-${axis === 'x' ? 0 : 2}`,
      `Wind ${axis}`,
      'm/s',
      0.1,
      'air.wind',
      axis === 'x' ? 0 : 2,
      `Steady wind along world ${axis}`,
    ),
  ),
];

/** A typed value rests this long (ms) before it is committed (a held spinner keeps it moving). */
export const COMMIT_DELAY_MS = 600;

/** The shown range of a field: its own, else the limits table's (times the shown scale). */
function shownRange(field: Field): { min?: number; max?: number } {
  const f = layoutField(field.key);
  const scale = field.scale ?? 1;
  const table =
    f && (f.check === 'scalar' || f.check === 'vector')
      ? { min: f.min * scale, max: f.max * scale }
      : f && f.check === 'norm'
        ? { min: -f.max * scale, max: f.max * scale }
        : {};
  return { min: field.min ?? table.min, max: field.max ?? table.max };
}

export class ParametersPanel {
  private readonly inputs = new Map<Field, HTMLInputElement>();
  private view: ParameterView | null = null;
  /** The input whose change waits to be committed, and its timer. */
  private pending: { field: Field; input: HTMLInputElement; timer: number } | null = null;
  /** The last value committed, so that the change event that follows it is not sent again. */
  private committed: { input: HTMLInputElement; value: string } | null = null;

  constructor(
    form: HTMLFormElement,
    /** One change of parameters: `preview` while it is under way, then once committed. */
    private readonly onChange: (set: ParamSet, preview: boolean) => void,
  ) {
    for (const field of FIELDS) {
      const id = `param-${field.id}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = field.label;
      label.title = field.tooltip;
      const cell = document.createElement('span');
      const input = document.createElement('input');
      input.type = 'number';
      input.id = id;
      input.step = String(field.step);
      const { min, max } = shownRange(field);
      if (min !== undefined) input.min = String(min);
      if (max !== undefined) input.max = String(max);
      input.title = field.tooltip;
      input.dataset.key = field.key;
      input.addEventListener('input', () => this.edited(field, input));
      input.addEventListener('change', () => this.edited(field, input));
      input.addEventListener('blur', () => this.commitPending());
      input.addEventListener('keydown', (event) => {
        if (event.key === 'Enter') this.commitPending();
      });
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = field.unit;
      cell.append(input, unit);
      form.append(label, cell);
      this.inputs.set(field, input);
    }
    form.addEventListener('submit', (e) => e.preventDefault());
  }

  /** Shows the parameters at the history's cursor (an input being typed in keeps its text). */
  show(view: ParameterView): void {
    this.view = view;
    this.committed = null;
    for (const [field, input] of this.inputs) {
      if (document.activeElement === input && this.pending?.input === input) continue;
      input.value = String(+(field.get(view) * (field.scale ?? 1)).toPrecision(4));
    }
  }

  /** Commits the change under way now (Enter, leaving the input, or before an undo). */
  commitPending(): boolean {
    const pending = this.pending;
    if (!pending) return false;
    clearTimeout(pending.timer);
    this.pending = null;
    this.committed = { input: pending.input, value: pending.input.value };
    return this.send(pending.field, pending.input, false);
  }

  private edited(field: Field, input: HTMLInputElement): void {
    // The change event after Enter or leaving the input: that value is committed already.
    if (!this.pending && this.committed?.input === input && this.committed.value === input.value) {
      return;
    }
    if (this.pending && this.pending.input !== input) this.commitPending();
    if (this.pending) clearTimeout(this.pending.timer);
    const timer = window.setTimeout(() => this.commitPending(), COMMIT_DELAY_MS);
    this.pending = { field, input, timer };
    this.send(field, input, true);
  }

  private send(field: Field, input: HTMLInputElement, preview: boolean): boolean {
    const shown = Number(input.value);
    if (!this.view || input.value.trim() === '' || !Number.isFinite(shown)) return false;
    this.onChange(field.set(this.view, shown / (field.scale ?? 1)), preview);
    return true;
  }
}
