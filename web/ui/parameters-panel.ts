// The parameters panel: drop height, duration, mass, air, initial state, each with its unit;
// a change re-simulates at once (through `onChange`), an invalid number is not sent.
import type { DesignParams } from '../worker/protocol.js';

type Key = keyof DesignParams;

interface Field {
  key: Key;
  component?: number;
  label: string;
  unit: string;
  step: number;
  min?: number;
  tooltip: string;
}

const FIELDS: Field[] = [
  {
    key: 'dropHeight',
    label: 'Drop height',
    unit: 'm',
    step: 0.1,
    min: 0,
    tooltip: 'Height of the centre of mass above the ground at release',
  },
  {
    key: 'duration',
    label: 'Duration',
    unit: 's',
    step: 0.5,
    min: 0.1,
    tooltip: 'Longest fall simulated (it ends earlier on touching the ground)',
  },
  {
    key: 'mass',
    label: 'Mass',
    unit: 'g',
    step: 0.1,
    min: 0,
    tooltip: 'Mass of the body (the inertia scales with it)',
  },
  {
    key: 'airDensity',
    label: 'Air density',
    unit: 'kg/m³',
    step: 0.05,
    min: 0,
    tooltip: 'ρ; 1.225 at sea level',
  },
  ...(['x', 'y', 'z'] as const).map((axis, i) => ({
    key: 'initialTiltDegrees' as Key,
    component: i,
    label: `Tilt ${axis}`,
    unit: '°',
    step: 5,
    tooltip: `Initial orientation: rotation about the ${axis} axis (applied x, then y, then z)`,
  })),
  ...(['x', 'y', 'z'] as const).map((axis, i) => ({
    key: 'initialSpin' as Key,
    component: i,
    label: `Spin ${axis}`,
    unit: 'rad/s',
    step: 0.5,
    tooltip: `Initial angular velocity about the body's ${axis} axis`,
  })),
  ...(['x', 'z'] as const).map((axis) => ({
    key: 'initialVelocity' as Key,
    component: axis === 'x' ? 0 : 2,
    label: `Throw ${axis}`,
    unit: 'm/s',
    step: 0.1,
    tooltip: `Initial horizontal velocity along world ${axis}`,
  })),
  ...(['x', 'z'] as const).map((axis) => ({
    key: 'wind' as Key,
    component: axis === 'x' ? 0 : 2,
    label: `Wind ${axis}`,
    unit: 'm/s',
    step: 0.1,
    tooltip: `Steady wind along world ${axis}`,
  })),
];

/** Shown in grams, sent in kilograms. */
const SHOWN_SCALE: Partial<Record<Key, number>> = { mass: 1000 };

export class ParametersPanel {
  private readonly inputs = new Map<Field, HTMLInputElement>();
  private params: DesignParams | null = null;

  constructor(
    form: HTMLFormElement,
    private readonly onChange: (change: Partial<DesignParams>) => void,
  ) {
    for (const field of FIELDS) {
      const id = `param-${field.key}-${field.component ?? 0}`;
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = field.label;
      label.title = field.tooltip;
      const cell = document.createElement('span');
      const input = document.createElement('input');
      input.type = 'number';
      input.id = id;
      input.step = String(field.step);
      if (field.min !== undefined) input.min = String(field.min);
      input.title = field.tooltip;
      input.addEventListener('change', () => this.changed(field, input));
      const unit = document.createElement('span');
      unit.className = 'unit';
      unit.textContent = field.unit;
      cell.append(input, unit);
      form.append(label, cell);
      this.inputs.set(field, input);
    }
    form.addEventListener('submit', (e) => e.preventDefault());
  }

  show(params: DesignParams): void {
    this.params = params;
    for (const [field, input] of this.inputs) {
      if (document.activeElement === input) continue;
      const value =
        field.component === undefined
          ? (params[field.key] as number)
          : (params[field.key] as number[])[field.component];
      input.value = String(+(value * (SHOWN_SCALE[field.key] ?? 1)).toPrecision(4));
    }
  }

  private changed(field: Field, input: HTMLInputElement): void {
    const shown = Number(input.value);
    if (!this.params || input.value.trim() === '' || !Number.isFinite(shown)) return;
    const value = shown / (SHOWN_SCALE[field.key] ?? 1);
    if (field.component === undefined) {
      this.onChange({ [field.key]: value });
    } else {
      const vector = [...(this.params[field.key] as number[])];
      vector[field.component] = value;
      this.onChange({ [field.key]: vector });
    }
  }
}
